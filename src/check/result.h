#pragma once
// The result tree of a run: files, blocks, steps, with every fact a report needs. Console,
// JSON, JUnit and LaTeX are renderings of this one model; none of them re-checks anything.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check/form.h"
#include "check/verdict.h"
#include "core/theorem.h"
#include "core/value.h"
#include "diag/diagnostic.h"
#include "sema/program.h"
#include "syntax/ast.h"

namespace dc::check {

/// One coordinate of a counterexample, e.g. {"x", "[1, 0, 2]"} or {"lam", "-1/2"}.
struct Assignment {
  std::string name, value;
};

struct Counterexample {
  std::vector<Assignment> point;
  std::vector<std::string> lhs, rhs;  // the two sides' components there, exact
  std::string lhs_value,
      rhs_value;      // the same, written as values: [1, 0, 2], (w, [x, y, z]), [[...]]
  bool exact = true;  // false: the sides differ numerically only (irrational point)
};

struct CrossCheck {
  unsigned points =
      0;  // points at which the twin was compared and decided (finite values, tight bounds)
  double max_difference = 0;  // largest relative difference seen
  bool agrees = true;         // the twin's evidence is consistent with the verdict
  // (new fields after these three: CrossCheck{points, difference, agrees} stays valid)
  unsigned raised =
      0;  // of `points`, decided only at raised precision (doubles cancelled or overflowed)
  unsigned undecided = 0;  // points not compared: not finite, or bounds never tight; not agreement
  std::string
      note{};  // set when the evidence is empty: no point compared, or a difference not resolved
};

/// The verdicts a step can be given without a Theorem: every one but `proved`.
enum class Unproved { refuted, vacuous, unknown, limit, error };

constexpr check::Verdict verdict_of(Unproved u) {
  switch (u) {
    case Unproved::refuted: return check::Verdict::refuted;
    case Unproved::vacuous: return check::Verdict::vacuous;
    case Unproved::unknown: return check::Verdict::unknown;
    case Unproved::limit: return check::Verdict::limit;
    case Unproved::error: return check::Verdict::error;
  }
  return check::Verdict::unknown;
}

/// The same, back; nullopt for proved.
constexpr std::optional<Unproved> unproved_of(check::Verdict v) {
  switch (v) {
    case check::Verdict::refuted: return Unproved::refuted;
    case check::Verdict::vacuous: return Unproved::vacuous;
    case check::Verdict::unknown: return Unproved::unknown;
    case check::Verdict::limit: return Unproved::limit;
    case check::Verdict::error: return Unproved::error;
    case check::Verdict::proved: break;
  }
  return std::nullopt;
}

class
    ChildVerdict;  // isolation.cpp: a proved verdict sent by the checking child (src/core/README.md)

struct StepResult {
  /// A result for the step lhs = rhs: only a core::Theorem about exactly these terms makes it
  /// proved. A default-constructed result belongs to no step and is never proved.
  static StepResult for_step(core::TermPtr lhs, core::TermPtr rhs,
                             core::Premise::Relation relation = core::Premise::Relation::eq) {
    StepResult r;
    r.lhs_term_ = std::move(lhs);
    r.rhs_term_ = std::move(rhs);
    r.relation_ = relation;
    return r;
  }

  /// proved exactly when a Theorem about this step's terms is recorded (or, in the parent of an
  /// isolated check, when the child that checked the step said so: isolation.cpp).
  check::Verdict verdict() const {
    if (proved_in_child_ ||
        (theorem_ && lhs_term_ && theorem_->lhs_term() == lhs_term_ &&
         theorem_->rhs_term() == rhs_term_ && theorem_->statement().relation() == relation_))
      return check::Verdict::proved;
    return verdict_of(unproved_);
  }
  const std::optional<core::Theorem>& theorem() const { return theorem_; }
  /// Records the proof. Refused (false, nothing changes) unless the theorem's lhs and rhs are
  /// this step's terms, the very ones it was made for.
  bool set_proved(const core::Theorem& t) {
    if (!lhs_term_ || t.lhs_term() != lhs_term_ || t.rhs_term() != rhs_term_ ||
        t.statement().relation() != relation_)
      return false;
    theorem_ = t;
    return true;
  }
  /// Any verdict but proved; a recorded theorem is dropped (a vacuous proof is none).
  void set_unproved(Unproved v) {
    theorem_.reset();
    proved_in_child_ = false;
    unproved_ = v;
  }

  unsigned index = 0;  // 1-based step of the block
  unsigned line = 0, column = 0;
  std::string lhs_text, rhs_text;        // the source text of the two sides
  std::string relation = "=";            // between them, as written: "=", "<=", "<", ">=", ">"
  std::vector<std::string> nonzero;      // "q0^2+q1^2+q2^2+q3^2 != 0" conditions of a proof
  std::vector<std::string> nonnegative;  // arguments of sqrt assumed >= 0
  // the same as reports print them: factored, each factor once, without those the assumptions
  // imply or that never fail, in the file's vocabulary (check/shown_conditions.h)
  std::vector<ShownCondition> shown_conditions;
  std::vector<std::string> used;     // assumptions/claims the proof needed
  std::vector<std::string> cited;    // what the author cited with `by`
  std::vector<std::string> uncited;  // used but not cited (warning W401; --strict: a failure)
  std::vector<std::vector<std::string>> certificate;  // cofactors per component (when used)
  std::optional<Counterexample> counterexample;
  std::string type;  // shape of both sides: "scalar", "vector", "3x3 matrix", "quaternion"
  std::vector<std::string> residual;  // lhs - rhs per component, when not proved
  std::string residual_value;         // the same, written as a value
  FormPtr
      residual_form;  // the same as a scalar times I3, S(x), x ... (check/recognise.h); may be null
  std::string residual_shown;      // residual_form printed in the file language; empty without one
  std::string message;             // for limit/unknown: why; for a hint: what would fix it
  std::vector<std::string> hints;  // e.g. "holds if |q| = 1"
  // a claim cited as an instance (issue 15): the one that proved the step, with its
  // substitution ("compose[g := q1, h := q2*q3]"); or, when the cited instance does not give
  // the step, what it would have had to be (error E410)
  std::string instance;
  std::string instance_error;
  // a proved step's conditions and assumptions settled: a point where they all hold (exact), or
  // none found and no proof that they never hold (warning W403; --strict fails the step)
  std::vector<Assignment> witness;
  bool no_admissible_point = false;
  std::vector<std::string> discharged;  // conditions the assumptions imply: "x >= 0 (by pos)"
  std::string contradiction;  // the assumptions in force contradict each other: why (E404)
  CrossCheck cross_check;
  double seconds = 0;

 private:
  core::TermPtr lhs_term_, rhs_term_;
  core::Premise::Relation relation_ = core::Premise::Relation::eq;  // an equation, or an inequality
  std::optional<core::Theorem> theorem_;
  Unproved unproved_ = Unproved::unknown;
  bool proved_in_child_ = false;
  friend class ChildVerdict;
};

struct BlockResult {
  std::string name, title, kind;  // kind: "claim" or "derivation"
  unsigned line = 0;
  syntax::Expectation expect = syntax::Expectation::proved;
  bool well_typed = true;
  bool met = false;  // the block's verdicts meet its expectation
  std::vector<StepResult> steps;
};

/// The value of an `emit` block, computed exactly (LaTeX prints it; nothing is claimed about it).
struct EmitResult {
  std::string name;
  unsigned line = 0;
  core::Value value;
  std::vector<std::string> nonzero;  // where the value is defined: "q0^2+q1^2+q2^2+q3^2 != 0"
  std::vector<ShownCondition> shown_conditions;  // the same as reports print them: "|q|^2 != 0"
};

/// What the front end made of a file, kept for renderers that follow the source (LaTeX).
struct ParsedFile {
  diag::SourceFile source;
  syntax::File ast;
  sema::Program program;
};

/// How the displays of a LaTeX source fared (derivcheck tex): every display found is counted once.
struct DisplayCount {
  unsigned found = 0, checked = 0, not_understood = 0, skipped = 0;
};

struct FileResult {
  std::string path, title, source;
  std::shared_ptr<const ParsedFile> parsed;  // null when the file could not be read
  std::vector<BlockResult> blocks;
  std::vector<EmitResult> emits;  // in file order, one per well-typed emit
  std::vector<diag::Diagnostic> diagnostics;
  std::vector<std::string> rendered_diagnostics;  // text with source line and caret
  std::size_t diagnostics_dropped = 0;            // beyond diag::Sink::max_kept: counted, not kept
  bool bad_input = false;                         // parse/type errors (exit 65)
  std::vector<std::string> internal_errors;       // exact and numeric paths disagree (exit 70)
  double seconds = 0;
  // A file read from LaTeX (tex/): the displays, and where an offset of the checked text (the
  // transcription, parsed->source) stands in the .tex file. Empty for a .deriv file.
  std::optional<DisplayCount> displays;
  std::function<diag::Location(std::uint32_t)> origin;

  /// line:column of an offset of the checked text, as the user's file has it.
  diag::Location location(std::uint32_t offset) const {
    if (origin) return origin(offset);
    return parsed ? parsed->source.location(offset) : diag::Location{};
  }
};

struct RunResult {
  std::vector<FileResult> files;
  std::uint64_t seed = 0;
  std::string version;
  double seconds = 0;
};

}  // namespace dc::check

#include "check/step_checker.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "check/certified_sign.h"
#include "check/constrained_sampler.h"
#include "check/cross_check.h"
#include "check/format.h"
#include "check/order_step.h"
#include "check/premise_search.h"
#include "check/recognise.h"
#include "check/residual.h"
#include "check/sampler.h"
#include "check/settle.h"
#include "core/abstraction.h"
#include "core/statement.h"
#include "core/symbol_order.h"
#include "core/theorem.h"
#include "search/factor.h"
#include "sema/type_name.h"

namespace dc::check {

namespace {

// DERIVCHECK_TRACE=1 prints how long each phase of each step took (to stderr): for finding
// what makes a file slow.
struct Trace {
  bool on = std::getenv("DERIVCHECK_TRACE") != nullptr;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void phase(const char* what) {
    if (!on) return;
    const auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "  %-24s %8.3f s\n", what,
                 std::chrono::duration<double>(now - last).count());
    last = now;
  }
};

std::vector<GiNaC::symbol> all_symbols(const std::vector<const core::Term*>& terms) {
  std::vector<GiNaC::symbol> s;
  for (const core::Term* t : terms)
    for (const auto& x : core::symbols_of(*t)) core::add_symbol(x, s);
  return s;
}

core::Value at_point(const core::Value& v, const ExactPoint& p) {
  return core::map_components(
      v, [&](const GiNaC::ex& e) { return GiNaC::normal(GiNaC::expand(substitute(e, p))); });
}

core::PremiseTerm premise_term(const sema::Assumption& a) {
  return {a.name, relation_of(a.relation), a.lhs, a.rhs};
}

// An evaluated premise as the sampler takes it: one condition per component.
std::vector<Condition> sampler_conditions(const core::Premise& p) {
  using CK = Condition::Kind;
  using R = core::Premise::Relation;
  std::vector<Condition> out;
  for (size_t i = 0; i < p.lhs.c.size(); ++i) {
    const GiNaC::ex d = p.lhs.c[i] - p.rhs.c[i];
    switch (p.relation) {
      case R::eq: out.push_back({CK::zero, d}); break;
      case R::ne: out.push_back({CK::nonzero, d}); break;
      case R::gt: out.push_back({CK::positive, d}); break;
      case R::ge: out.push_back({CK::nonnegative, d}); break;
      case R::lt: out.push_back({CK::positive, -d}); break;
      case R::le: out.push_back({CK::nonnegative, -d}); break;
    }
  }
  return out;
}

// Phase 1, evaluate: the step as the core states it, and what the samplers need of it.
struct Step {
  core::Statement statement;
  std::vector<std::vector<Condition>> premise_conditions;  // per premise of the statement
  std::vector<Condition> conditions;                       // all of them
  std::vector<GiNaC::symbol> symbols;
  std::set<GiNaC::ex, GiNaC::ex_is_less> angles;
};

Step make_step(const core::TermPtr& lhs_t, const core::TermPtr& rhs_t,
               const std::vector<sema::Assumption>& assumptions, const CheckOptions& options,
               core::Premise::Relation relation) {
  Step s{
      relation == core::Premise::Relation::eq
          ? core::state(lhs_t, rhs_t, premise_terms(assumptions), options.limits)
          : core::state_order(lhs_t, relation, rhs_t, premise_terms(assumptions), options.limits),
      {},
      {},
      {},
      {}};
  for (const auto& p : s.statement.premises()) {
    s.premise_conditions.push_back(sampler_conditions(p));
    s.conditions.insert(s.conditions.end(), s.premise_conditions.back().begin(),
                        s.premise_conditions.back().end());
  }
  std::vector<const core::Term*> terms{lhs_t.get(), rhs_t.get()};
  for (const auto& a : assumptions) terms.push_back(a.lhs.get()), terms.push_back(a.rhs.get());
  s.symbols = all_symbols(terms);
  std::vector<GiNaC::ex> all = s.statement.lhs().c;
  all.insert(all.end(), s.statement.rhs().c.begin(), s.statement.rhs().c.end());
  for (const auto& c : s.conditions) all.push_back(c.e);
  s.angles = angle_symbols(all);
  return s;
}

std::vector<std::size_t> all_premises(const core::Statement& s) {
  std::vector<std::size_t> v(s.premises().size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
  return v;
}

// The differences of the sides with every sin/cos written in terms of one base angle per
// symbol (cos 2a as cos^2 a - sin^2 a): at a point a = acos(r), GiNaC then evaluates them to
// algebraic numbers that exact_is_zero decides, where sin(2 acos(r)) would stay opaque.
std::vector<GiNaC::ex> point_differences(const Step& step) {
  const core::Value &lhs = step.statement.lhs(), &rhs = step.statement.rhs();
  std::vector<GiNaC::ex> diffs;
  for (std::size_t i = 0; i < lhs.c.size(); ++i) diffs.push_back(lhs.c[i] - rhs.c[i]);
  std::vector<GiNaC::ex> everything = diffs;  // the premises' angles take part in the base angles
  for (const auto& c : step.conditions) everything.push_back(c.e);
  // no sin, cos or root anywhere (a rational function, as in most steps): there is nothing to
  // rewrite, and the translation would only rebuild the same expressions
  if (std::none_of(everything.begin(), everything.end(),
                   [](const GiNaC::ex& e) { return core::has_atoms(e); }))
    return diffs;
  core::Abstraction trig(everything);
  GiNaC::exmap back;
  std::vector<GiNaC::ex> translated;
  for (const auto& d : diffs) translated.push_back(trig.translate(d));
  for (const auto& v : trig.variables()) back[v.var] = v.atom;
  std::vector<GiNaC::ex> out;
  // atoms may hold translated variables (sqrt(1 - %c1^2)): substitute until none is left
  for (const auto& t : translated) {
    GiNaC::ex e = t;
    for (int level = 0; level < 8; ++level) {
      const GiNaC::ex next = e.subs(back);
      if (next.is_equal(e)) break;
      e = next;
    }
    out.push_back(e);
  }
  return out;
}

// Phase 2, screen (and later the rest of the search): a counterexample, an exact point inside
// the domain, satisfying every premise, where the sides differ.
class PointSearch {
 public:
  PointSearch(const Step& step, const sema::Program& program, std::uint64_t seed)
      : step_(step), sampler_(program, seed, step.conditions), diffs_(point_differences(step)) {}

  void run(unsigned from, unsigned to) {
    for (unsigned n = from; n < to && !found_exact(); ++n) {
      const auto p = sampler_.point(n, step_.symbols, step_.angles);
      if (!p || !defined_at(step_.statement.domain(), *p)) continue;
      bool exact = true, differs = false;
      const auto relation = step_.statement.relation();
      for (const auto& d : diffs_)
        if (relation == core::Premise::Relation::eq ? !is_zero_at(d, *p, exact)
                                                    : order_fails_at(relation, d, *p, exact))
          differs = true;
      if (!differs) continue;
      if (!witness || exact) witness = *p, exact_ = exact;
    }
  }
  bool found_exact() const { return witness && exact_; }
  bool exact() const { return exact_; }
  std::optional<ExactPoint> witness;

 private:
  const Step& step_;
  ConstrainedSampler sampler_;
  std::vector<GiNaC::ex> diffs_;
  bool exact_ = false;
};

// Is there, among a few sample points satisfying the conditions, one where the sides differ?
// A cheap screen before an expensive proof attempt that would then fail anyway.
bool differs_somewhere(const core::Statement& s, const Step& step, const sema::Program& program,
                       std::uint64_t seed, const std::vector<Condition>& conditions) {
  ConstrainedSampler sampler(program, seed, conditions);
  for (unsigned n = 0; n < 8; ++n) {
    const auto p = sampler.point(n, step.symbols, step.angles);
    if (!p || !defined_at(s.domain(), *p)) continue;
    for (std::size_t i = 0; i < s.lhs().c.size(); ++i) {
      bool exact = true;
      if (!is_zero_at(s.lhs().c[i] - s.rhs().c[i], *p, exact)) return true;
    }
  }
  return false;
}

// Phase 3, prove: lhs = rhs under exactly these premises of the statement.
struct UnderPremises {
  std::optional<core::Theorem> theorem;
  std::vector<core::ZeroProof> proofs;  // the certificate, when proved
  std::vector<std::string> labels;      // what each generator is: a premise by name, or a relation
  bool hit_limit = false, inconsistent = false;
};

// The labels only when asked for: printing calls GiNaC's normal(), whose temporary symbols shift
// the hash order of every later expression in the process (and so the reports' bytes).
UnderPremises prove_under(const core::Statement& s, const std::vector<std::size_t>& premises,
                          const TextPrinter& printer, bool with_labels = true) {
  UnderPremises out;
  const core::Setting setting = core::make_setting(s, premises);
  const ProofSearch found = search_zero_proofs(setting);
  out.hit_limit = found.hit_limit;
  out.inconsistent = found.inconsistent;
  if (!found.proofs) return out;
  out.theorem = core::prove_under_premises(setting, *found.proofs);
  if (!out.theorem) return out;
  out.theorem = search::factor_conditions(*out.theorem);
  out.proofs = *found.proofs;
  for (std::size_t i = 0; with_labels && i < setting.generators().size(); ++i) {
    const int k = setting.generator_premise()[i];
    out.labels.push_back(k >= 0 ? setting.premises()[std::size_t(k)].name
                                : "(" + printer.print(setting.generators()[i]) + ")");
  }
  return out;
}

// ... and minimise the premises: drop each one the proof does not need.
UnderPremises minimise(UnderPremises proved, const Step& step, const sema::Program& program,
                       std::uint64_t seed, const TextPrinter& printer) {
  const auto& premises = step.statement.premises();
  const auto& used = proved.theorem->hypotheses();
  std::vector<std::size_t> needed;
  for (std::size_t k = 0; k < premises.size(); ++k)
    if (std::find(used.begin(), used.end(), premises[k].name) != used.end()) needed.push_back(k);
  for (std::size_t i = 0; i < needed.size();) {
    std::vector<std::size_t> fewer = needed;
    fewer.erase(fewer.begin() + long(i));
    std::vector<Condition> fewer_conditions;
    for (std::size_t k = 0; k < premises.size(); ++k)
      for (std::size_t f : fewer)
        if (premises[k].name == premises[f].name)
          fewer_conditions.insert(fewer_conditions.end(), step.premise_conditions[k].begin(),
                                  step.premise_conditions[k].end());
    // a counterexample without it shows the premise is needed: no proof attempt then
    if (differs_somewhere(step.statement, step, program, seed, fewer_conditions)) {
      ++i;
      continue;
    }
    UnderPremises attempt = prove_under(step.statement, fewer, printer);
    if (attempt.theorem) {
      needed = fewer;
      proved.theorem = std::move(attempt.theorem);
      proved.proofs = std::move(attempt.proofs);
      proved.labels = std::move(attempt.labels);
    } else {
      ++i;
    }
  }
  return proved;
}

// A sum of even powers with positive coefficients: a condition e >= 0 not worth printing.
bool obviously_nonnegative(const GiNaC::ex& e) {
  const GiNaC::ex x = GiNaC::expand(e);
  auto term_ok = [](const GiNaC::ex& t) {
    if (is_a<GiNaC::numeric>(t)) return !GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
    GiNaC::ex rest = t;
    if (is_a<GiNaC::mul>(t)) {
      for (size_t i = 0; i < t.nops(); ++i) {
        const GiNaC::ex f = t.op(i);
        if (is_a<GiNaC::numeric>(f)) {
          if (GiNaC::ex_to<GiNaC::numeric>(f).is_negative()) return false;
        } else if (!(is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
                     GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_even())) {
          return false;
        }
      }
      return true;
    }
    return is_a<GiNaC::power>(rest) && is_a<GiNaC::numeric>(rest.op(1)) &&
           GiNaC::ex_to<GiNaC::numeric>(rest.op(1)).is_even();
  };
  if (is_a<GiNaC::add>(x)) {
    for (size_t i = 0; i < x.nops(); ++i)
      if (!term_ok(x.op(i))) return false;
    return true;
  }
  return term_ok(x);
}

void record_theorem(StepResult& r, const core::Theorem& t, const TextPrinter& pr) {
  if (!r.set_proved(t)) throw std::logic_error("check_step: a theorem about another step");
  // sorted as printed: GiNaC's own order of expressions depends on hash seeds that vary
  // between runs, and reports must be the same bytes every time
  for (const auto& e : t.nonzero()) r.nonzero.push_back(pr.print(e) + " != 0");
  for (const auto& e : t.nonnegative())
    if (!obviously_nonnegative(e)) r.nonnegative.push_back(pr.print(e) + " >= 0");
  std::sort(r.nonzero.begin(), r.nonzero.end());
  std::sort(r.nonnegative.begin(), r.nonnegative.end());
  r.used = t.hypotheses();
}

// A settled proof: proved with its witness (or the W403 flag), or not proved at all.
void record_settled(StepResult& r, const Settled& s, const sema::Program& program,
                    const TextPrinter& pr) {
  using S = Settled::Status;
  if (s.status == S::vacuous || s.status == S::contradiction) {
    r.set_unproved(Unproved::vacuous);
    r.message = s.message;
    if (s.status == S::contradiction) r.contradiction = s.message;
    return;
  }
  record_theorem(r, *s.theorem, pr);
  r.shown_conditions = s.shown;
  r.discharged = s.discharged;
  if (s.witness) r.witness = describe_point(*s.witness, program);
  r.no_admissible_point = s.status == S::unsettled;
}

// The abstraction's variables (%c1, %s2, %t3: cos, sin, roots) are numbered in the order the
// core met their atoms, which follows GiNaC's term order and so varies between runs. In the
// printed certificate they are renumbered by first appearance, per kind, so that the same proof
// prints the same text in every run.
void renumber_abstraction_variables(std::vector<std::vector<std::string>>& rows) {
  std::map<std::string, std::string> renamed;
  std::map<char, unsigned> used;
  for (auto& row : rows)
    for (auto& text : row) {
      std::string out;
      for (std::size_t i = 0; i < text.size();) {
        std::size_t j = i + 1;
        if (text[i] == '%' && j < text.size() &&
            std::isalpha(static_cast<unsigned char>(text[j]))) {
          const char kind = text[j];
          std::size_t k = j + 1;
          while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
          if (k > j + 1) {
            const std::string name = text.substr(i, k - i);
            auto it = renamed.find(name);
            if (it == renamed.end())
              it = renamed.emplace(name, std::string("%") + kind + std::to_string(++used[kind]))
                       .first;
            out += it->second;
            i = k;
            continue;
          }
        }
        out += text[i++];
      }
      text = std::move(out);
    }
}

// printed with the TextPrinter: its term order is reproducible, GiNaC's is not
void certificate_texts(StepResult& r, const std::vector<core::ZeroProof>& proofs,
                       const std::vector<std::string>& labels, const TextPrinter& printer) {
  for (const auto& p : proofs) {
    std::vector<std::string> row;
    if (p.kind == core::ZeroProof::Kind::ideal) {
      // lhs - rhs = sum of cofactor * generator: the non-zero terms, each with its generator
      for (std::size_t i = 0; i < p.cofactors.size(); ++i) {
        if (p.cofactors[i].is_zero()) continue;
        const std::string label = i < labels.size()
                                      ? labels[i]
                                      : "lemma " + printer.print(p.lemmas[i - labels.size()].first);
        row.push_back("(" + printer.print(p.cofactors[i]) + ") * " + label);
      }
      if (row.empty()) row.push_back("0");
    } else if (p.kind == core::ZeroProof::Kind::factor) {
      row.push_back("factor " + printer.print(p.factor) + " (cofactor " +
                    printer.print(p.cofactor) + ")");
    } else if (p.kind == core::ZeroProof::Kind::squares) {
      std::string text = "square: ";  // one of the squares of a vanishing sum of squares
      text += printer.print(p.squares.at(p.which).second);
      row.push_back(text);
    } else {
      row.push_back("sign: " + printer.print(p.t) + " = " + printer.print(p.u));
    }
    r.certificate.push_back(row);
  }
  renumber_abstraction_variables(r.certificate);
}

// The context the phases after evaluation share.
struct Context {
  const Step& step;
  const sema::Program& program;
  const std::vector<Candidate>& candidates;
  const CheckOptions& options;
  const TextPrinter printer;
  Trace trace;
};

// Phase 3: a Theorem for the step, exact or under a minimal set of premises (with its
// certificate in r), or nullopt with whether the search ran out of budget or met inconsistent
// premises.
std::optional<core::Theorem> prove_step(StepResult& r, Context& cx, bool& hit_limit,
                                        bool& inconsistent) {
  if (cx.step.statement.relation() != core::Premise::Relation::eq) {
    std::vector<std::string> certificate;
    auto proved = prove_order_step(cx.step.statement, cx.printer, certificate);
    if (proved) r.certificate.push_back(certificate);
    renumber_abstraction_variables(r.certificate);
    return proved ? std::optional<core::Theorem>(search::factor_conditions(*proved)) : std::nullopt;
  }
  if (auto exact = core::prove_equal(cx.step.statement)) return search::factor_conditions(*exact);
  cx.trace.phase("prove_equal");
  UnderPremises found = prove_under(cx.step.statement, all_premises(cx.step.statement), cx.printer);
  cx.trace.phase("prove_under");
  hit_limit = found.hit_limit;
  inconsistent = found.inconsistent;
  if (!found.theorem) return std::nullopt;
  found = minimise(std::move(found), cx.step, cx.program, cx.options.seed, cx.printer);
  cx.trace.phase("minimize");
  if (!found.theorem->hypotheses().empty())
    certificate_texts(r, found.proofs, found.labels, cx.printer);
  return found.theorem;
}

// Phase 4, explain a failure: the residual, a counterexample or why there is none, and a hint
// at a condition under which the step would hold.
void explain_failure(StepResult& r, Context& cx, PointSearch& search, unsigned screened,
                     bool hit_limit, bool inconsistent) {
  const core::Statement& s = cx.step.statement;
  const core::Value difference = normal_difference(s.lhs(), s.rhs());
  for (const auto& d : difference.c) r.residual.push_back(cx.printer.print(d));
  r.residual_value = join_value(s.lhs().type, r.residual);
  show_residual(r, difference, cx.program, cx.printer);
  cx.trace.phase("residual");
  if (!search.found_exact()) search.run(screened, cx.options.samples);
  cx.trace.phase("search");
  if (search.witness) {
    const ExactPoint& p = *search.witness;
    Counterexample ce;
    ce.point = describe_point(p, cx.program);
    const core::Value lp = at_point(s.lhs(), p), rp = at_point(s.rhs(), p);
    ce.lhs = cx.printer.components(lp);
    ce.rhs = cx.printer.components(rp);
    ce.lhs_value = join_value(lp.type, ce.lhs);
    ce.rhs_value = join_value(rp.type, ce.rhs);
    ce.exact = search.exact();
    r.counterexample = ce;
    r.set_unproved(Unproved::refuted);
    if (s.relation() == core::Premise::Relation::eq)
      r.cross_check = twin_confirms_difference(*s.lhs_term(), *s.rhs_term(), p, lp, rp);
    else
      r.cross_check.note =
          "the twin compares equations only: an inequality's counterexample is exact";
  } else {
    // no point satisfies the assumptions here: do they contradict each other?
    if (const auto c = contradiction(s, cx.printer))  // nullopt without premises
      r.contradiction = *c;
    r.set_unproved(hit_limit ? Unproved::limit : Unproved::unknown);
    r.message = !r.contradiction.empty() ? r.contradiction
                : inconsistent           ? "the assumptions in force contradict each other"
                : hit_limit              ? "the proof search ran out of its budget"
                                         : "not proved, and no counterexample found at " +
                                  std::to_string(cx.options.samples) + " points";
    r.cross_check.agrees = true;  // unknown makes no claim for the twin to contradict
  }
  // would it hold under a condition the author did not state? (equations only)
  for (const auto& c : cx.candidates) {
    if (s.relation() != core::Premise::Relation::eq) break;
    std::optional<core::Statement> more;
    try {
      more = core::with_premise(s, premise_term(c.premise), cx.options.limits);
    } catch (const std::exception&) {
      continue;
    }
    std::vector<Condition> more_conditions = cx.step.conditions;
    const auto extra = sampler_conditions(more->premises().back());
    more_conditions.insert(more_conditions.end(), extra.begin(), extra.end());
    if (differs_somewhere(*more, cx.step, cx.program, cx.options.seed, more_conditions)) continue;
    const UnderPremises attempt = prove_under(*more, all_premises(*more), cx.printer, false);
    if (attempt.theorem && !attempt.inconsistent) {
      r.hints.push_back(std::string(r.verdict() == Verdict::refuted ? "refuted in general; " : "") +
                        "holds if " + c.label);
      break;  // the first that works: the file's own assumptions come first
    }
  }
}

// Phase 5, cross-check a proved step: the twin samples where the claim is meant to hold,
// points satisfying the premises.
void cross_check_proved(StepResult& r, Context& cx, const std::optional<ExactPoint>& admissible) {
  const Step& step = cx.step;
  const core::Statement& s = step.statement;
  if (s.relation() != core::Premise::Relation::eq) {
    r.cross_check.note =
        "the twin compares equations only: an inequality rests on the core's certificate alone";
    if (!admissible && !step.conditions.empty()) r.no_admissible_point = true;
    return;
  }
  ConstrainedSampler twin_sampler(cx.program, cx.options.seed + 1, step.conditions);
  unsigned next = 0;
  auto draw = [&](std::uint64_t) -> std::optional<GiNaC::exmap> {
    for (unsigned tries = 0; tries < 8; ++tries)
      if (auto p = twin_sampler.point(next++, step.symbols, step.angles)) return *p;
    return std::nullopt;
  };
  r.cross_check = twin_agrees(
      *s.lhs_term(), *s.rhs_term(), step.symbols, s.domain(), cx.options.seed,
      cx.options.twin_points,
      step.conditions.empty() ? std::function<std::optional<GiNaC::exmap>(std::uint64_t)>() : draw);
  // agreement on no point is no evidence: compare at the witness, or say that none was found
  if (r.cross_check.points == 0 && admissible)
    r.cross_check =
        twin_agrees(*s.lhs_term(), *s.rhs_term(), step.symbols, s.domain(), cx.options.seed, 1,
                    [&](std::uint64_t) -> std::optional<GiNaC::exmap> { return *admissible; });
  if (r.cross_check.points == 0) r.no_admissible_point = true;
}

}  // namespace

// The premises the core evaluates with the step.
std::vector<core::PremiseTerm> premise_terms(const std::vector<sema::Assumption>& assumptions) {
  std::vector<core::PremiseTerm> out;
#ifndef DERIVCHECK_SABOTAGE_IGNORE_ASSUMPTIONS  // a sabotaged build, made only in tests/sabotage
  for (const auto& a : assumptions) out.push_back(premise_term(a));
#else
  (void)assumptions;
#endif
  return out;
}

core::Premise::Relation relation_of(syntax::Relation::Kind k) {
  using R = core::Premise::Relation;
  switch (k) {
    case syntax::Relation::Kind::eq: return R::eq;
    case syntax::Relation::Kind::ne: return R::ne;
    case syntax::Relation::Kind::gt: return R::gt;
    case syntax::Relation::Kind::ge: return R::ge;
    case syntax::Relation::Kind::lt: return R::lt;
    case syntax::Relation::Kind::le: return R::le;
  }
  return R::eq;
}

diag::Code eval_error_code(core::EvalError::Kind k) {
  using K = core::EvalError::Kind;
  switch (k) {
    case K::division_by_zero: return diag::Code::division_by_zero;
    case K::negative_root: return diag::Code::negative_root;
    case K::not_linear: return diag::Code::not_linear;
    case K::undefined: return diag::Code::undefined_value;
  }
  return diag::Code::undefined_value;
}

StepResult check_step(const core::TermPtr& lhs_t, const core::TermPtr& rhs_t,
                      const sema::Program& program,
                      const std::vector<sema::Assumption>& assumptions,
                      const std::vector<Candidate>& candidates, const CheckOptions& options,
                      core::Premise::Relation relation) {
  const auto start = std::chrono::steady_clock::now();
  StepResult r = StepResult::for_step(lhs_t, rhs_t, relation);
  std::optional<Step> step;
  try {
    step = make_step(lhs_t, rhs_t, assumptions, options, relation);
  } catch (const core::LimitError& e) {
    r.set_unproved(Unproved::limit);
    r.message = e.what();
    return r;
  } catch (const core::EvalError& e) {
    throw StepInputError(eval_error_code(e.kind), e.what());
  }
  Context cx{*step, program, candidates, options, TextPrinter(program), {}};
  r.type = sema::type_name(step->statement.lhs().type);
  PointSearch search(*step, program, options.seed);
  cx.trace.phase("evaluate");
  const unsigned screen = std::min(3u, options.samples);
  search.run(0, screen);
  cx.trace.phase("screen");

  bool hit_limit = false, inconsistent = false;
  std::optional<core::Theorem> proof;
  if (!search.found_exact()) proof = prove_step(r, cx, hit_limit, inconsistent);
  std::optional<ExactPoint> admissible;  // where the proved step's assumptions and conditions hold
  if (proof) {
    const Settled settled = settle(
        *proof, {program, step->conditions, step->symbols, step->angles, options.seed, cx.printer});
    cx.trace.phase("settle");
    record_settled(r, settled, program, cx.printer);
    admissible = settled.witness;
  }
  if (r.verdict() == Verdict::vacuous)
    r.cross_check.agrees = true;  // no point to compare at
  else if (r.verdict() != Verdict::proved)
    explain_failure(r, cx, search, screen, hit_limit, inconsistent);
  else
    cross_check_proved(r, cx, admissible);
  cx.trace.phase("hints / cross-check");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<Condition> premise_conditions(const core::Premise& p) { return sampler_conditions(p); }

}  // namespace dc::check

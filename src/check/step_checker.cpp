#include "check/step_checker.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "check/certified_sign.h"
#include "check/constrained_sampler.h"
#include "check/cross_check.h"
#include "check/format.h"
#include "check/premise_search.h"
#include "check/sampler.h"
#include "check/recognise.h"
#include "check/settle.h"
#include "core/abstraction.h"
#include "core/evaluate.h"
#include "core/theorem.h"

namespace dc::check {

namespace {

using core::Verdict;

// DERIVCHECK_TRACE=1 prints how long each phase of each step took (to stderr): for finding
// what makes a file slow.
struct Trace {
  bool on = std::getenv("DERIVCHECK_TRACE") != nullptr;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void phase(const char* what) {
    if (!on) return;
    const auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "  %-24s %8.3f s\n", what, std::chrono::duration<double>(now - last).count());
    last = now;
  }
};

std::vector<GiNaC::symbol> all_symbols(const std::vector<const core::Term*>& terms) {
  std::vector<GiNaC::symbol> s;
  for (const core::Term* t : terms)
    for (const auto& x : core::symbols_of(*t)) {
      bool dup = false;
      for (const auto& y : s) dup = dup || y.is_equal(x);
      if (!dup) s.push_back(x);
    }
  return s;
}

core::Value at_point(const core::Value& v, const ExactPoint& p) {
  return core::map_components(v, [&](const GiNaC::ex& e) { return GiNaC::normal(GiNaC::expand(substitute(e, p))); });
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

// A premise evaluated exactly, in both the core's form and the sampler's.
struct Evaluated {
  core::Premise premise;
  std::vector<Condition> conditions;
};

Evaluated evaluate_premise(const sema::Assumption& a, core::Domain& domain, const core::Limits& limits) {
  Evaluated e;
  e.premise.name = a.name;
  e.premise.relation = relation_of(a.relation);
  e.premise.lhs = core::evaluate(*a.lhs, domain, limits);
  e.premise.rhs = core::evaluate(*a.rhs, domain, limits);
  using CK = Condition::Kind;
  for (size_t i = 0; i < e.premise.lhs.c.size(); ++i) {
    const GiNaC::ex d = e.premise.lhs.c[i] - e.premise.rhs.c[i];
    switch (a.relation) {
      case syntax::Relation::Kind::eq: e.conditions.push_back({CK::zero, d}); break;
      case syntax::Relation::Kind::ne: e.conditions.push_back({CK::nonzero, d}); break;
      case syntax::Relation::Kind::gt: e.conditions.push_back({CK::positive, d}); break;
      case syntax::Relation::Kind::ge: e.conditions.push_back({CK::nonnegative, d}); break;
      case syntax::Relation::Kind::lt: e.conditions.push_back({CK::positive, -d}); break;
      case syntax::Relation::Kind::le: e.conditions.push_back({CK::nonnegative, -d}); break;
    }
  }
  return e;
}

// Proves lhs = rhs under exactly these premises, or nullopt.
std::optional<core::Theorem> prove_under(const core::Value& lhs, const core::Value& rhs, const core::Domain& domain,
                                         const std::vector<core::Premise>& premises, const TextPrinter& printer,
                                         bool& hit_limit, bool& inconsistent,
                                         std::vector<core::ZeroProof>* proofs_out = nullptr,
                                         std::vector<std::string>* labels_out = nullptr) {
  const core::Setting setting = core::make_setting(lhs, rhs, premises);
  const ProofSearch found = search_zero_proofs(setting);
  hit_limit = hit_limit || found.hit_limit;
  inconsistent = inconsistent || found.inconsistent;
  if (!found.proofs) return std::nullopt;
  auto t = core::prove_under_premises(setting, domain, *found.proofs);
  if (t && proofs_out) *proofs_out = *found.proofs;
  if (t && labels_out) {
    // what each generator is, for printing certificates: a premise by name, or a relation
    labels_out->clear();
    for (std::size_t i = 0; i < setting.generators().size(); ++i) {
      const int k = setting.generator_premise()[i];
      labels_out->push_back(k >= 0 ? setting.premises()[std::size_t(k)].name : "(" + printer.print(setting.generators()[i]) + ")");
    }
  }
  return t;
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
        } else if (!(is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_even())) {
          return false;
        }
      }
      return true;
    }
    return is_a<GiNaC::power>(rest) && is_a<GiNaC::numeric>(rest.op(1)) && GiNaC::ex_to<GiNaC::numeric>(rest.op(1)).is_even();
  };
  if (is_a<GiNaC::add>(x)) {
    for (size_t i = 0; i < x.nops(); ++i)
      if (!term_ok(x.op(i))) return false;
    return true;
  }
  return term_ok(x);
}

// Is there, among a few sample points satisfying the conditions, one where the sides differ?
// A cheap screen before an expensive proof attempt that would then fail anyway.
bool differs_somewhere(const core::Value& lhs, const core::Value& rhs, const core::Domain& domain,
                       const sema::Program& program, std::uint64_t seed, const std::vector<Condition>& conditions,
                       const std::vector<GiNaC::symbol>& symbols, const std::set<GiNaC::ex, GiNaC::ex_is_less>& angles) {
  ConstrainedSampler sampler(program, seed, conditions);
  for (unsigned n = 0; n < 8; ++n) {
    const auto p = sampler.point(n, symbols, angles);
    if (!p || !defined_at(domain, *p)) continue;
    for (std::size_t i = 0; i < lhs.c.size(); ++i) {
      bool exact = true;
      if (!is_zero_at(lhs.c[i] - rhs.c[i], *p, exact)) return true;
    }
  }
  return false;
}

void record_theorem(StepResult& r, const core::Theorem& t, const TextPrinter& pr) {
  r.verdict = Verdict::proved;
  // sorted as printed: GiNaC's own order of expressions depends on hash seeds that vary
  // between runs, and reports must be the same bytes every time
  for (const auto& e : t.nonzero()) r.nonzero.push_back(pr.print(e) + " != 0");
  for (const auto& e : t.nonnegative())
    if (!obviously_nonnegative(e)) r.nonnegative.push_back(pr.print(e) + " >= 0");
  std::sort(r.nonzero.begin(), r.nonzero.end());
  std::sort(r.nonnegative.begin(), r.nonnegative.end());
  r.used = t.hypotheses();
}

// The residual as a scalar times a value of the step's shape, when the recogniser finds one
// (presentation only; the components stay in r.residual).
void show_residual(StepResult& r, const core::Value& difference, const sema::Program& program, const TextPrinter& printer) {
  // reading back divides and normalises every component once per candidate: on a residual of
  // thousands of terms (double_angle_twin) that costs more than the step's budget
  if (r.residual_value.size() > 3000) return;
  if (const FormPtr f = Recogniser(program).value(difference)) {
    r.residual_form = f;
    r.residual_shown = printer.print(*f);
  }
}

// A settled proof: proved with its witness (or the W403 flag), or not proved at all.
void record_settled(StepResult& r, const Settled& s, const sema::Program& program, const TextPrinter& pr) {
  using S = Settled::Status;
  if (s.status == S::vacuous || s.status == S::contradiction) {
    r.verdict = Verdict::vacuous;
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

// printed with the TextPrinter: its term order is reproducible, GiNaC's is not
void certificate_texts(StepResult& r, const std::vector<core::ZeroProof>& proofs, const std::vector<std::string>& labels,
                       const TextPrinter& printer) {
  for (const auto& p : proofs) {
    std::vector<std::string> row;
    if (p.kind == core::ZeroProof::Kind::ideal) {
      // lhs - rhs = sum of cofactor * generator: the non-zero terms, each with its generator
      for (std::size_t i = 0; i < p.cofactors.size(); ++i) {
        if (p.cofactors[i].is_zero()) continue;
        const std::string label = i < labels.size() ? labels[i] : "lemma " + printer.print(p.lemmas[i - labels.size()].first);
        row.push_back("(" + printer.print(p.cofactors[i]) + ") * " + label);
      }
      if (row.empty()) row.push_back("0");
    } else if (p.kind == core::ZeroProof::Kind::factor) {
      row.push_back("factor " + printer.print(p.factor) + " (cofactor " + printer.print(p.cofactor) + ")");
    } else {
      row.push_back("sign: " + printer.print(p.t) + " = " + printer.print(p.u));
    }
    r.certificate.push_back(row);
  }
}

}  // namespace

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

StepResult check_step(const core::TermPtr& lhs_t, const core::TermPtr& rhs_t, const sema::Program& program,
                      const std::vector<sema::Assumption>& premise_terms, const std::vector<Candidate>& candidates,
                      const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StepResult r;
  core::Domain domain;
  core::Value lhs, rhs;
  std::vector<Evaluated> premises;
  try {
    lhs = core::evaluate(*lhs_t, domain, options.limits);
    rhs = core::evaluate(*rhs_t, domain, options.limits);
#ifndef DERIVCHECK_SABOTAGE_IGNORE_ASSUMPTIONS  // a sabotaged build, made only in tests/sabotage
    for (const auto& a : premise_terms) premises.push_back(evaluate_premise(a, domain, options.limits));
#endif
  } catch (const core::LimitError& e) {
    r.verdict = Verdict::limit;
    r.message = e.what();
    return r;
  } catch (const core::EvalError& e) {
    throw StepInputError(eval_error_code(e.kind), e.what());
  }
  std::vector<const core::Term*> terms{lhs_t.get(), rhs_t.get()};
  for (const auto& a : premise_terms) terms.push_back(a.lhs.get()), terms.push_back(a.rhs.get());
  const auto symbols = all_symbols(terms);
  const TextPrinter printer(program);
  r.type = lhs.type.name();

  std::vector<core::Premise> core_premises;
  std::vector<Condition> conditions;
  for (const auto& p : premises) {
    core_premises.push_back(p.premise);
    conditions.insert(conditions.end(), p.conditions.begin(), p.conditions.end());
  }
  std::vector<GiNaC::ex> all = lhs.c;
  all.insert(all.end(), rhs.c.begin(), rhs.c.end());
  for (const auto& c : conditions) all.push_back(c.e);
  const auto angles = angle_symbols(all);
  ConstrainedSampler sampler(program, options.seed, conditions);

  // A counterexample: an exact point inside the domain, satisfying every premise, where the
  // sides differ. Tried on a few points first (cheap), the rest after the proof attempts.
  // The differences with every sin/cos written in terms of one base angle per symbol (cos 2a
  // as cos^2 a - sin^2 a): at a point a = acos(r), GiNaC then evaluates them to algebraic
  // numbers that exact_is_zero decides, where sin(2 acos(r)) would stay opaque.
  std::vector<GiNaC::ex> point_diffs;
  {
    std::vector<GiNaC::ex> diffs;
    for (std::size_t i = 0; i < lhs.c.size(); ++i) diffs.push_back(lhs.c[i] - rhs.c[i]);
    std::vector<GiNaC::ex> everything = diffs;  // the premises' angles take part in the base angles
    for (const auto& c : conditions) everything.push_back(c.e);
    core::Abstraction trig(everything);
    GiNaC::exmap back;
    std::vector<GiNaC::ex> translated;
    for (const auto& d : diffs) translated.push_back(trig.translate(d));
    for (const auto& v : trig.variables()) back[v.var] = v.atom;
    // atoms may hold translated variables (sqrt(1 - %c1^2)): substitute until none is left
    for (const auto& t : translated) {
      GiNaC::ex e = t;
      for (int level = 0; level < 8; ++level) {
        const GiNaC::ex next = e.subs(back);
        if (next.is_equal(e)) break;
        e = next;
      }
      point_diffs.push_back(e);
    }
  }
  std::optional<ExactPoint> witness;
  bool witness_exact = false;
  auto search_points = [&](unsigned from, unsigned to) {
    for (unsigned n = from; n < to && !(witness && witness_exact); ++n) {
      const auto p = sampler.point(n, symbols, angles);
      if (!p || !defined_at(domain, *p)) continue;
      bool exact = true, differs = false;
      for (const auto& d : point_diffs)
        if (!is_zero_at(d, *p, exact)) differs = true;
      if (!differs) continue;
      if (!witness || exact) witness = *p, witness_exact = exact;
    }
  };
  Trace trace;
  trace.phase("evaluate");
  const unsigned screen = std::min(3u, options.samples);
  search_points(0, screen);
  trace.phase("screen");

  bool hit_limit = false, inconsistent = false;
  std::optional<core::Theorem> proof;
  if (!(witness && witness_exact)) {
    if (auto exact = core::prove_equal(lhs, rhs, domain)) {
      proof = exact;
    } else {
      trace.phase("prove_equal");
      std::vector<core::ZeroProof> proofs;
      std::vector<std::string> labels;
      auto t = prove_under(lhs, rhs, domain, core_premises, printer, hit_limit, inconsistent, &proofs, &labels);
      trace.phase("prove_under");
      if (t) {
        // a minimal set of premises: drop each one the proof does not need
        std::vector<core::Premise> needed;
        for (const auto& p : core_premises)
          if (std::find(t->hypotheses().begin(), t->hypotheses().end(), p.name) != t->hypotheses().end())
            needed.push_back(p);
        for (std::size_t i = 0; i < needed.size();) {
          std::vector<core::Premise> fewer = needed;
          fewer.erase(fewer.begin() + long(i));
          std::vector<Condition> fewer_conditions;
          for (const auto& ev : premises)
            for (const auto& f : fewer)
              if (ev.premise.name == f.name) fewer_conditions.insert(fewer_conditions.end(), ev.conditions.begin(), ev.conditions.end());
          bool lim = false, inc = false;
          std::vector<core::ZeroProof> fewer_proofs;
          std::vector<std::string> fewer_labels;
          // a counterexample without it shows the premise is needed: no proof attempt then
          if (differs_somewhere(lhs, rhs, domain, program, options.seed, fewer_conditions, symbols, angles)) {
            ++i;
            continue;
          }

          if (auto t2 = prove_under(lhs, rhs, domain, fewer, printer, lim, inc, &fewer_proofs, &fewer_labels)) {
            needed = fewer;
            t = t2;
            proofs = fewer_proofs;
            labels = fewer_labels;
          } else {
            ++i;
          }
        }
        trace.phase("minimize");
        proof = t;
        if (!t->hypotheses().empty()) certificate_texts(r, proofs, labels, printer);
      }
    }
  }

  std::optional<ExactPoint> admissible;  // where the proved step's assumptions and conditions hold
  if (proof) {
    const Settled settled = settle(*proof, {program, core_premises, conditions, domain, symbols, angles, options.seed, printer});
    trace.phase("settle");
    record_settled(r, settled, program, printer);
    admissible = settled.witness;
  }
  if (r.verdict == Verdict::vacuous) {
    r.cross_check.agrees = true;  // no point to compare at
  } else if (r.verdict != Verdict::proved) {
    const core::Value difference{lhs.type, core::normal_difference(lhs, rhs)};
    for (const auto& d : difference.c) r.residual.push_back(printer.print(d));
    r.residual_value = join_value(lhs.type, r.residual);
    show_residual(r, difference, program, printer);
    trace.phase("residual");
    if (!(witness && witness_exact)) search_points(screen, options.samples);
    trace.phase("search");
    if (witness) {
      const ExactPoint& p = *witness;
      Counterexample ce;
      ce.point = describe_point(p, program);
      const core::Value lp = at_point(lhs, p), rp = at_point(rhs, p);
      ce.lhs = printer.components(lp);
      ce.rhs = printer.components(rp);
      ce.lhs_value = join_value(lp.type, ce.lhs);
      ce.rhs_value = join_value(rp.type, ce.rhs);
      ce.exact = witness_exact;
      r.counterexample = ce;
      r.verdict = Verdict::refuted;
      r.cross_check = twin_confirms_difference(*lhs_t, *rhs_t, p, lp, rp);
    } else {
      // no point satisfies the assumptions here: do they contradict each other?
      if (const auto c = contradiction(core_premises, printer))  // nullopt without premises
        r.contradiction = *c;
      r.verdict = hit_limit ? Verdict::limit : Verdict::unknown;
      r.message = !r.contradiction.empty() ? r.contradiction
                  : inconsistent ? "the assumptions in force contradict each other"
                  : hit_limit ? "the proof search ran out of its budget"
                              : "not proved, and no counterexample found at " + std::to_string(options.samples) + " points";
      r.cross_check.agrees = true;  // unknown makes no claim for the twin to contradict
    }
    // would it hold under a condition the author did not state?
    for (const auto& c : candidates) {
      core::Domain d2 = domain;
      std::vector<core::Premise> more = core_premises;
      std::vector<Condition> more_conditions = conditions;
      try {
        const Evaluated extra = evaluate_premise(c.premise, d2, options.limits);
        more.push_back(extra.premise);
        more_conditions.insert(more_conditions.end(), extra.conditions.begin(), extra.conditions.end());
      } catch (const std::exception&) {
        continue;
      }
      if (differs_somewhere(lhs, rhs, d2, program, options.seed, more_conditions, symbols, angles)) continue;
      bool lim = false, inc = false;
      if (prove_under(lhs, rhs, d2, more, printer, lim, inc) && !inc) {
        r.hints.push_back(std::string(r.verdict == Verdict::refuted ? "refuted in general; " : "") + "holds if " + c.label);
        break;  // the first that works: the file's own assumptions come first
      }
    }
  } else {
    // the twin samples where the claim is meant to hold: points satisfying the premises
    ConstrainedSampler twin_sampler(program, options.seed + 1, conditions);
    unsigned next = 0;
    auto draw = [&](std::uint64_t) -> std::optional<GiNaC::exmap> {
      for (unsigned tries = 0; tries < 8; ++tries)
        if (auto p = twin_sampler.point(next++, symbols, angles)) return *p;
      return std::nullopt;
    };
    r.cross_check = twin_agrees(*lhs_t, *rhs_t, symbols, domain, options.seed, options.twin_points,
                                conditions.empty() ? std::function<std::optional<GiNaC::exmap>(std::uint64_t)>() : draw);
    // agreement on no point is no evidence: compare at the witness, or say that none was found
    if (r.cross_check.points == 0 && admissible)
      r.cross_check = twin_agrees(*lhs_t, *rhs_t, symbols, domain, options.seed, 1,
                                  [&](std::uint64_t) -> std::optional<GiNaC::exmap> { return *admissible; });
    if (r.cross_check.points == 0) r.no_admissible_point = true;
  }
  trace.phase("hints / cross-check");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace dc::check

#include "check/cited_step.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "check/certified_sign.h"
#include "check/constrained_sampler.h"
#include "check/cross_check.h"
#include "check/format.h"
#include "check/recognise.h"
#include "check/shown_conditions.h"
#include "check/step_checker.h"
#include "check/term_text.h"
#include "core/instance.h"
#include "sema/type_name.h"

namespace dc::check {

namespace {

using core::TermPtr;

std::vector<core::Replacement> core_replacements(const sema::CheckedInstance& inst) {
  std::vector<core::Replacement> out;
  for (const auto& r : inst.replacements) out.push_back({r.generic, r.term});
  return out;
}

// ---- recording an instance's proof ----

// What a generic name is written as in the instance's report: the name, or its replacement in
// parentheses.
using Renaming = std::map<std::string, std::string>;

std::string renamed(const std::string& text, const Renaming& by) {
  std::string out;
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < text.size();) {
    if (!ident(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && ident(text[j])) ++j;
    const auto it = by.find(text.substr(i, j - i));
    out += it == by.end() ? text.substr(i, j - i) : it->second;
    i = j;
  }
  return out;
}

FormPtr renamed(const FormPtr& f, const Renaming& by) {
  if (!f) return f;
  if (f->kind == Form::Kind::name) {
    const auto it = by.find(f->name);
    return it == by.end()
               ? f
               : Form::make_name(it->second);  // "(q2*q3)" is no name: LaTeX prints its text
  }
  auto out = std::make_shared<Form>(*f);
  for (auto& a : out->args) a = renamed(a, by);
  return out;
}

// the symbols of a generic (x; x1, x2, x3; g0 ... g3), or of a term of that form; else empty
std::vector<TermPtr> leaves(const TermPtr& g) {
  std::vector<TermPtr> out;
  if (g->op == core::Op::symbol) out = {g};
  if (g->op == core::Op::vector_lit) out = g->args;
  if (g->op == core::Op::pair && g->args[1]->op == core::Op::vector_lit)
    out = {g->args[0], g->args[1]->args[0], g->args[1]->args[1], g->args[1]->args[2]};
  if (std::any_of(out.begin(), out.end(),
                  [](const TermPtr& l) { return l->op != core::Op::symbol; }))
    return {};
  return out;
}

// g written as its replacement, and g's components (g0 ...) as the replacement's: q10, or (q2*q3)[0]
void add_renaming(const core::Replacement& r, const sema::Program& program, Renaming& by) {
  const std::string text = term_text(*r.term, program);
  const bool simple = std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
  by[term_text(*r.generic, program)] = simple ? text : "(" + text + ")";
  const auto mine = leaves(r.generic), theirs = leaves(r.term);
  for (std::size_t k = 0; mine.size() > 1 && k < mine.size(); ++k)
    by[GiNaC::ex_to<GiNaC::symbol>(mine[k]->atom).get_name()] =
        theirs.size() == mine.size() ? GiNaC::ex_to<GiNaC::symbol>(theirs[k]->atom).get_name()
                                     : by[term_text(*r.generic, program)] + "[" +
                                           std::to_string(mine.size() == 3 ? k + 1 : k) + "]";
}

// The symbols matrix_of differentiates by, in t: they stay symbols when t is evaluated at a point.
using SymbolSet = std::set<GiNaC::ex, GiNaC::ex_is_less>;
void binder_symbols(const TermPtr& t, SymbolSet& out, std::set<const core::Term*>& seen) {
  if (!seen.insert(t.get()).second) return;
  if (t->op == core::Op::matrix_of)
    for (const auto& x : core::symbols_of(*t->args[1])) out.insert(x);
  for (const auto& a : t->args) binder_symbols(a, out, seen);
}

// t with the point's values for its symbols as number terms (all but matrix_of's variables)
TermPtr at_point(const TermPtr& t, const ExactPoint& p, const SymbolSet& bound,
                 std::map<const core::Term*, TermPtr>& memo) {
  if (const auto it = memo.find(t.get()); it != memo.end()) return it->second;
  TermPtr out = t;
  if (t->op == core::Op::symbol) {
    if (const auto v = p.find(t->atom); v != p.end() && !bound.count(t->atom))
      out = core::Term::make(core::Op::number, t->type, {}, v->second);
  } else if (!t->args.empty()) {
    std::vector<TermPtr> args;
    for (const auto& a : t->args) args.push_back(at_point(a, p, bound, memo));
    out = core::Term::make(t->op, t->type, std::move(args), t->atom, t->n);
  }
  return memo[t.get()] = out;
}

// The exact value of t at p, evaluated from the term with the point's numbers put in (so that
// nothing is substituted into a large expression), or nullopt where t is undefined.
std::optional<core::Value> value_at(const TermPtr& t, const ExactPoint& p) {
  SymbolSet bound;
  std::set<const core::Term*> seen;
  binder_symbols(t, bound, seen);
  std::map<const core::Term*, TermPtr> memo;
  try {
    core::Domain d;
    core::Value v = core::evaluate(*at_point(t, p, bound, memo), d);
    for (auto& c : v.c) c = GiNaC::normal(substitute(c, p));
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The claim's conditions, instantiated, hold at p (the step's own and its premises the
// sampler has made hold).
bool instance_holds_at(const core::Theorem& lemma, const std::vector<core::Replacement>& s,
                       const ExactPoint& p) {
  GiNaC::exmap values;
  for (const auto& r : s) {
    const auto v = value_at(r.term, p);
    if (!v) return false;  // undefined there
    const auto ls = leaves(r.generic);
    for (std::size_t k = 0; k < ls.size(); ++k) values[ls[k]->atom] = v->c[k];
  }
  for (const auto& c : lemma.nonzero()) {
    bool exact = true;
    if (is_zero_at(substitute(c.subs(values), p), {}, exact) || !exact) return false;
  }
  for (const auto& c : lemma.nonnegative()) {
    const GiNaC::ex e = GiNaC::normal(substitute(c.subs(values), p));
    if (!is_a<GiNaC::numeric>(e) || GiNaC::ex_to<GiNaC::numeric>(e).is_negative()) return false;
  }
  return true;
}

// The step's own conditions (what the rule evaluated besides the claim: the untouched subterms)
// are those of the theorem that are not the claim's, instantiated.
bool from_lemma(const GiNaC::ex& c, const core::Theorem& lemma, const GiNaC::exmap& values) {
  for (const auto* list : {&lemma.nonzero(), &lemma.nonnegative()})
    for (const auto& l : *list)
      if (l.subs(values, GiNaC::subs_options::no_pattern).is_equal(c)) return true;
  return false;
}

// A witness, a point where the assumptions and every condition hold (the sampler makes the
// assumptions and the step's own conditions hold exactly; the claim's, instantiated, are
// tested there), and the Eigen cross-check at admissible points, as check_step has for its
// own proofs.
void admissible_and_twin(StepResult& r, const core::Theorem& t, const core::Theorem& lemma,
                         const std::vector<core::Replacement>& s,
                         const std::vector<GiNaC::ex>& nonzero,
                         const std::vector<GiNaC::ex>& nonnegative, const sema::Program& program,
                         const CheckOptions& options) {
  std::vector<Condition> premises, all;
  for (const auto& p : t.statement().premises())
    for (const auto& c : premise_conditions(p)) premises.push_back(c);
  all = premises;
  for (const auto& c : nonzero) all.push_back({Condition::Kind::nonzero, c});
  for (const auto& c : nonnegative) all.push_back({Condition::Kind::nonnegative, c});
  std::vector<GiNaC::symbol> symbols = core::symbols_of(*t.lhs_term());
  for (const auto& x : core::symbols_of(*t.rhs_term()))
    if (std::none_of(symbols.begin(), symbols.end(),
                     [&](const GiNaC::symbol& y) { return y.is_equal(x); }))
      symbols.push_back(x);
  std::vector<GiNaC::ex> expressions;
  for (const auto& c : all) expressions.push_back(c.e);
  const auto angles = angle_symbols(expressions);
  std::optional<ExactPoint> witness;
  ConstrainedSampler sampler(program, options.seed + 2, all);
  for (unsigned n = 0; n < 16 && !witness; ++n)
    if (auto p = sampler.point(n, symbols, angles);
        p && defined_at(t.statement().domain(), *p) && instance_holds_at(lemma, s, *p))
      witness = *p;
  if (witness)
    r.witness = describe_point(*witness, program);
  else
    r.no_admissible_point = true;
  ConstrainedSampler twin_sampler(program, options.seed + 1, premises);
  unsigned next = 0;
  auto draw = [&](std::uint64_t) -> std::optional<GiNaC::exmap> {
    for (unsigned tries = 0; tries < 8; ++tries)
      if (auto p = twin_sampler.point(next++, symbols, angles)) return *p;
    return std::nullopt;
  };
  using Draw = std::function<std::optional<GiNaC::exmap>(std::uint64_t)>;
  r.cross_check =
      twin_agrees(*t.lhs_term(), *t.rhs_term(), symbols, t.statement().domain(), options.seed,
                  options.twin_points, premises.empty() ? Draw() : Draw(draw));
  if (r.cross_check.points == 0 && witness)
    r.cross_check =
        twin_agrees(*t.lhs_term(), *t.rhs_term(), symbols, t.statement().domain(), options.seed, 1,
                    [&](std::uint64_t) -> std::optional<GiNaC::exmap> { return *witness; });
  if (r.cross_check.points == 0) r.no_admissible_point = true;
}

// A proof by an instance, recorded as check_step records its own: the conditions as the claim
// showed them with the replacements written in (the instance's own printed as usual), a witness
// where all of them and the assumptions hold, and the Eigen cross-check at admissible points.
// Nothing here prints or substitutes into the instantiated conditions' expressions, which for
// a long product are far too large to expand.
StepResult record_instance(const core::Theorem& t, const StepResult& lemma,
                           const std::vector<core::Replacement>& s, const std::string& text,
                           const sema::Program& program, const CheckOptions& options) {
  StepResult r = StepResult::for_step(t.lhs_term(), t.rhs_term());
  if (!r.set_proved(t)) throw std::logic_error("check_cited: a theorem about another step");
  r.instance = text;
  r.used = t.hypotheses();
  r.type = sema::type_name(t.lhs_term()->type);
  Renaming by;
  GiNaC::exmap values;
  for (std::size_t i = 0; i < s.size(); ++i) {
    add_renaming(s[i], program, by);
    core::Domain d;
    const core::Value v = core::evaluate(*s[i].term, d);
    const auto ls = leaves(s[i].generic);
    for (std::size_t k = 0; k < ls.size(); ++k) values[ls[k]->atom] = v.c[k];
  }
  const TextPrinter printer(program);
  std::vector<GiNaC::ex> own_nonzero, own_nonnegative;
  for (const auto& c : t.nonzero())
    if (!from_lemma(c, *lemma.theorem(), values)) own_nonzero.push_back(c);
  for (const auto& c : t.nonnegative())
    if (!from_lemma(c, *lemma.theorem(), values)) own_nonnegative.push_back(c);
  for (const auto& c : own_nonzero) r.nonzero.push_back(printer.print(c) + " != 0");
  for (const auto& c : own_nonnegative) r.nonnegative.push_back(printer.print(c) + " >= 0");
  r.shown_conditions =
      show_conditions(own_nonzero, own_nonnegative, recogniser_for(program), printer);
  for (const auto& c : lemma.shown_conditions) {
    ShownCondition mine = c;
    mine.text = renamed(c.text, by);
    mine.lhs = renamed(c.lhs, by);
    (c.nonzero ? r.nonzero : r.nonnegative).push_back(mine.text);
    r.shown_conditions.push_back(mine);
  }
  std::sort(r.nonzero.begin(), r.nonzero.end());
  std::sort(r.nonnegative.begin(), r.nonnegative.end());
  std::sort(r.shown_conditions.begin(), r.shown_conditions.end(),
            [](const auto& a, const auto& b) { return a.text < b.text; });
  // a condition of the step's own that the claim's, renamed, states again is shown once
  r.nonzero.erase(std::unique(r.nonzero.begin(), r.nonzero.end()), r.nonzero.end());
  r.nonnegative.erase(std::unique(r.nonnegative.begin(), r.nonnegative.end()), r.nonnegative.end());
  r.shown_conditions.erase(
      std::unique(r.shown_conditions.begin(), r.shown_conditions.end(),
                  [](const auto& a, const auto& b) { return a.text == b.text; }),
      r.shown_conditions.end());
  admissible_and_twin(r, t, *lemma.theorem(), s, own_nonzero, own_nonnegative, program, options);
  return r;
}

// The theorem of the instance of one of the claim's proved steps, with that step's result, or
// nullopt; `proved` says whether the claim had a proved step at all.
using Found = std::pair<core::Theorem, const StepResult*>;
std::optional<Found> instance_of(const sema::CheckedBlock& claim,
                                 const std::vector<core::Replacement>& s,
                                 const sema::CheckedStep& st,
                                 const std::vector<core::PremiseTerm>& premises,
                                 const CheckOptions& options, Lemmas& lemmas, bool& proved,
                                 std::string& why) {
  proved = false;
  for (const auto& cs : claim.steps) {
    const StepResult& lemma = lemmas.result(claim, cs);
    if (lemma.verdict() != check::Verdict::proved || !lemma.theorem()) continue;
    proved = true;
    if (auto t = core::instantiate(*lemma.theorem(), claim.ast->name.text, s, st.lhs, st.rhs,
                                   premises, options.limits, why))
      return Found{*t, &lemma};
  }
  return std::nullopt;
}

// ---- matching `by NAME` without a substitution (a proposer: the core checks what it finds) ----

bool same_leaves(const TermPtr& u, const TermPtr& g) {
  if (u->op != g->op || u->args.size() != g->args.size()) return false;
  if (u->op == core::Op::symbol) return u->atom.is_equal(g->atom);
  for (std::size_t i = 0; i < u->args.size(); ++i)
    if (!same_leaves(u->args[i], g->args[i])) return false;
  return true;
}

bool equal_terms(const TermPtr& a, const TermPtr& b) {
  if (a == b) return true;
  if (a->op != b->op || !(a->type == b->type) || a->n != b->n || !a->atom.is_equal(b->atom) ||
      a->args.size() != b->args.size())
    return false;
  for (std::size_t i = 0; i < a->args.size(); ++i)
    if (!equal_terms(a->args[i], b->args[i])) return false;
  return true;
}

// First-order matching: the claim's generics (whole) are the pattern's variables.
bool match(const TermPtr& p, const TermPtr& t, const sema::CheckedBlock& claim,
           std::vector<TermPtr>& bound) {
  for (std::size_t i = 0; i < claim.generics.size(); ++i)
    if (same_leaves(p, claim.generics[i].second)) {
      if (!(t->type == p->type)) return false;
      if (!bound[i]) bound[i] = t;
      return equal_terms(bound[i], t);
    }
  if (p->op != t->op || !(p->type == t->type) || p->n != t->n || !p->atom.is_equal(t->atom) ||
      p->args.size() != t->args.size())
    return false;
  for (std::size_t i = 0; i < p->args.size(); ++i)
    if (!match(p->args[i], t->args[i], claim, bound)) return false;
  return true;
}

void subterms(const TermPtr& t, std::vector<TermPtr>& out, std::set<const core::Term*>& seen) {
  if (out.size() >= 4000 || !seen.insert(t.get()).second) return;
  out.push_back(t);
  for (const auto& a : t->args) subterms(a, out, seen);
}

// The claim's sides matched against the step's subterms, each substitution found tried in the
// core, at most a few dozen of them.
std::optional<StepResult> matched_instance(const sema::Program& program,
                                           const sema::CheckedBlock& claim,
                                           const sema::CheckedStep& st,
                                           const std::vector<core::PremiseTerm>& premises,
                                           const CheckOptions& options, Lemmas& lemmas) {
  std::vector<TermPtr> targets;
  std::set<const core::Term*> seen;
  subterms(st.lhs, targets, seen), subterms(st.rhs, targets, seen);
  unsigned tries = 0;
  for (const auto& cs : claim.steps)
    for (const TermPtr& side : {cs.lhs, cs.rhs})
      for (const auto& t : targets) {
        std::vector<TermPtr> bound(claim.generics.size());
        if (!match(side, t, claim, bound)) continue;
        std::vector<core::Replacement> s;
        std::string text = claim.ast->name.text + "[";
        for (std::size_t i = 0; i < bound.size(); ++i)
          if (bound[i] &&
              !same_leaves(bound[i], claim.generics[i].second)) {  // x := x is no replacement
            s.push_back({claim.generics[i].second, bound[i]});
            text += (s.size() > 1 ? ", " : "") + claim.generics[i].first +
                    " := " + term_text(*bound[i], program);
          }
        if (++tries > 32) return std::nullopt;
        bool proved = false;
        std::string why;
        if (auto found = instance_of(claim, s, st, premises, options, lemmas, proved, why))
          return record_instance(found->first, *found->second, s, text + "]", program, options);
        if (!proved) return std::nullopt;
      }
  return std::nullopt;
}

// Only the search for a counterexample, for a cited instance that does not give the step: exact
// points where the assumptions hold, the sides evaluated there from their terms. Refuted at one
// where they differ (an exact one preferred), else unknown. No residual: a cited instance's
// sides are products too large to normalise within a step's budget.
StepResult refuted_by_points(const sema::CheckedStep& st,
                             const std::vector<sema::Assumption>& assumptions,
                             const sema::Program& program, const CheckOptions& options) {
  StepResult r = StepResult::for_step(st.lhs, st.rhs);
  r.set_unproved(Unproved::unknown);
  r.cross_check.agrees = true;  // unknown makes no claim for the twin to contradict
  r.type = sema::type_name(st.lhs->type);
  const TermPtr zero = core::Term::make(core::Op::number, core::Type::scalar(), {}, 0);
  const core::Statement premises =
      core::state(zero, zero, premise_terms(assumptions), options.limits);
  std::vector<Condition> conditions;
  std::vector<GiNaC::ex> expressions;
  for (const auto& p : premises.premises())
    for (const auto& c : premise_conditions(p)) conditions.push_back(c), expressions.push_back(c.e);
  std::vector<GiNaC::symbol> symbols;
  std::vector<const core::Term*> terms{st.lhs.get(), st.rhs.get()};
  for (const auto& a : assumptions) terms.push_back(a.lhs.get()), terms.push_back(a.rhs.get());
  for (const auto* t : terms)
    for (const auto& x : core::symbols_of(*t))
      if (std::none_of(symbols.begin(), symbols.end(),
                       [&](const GiNaC::symbol& y) { return y.is_equal(x); }))
        symbols.push_back(x);
  ConstrainedSampler sampler(program, options.seed, conditions);
  const auto angles = angle_symbols(expressions);
  for (unsigned n = 0; n < options.samples && !(r.counterexample && r.counterexample->exact); ++n) {
    const auto p = sampler.point(n, symbols, angles);
    const auto l = p ? value_at(st.lhs, *p) : std::nullopt,
               rr = l ? value_at(st.rhs, *p) : std::nullopt;
    if (!rr) continue;
    bool exact = true, differs = false;
    for (std::size_t i = 0; i < l->c.size(); ++i)
      differs = !is_zero_at(l->c[i] - rr->c[i], {}, exact) || differs;
    if (!differs || (r.counterexample && !exact)) continue;
    const TextPrinter printer(program);
    Counterexample ce{describe_point(*p, program),
                      printer.components(*l),
                      printer.components(*rr),
                      {},
                      {},
                      exact};
    ce.lhs_value = join_value(l->type, ce.lhs);
    ce.rhs_value = join_value(rr->type, ce.rhs);
    r.counterexample = ce;
    r.set_unproved(Unproved::refuted);
    r.cross_check = twin_confirms_difference(*st.lhs, *st.rhs, *p, *l, *rr);
  }
  return r;
}

StepResult not_proved_claim(const sema::CheckedStep& st, const sema::CheckedInstance& inst,
                            const sema::Program& program) {
  StepResult r = StepResult::for_step(st.lhs, st.rhs);
  r.set_unproved(Unproved::unknown);
  r.message = "cites the claim '" + program.blocks[inst.block].ast->name.text +
              "', which is not proved: a claim can be cited only once it is";
  return r;
}

}  // namespace

const StepResult& Lemmas::result(const sema::CheckedBlock& claim, const sema::CheckedStep& step) {
  auto it = results_.find(&step);
  if (it == results_.end()) it = results_.emplace(&step, check_(claim, step)).first;
  return it->second;
}

StepResult check_cited(const sema::Program& program, const sema::CheckedStep& st,
                       const std::vector<sema::Assumption>& premises, const CheckOptions& options,
                       Lemmas& lemmas, const std::function<StepResult()>& ordinary) {
  const auto terms = premise_terms(premises);
  std::string expected;
  try {
    for (const auto& inst : st.instances) {
      const sema::CheckedBlock& claim = program.blocks[inst.block];
      bool proved = false;
      std::string why;
      if (inst.replacements.empty()) {
        if (auto m = matched_instance(program, claim, st, terms, options, lemmas)) return *m;
        continue;
      }
      const auto replacements = core_replacements(inst);
      if (auto found = instance_of(claim, replacements, st, terms, options, lemmas, proved, why))
        return record_instance(found->first, *found->second, replacements, inst.text, program,
                               options);
      if (!proved) return not_proved_claim(st, inst, program);
      if (expected.empty()) {
        expected =
            "by " + inst.text +
            ": the step is not this instance of the claim; expected one side to be the other with ";
        for (std::size_t i = 0; i < inst.expected.size(); ++i)
          expected += (i ? ", or " : "") + inst.expected[i];
        expected += " used once (either way) inside it, the rest unchanged";
        if (why != "the step is not the instance") expected += " (" + why + ")";
      }
    }
  } catch (const core::LimitError& e) {
    StepResult r = StepResult::for_step(st.lhs, st.rhs);
    r.set_unproved(Unproved::limit);
    r.message = e.what();
    return r;
  } catch (const core::EvalError& e) {
    throw StepInputError(eval_error_code(e.kind), e.what());
  }
  if (expected.empty()) return ordinary();  // only claims cited by name, none matched: as before
  StepResult r = refuted_by_points(st, premises, program, options);
  if (r.verdict() == check::Verdict::refuted) {
    r.hints.push_back(expected);
    return r;
  }
  r.instance_error = expected;
  r.message = expected;
  return r;
}

}  // namespace dc::check

#include "check/settle.h"

#include <algorithm>

#include "check/certified_sign.h"
#include "check/infeasibility_search.h"
#include "check/inverse_labels.h"

namespace dc::check {

namespace {

using core::Constraint;

// Settling is a side question: a small budget, so that a hard one costs a fraction of a second
search::Budget settle_budget() {
  search::Budget b;
  b.max_seconds = 0.5;
  b.max_basis = 120;
  b.max_pairs = 2000;
  return b;
}

// Discharging is only presentation (a condition the witness shows can hold is still true as
// stated): a tenth of a second per condition. Measured: double_angle's |m x n|^2 != 0 under
// four premises spent the whole 0.5 s without an answer.
search::Budget discharge_budget() {
  search::Budget b = settle_budget();
  b.max_seconds = 0.1;
  return b;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

// the certificate's p in the original atoms (sqrt(x) + 1, not %t1 + 1), and what its fresh
// variables stand for (%w1 + %w2 = 0, where %w1 = 1/x >= 0, %w2 = -1/x >= 0)
std::string printed_certificate(const core::Infeasibility& why, const core::RealSystem& sys,
                                const core::Setting& s, const TextPrinter& printer) {
  GiNaC::exmap back;
  for (const auto& v : s.abstraction().variables()) back[v.var] = v.atom;
  std::string text = printer.print(why.certificate().subs(back));
  std::vector<std::string> meanings;
  for (const auto& [v, meaning] : sys.fresh())
    if (why.certificate().has(v)) {
      const bool signed_slack = v.get_name()[1] == 'w';
      meanings.push_back(v.get_name() + " = " + printer.print(meaning.subs(back)) +
                         (signed_slack ? " >= 0" : ""));
    }
  text += " = 0";
  if (!meanings.empty()) text += ", where " + join(meanings);
  return text;
}

struct Discharger {
  const SettleInput& in;
  const core::Setting& setting;
  core::Theorem theorem;
  std::vector<std::string> notes;
  std::vector<GiNaC::ex> discharged_nonzero;          // as the core discharged them
  const std::vector<InverseLabel>* labels = nullptr;  // det(M) of the step's inverses

  // without premises only the term-by-term argument (a^2 + 1 != 0), unless relations of roots
  // or angles may decide it (sin^2 + cos^2 != 0)
  bool cheap() const { return setting.premises().empty() && setting.abstraction().trivial(); }
  // a Groebner basis with a large condition costs more than the rest of the step: those are
  // settled by a witness point (or the infeasibility of all of them together) instead
  static bool small(const GiNaC::ex& c) {
    const GiNaC::ex x = GiNaC::expand(c);
    return !is_a<GiNaC::add>(x) || x.nops() <= 16;
  }

  std::string reason(const core::Infeasibility& why) const {
    return why.premises().empty() ? "never fails" : "by " + join(why.premises());
  }

  void nonzero(const GiNaC::ex& c) {
    const auto sys = core::make_real_system(setting, {{Constraint::Kind::zero, c}});
    const auto why = find_infeasibility(sys, discharge_budget(), cheap() || !small(c));
    if (!why) return;
    if (auto t = core::discharge(theorem, *why)) {
      theorem = *t;
      discharged_nonzero.push_back(c);
      notes.push_back(note(c, *why));
    }
  }

  // "c != 0 (never fails)"; an inverse's "det(I3 - S(a)) != 0 (never fails: |a|^2 + 1)"
  std::string note(const GiNaC::ex& c, const core::Infeasibility& why) const {
    const InverseLabel* l = labels ? label_for(*labels, c) : nullptr;
    if (!l) return in.printer.print(c) + " != 0 (" + reason(why) + ")";
    std::string text = l->text + " != 0 (" + reason(why) + ": ";
    text += in.printer.print(*recogniser_for(in.program).scalar(c));
    text += ")";
    return text;
  }

  void nonnegative(const GiNaC::ex& d) {
    const auto sys = core::make_real_system(setting, {{Constraint::Kind::positive, -d}});
    const auto why = find_infeasibility(sys, discharge_budget(), cheap() || !small(d));
    if (!why) return;
    if (auto t = core::discharge(theorem, *why)) {
      theorem = *t;
      // a sum of squares and the like is not worth a note: it was never printed
      if (!why->premises().empty())
        notes.push_back(in.printer.print(d) + " >= 0 (" + reason(*why) + ")");
    }
  }
};

// Whether a factor f of a remaining condition is implied where the theorem holds, so that the
// printed conditions may leave it out: f is (up to a constant) a condition the core discharged,
// or the core accepts a certificate that the premises and f = 0 have no real point, using only
// premises the theorem already names (the printed "using ..." stays complete).
bool factor_implied(Discharger& d, const GiNaC::ex& f) {
  for (const auto& c : d.discharged_nonzero)
    if (proportional(f, c)) return true;
  if (d.setting.premises().empty()) return false;
  for (const auto& c : d.theorem.nonzero())
    if (proportional(f, c)) return false;  // tried whole, above
  if (!Discharger::small(f)) return false;
  const auto sys = core::make_real_system(d.setting, {{Constraint::Kind::zero, f}});
  const auto why = find_infeasibility(sys, discharge_budget(), d.cheap());
  if (!why) return false;
  const auto& named = d.theorem.hypotheses();
  for (const auto& p : why->premises())
    if (std::find(named.begin(), named.end(), p) == named.end()) return false;
  d.notes.push_back(d.in.printer.print(f) + " != 0 (" + d.reason(*why) + ")");
  return true;
}

// The factors of an inverse's determinant among the shown conditions become one det(M) != 0, M
// as written (the same set of points: the factors not shown never vanish or are implied, and
// det(M) != 0 implies each factor's). Its form (what LaTeX prints) stays a polynomial.
void label_inverses(std::vector<ShownCondition>& shown, const std::vector<InverseLabel>& labels,
                    const Recogniser& recogniser, const TextPrinter& printer) {
  for (const auto& l : labels) {
    std::vector<std::string> factors;
    for (const auto& f : condition_factors({l.determinant}))
      factors.push_back(show_condition(f, true, recogniser, printer).text);
    const auto of_det = [&](const ShownCondition& c) {
      return c.nonzero && std::find(factors.begin(), factors.end(), c.text) != factors.end();
    };
    const auto n = std::count_if(shown.begin(), shown.end(), of_det);
    if (n == 0) continue;
    // one factor (s for det(s*I3) = s^3) keeps its form, for LaTeX; several are the polynomial
    ShownCondition c = n == 1 ? *std::find_if(shown.begin(), shown.end(), of_det)
                              : show_condition(l.determinant, true, recogniser, printer);
    shown.erase(std::remove_if(shown.begin(), shown.end(), of_det), shown.end());
    c.text = l.text + " != 0";
    shown.push_back(c);
  }
  std::sort(shown.begin(), shown.end(),
            [](const ShownCondition& a, const ShownCondition& b) { return a.text < b.text; });
}

std::vector<Condition> sampler_conditions(const core::Theorem& t,
                                          const std::vector<Condition>& premises) {
  std::vector<Condition> all = premises;
  for (const auto& c : t.nonzero()) all.push_back({Condition::Kind::nonzero, c});
  for (const auto& d : t.nonnegative()) all.push_back({Condition::Kind::nonnegative, d});
  return all;
}

// every symbol the same small integer: the points on the boundary the random ones miss
// (x = 0 for x <= 0 and x >= 0)
std::optional<ExactPoint> constant_point(const ConstrainedSampler& sampler, const core::Theorem& t,
                                         const SettleInput& in) {
  for (const int c : {0, 1, -1, 2}) {
    ExactPoint p;
    for (const auto& s : in.symbols) p[s] = c;
    if (sampler.satisfies(p) && defined_at(t.statement().domain(), p)) return p;
  }
  return std::nullopt;
}

std::optional<ExactPoint> find_witness(const core::Theorem& t, const SettleInput& in) {
  ConstrainedSampler sampler(in.program, in.seed + 2, sampler_conditions(t, in.premise_conditions));
  for (unsigned n = 0; n < 16; ++n) {
    // point() returns only points that satisfy every condition given to the sampler, exactly
    // or certified: the premises and the proof's remaining conditions (which, with the
    // discharged ones the premises imply, are the domain's)
    if (auto p = sampler.point(n, in.symbols, in.angles)) return p;
  }
  return constant_point(sampler, t, in);
}

std::vector<Constraint> remaining_conditions(const core::Theorem& t) {
  std::vector<Constraint> out;
  for (const auto& c : t.nonzero()) out.push_back({Constraint::Kind::nonzero, c});
  for (const auto& d : t.nonnegative()) out.push_back({Constraint::Kind::nonnegative, d});
  return out;
}

std::string vacuity_message(const core::Infeasibility& why, const core::RealSystem& sys,
                            const core::Setting& s, const TextPrinter& printer) {
  std::vector<std::string> conditions;
  const auto& cs = why.constraints();
  for (std::size_t k : why.used_constraints())
    conditions.push_back(printer.print(cs[k].e) +
                         (cs[k].kind == Constraint::Kind::nonzero ? " != 0" : " >= 0"));
  const std::string where =
      why.premises().empty() ? "" : " where " + join(why.premises()) + " hold";
  if (conditions.size() == 1 && cs[why.used_constraints()[0]].kind == Constraint::Kind::nonzero)
    return "undefined wherever the assumptions hold: " +
           printer.print(cs[why.used_constraints()[0]].e) + " = 0" +
           (why.premises().empty() ? " everywhere" : " follows from " + join(why.premises())) +
           (why.certificate().is_equal(1)
                ? ""
                : " (with it, " + printed_certificate(why, sys, s, printer) + ")");
  return "the conditions " + join(conditions) + " never hold" + where + " (they imply " +
         printed_certificate(why, sys, s, printer) + ", which has no real solution)";
}

std::vector<GiNaC::ex> condition_expressions(const core::Theorem& t) {
  std::vector<GiNaC::ex> all = t.nonzero();
  all.insert(all.end(), t.nonnegative().begin(), t.nonnegative().end());
  return all;
}

}  // namespace

std::optional<std::string> contradiction(const core::Statement& statement,
                                         const TextPrinter& printer) {
  if (statement.premises().empty()) return std::nullopt;
  const core::Setting s = core::make_premise_setting(statement, {});
  const core::RealSystem sys = core::make_real_system(s, {});
  const auto why = find_infeasibility(sys, settle_budget());
  if (!why) return std::nullopt;
  return "the assumptions " + join(why->premises()) + " contradict each other: they imply " +
         printed_certificate(*why, sys, s, printer) + ", which has no real solution";
}

Settled settle(const core::Theorem& theorem, const SettleInput& in) {
  Settled out;
  out.theorem = theorem;
#ifdef DERIVCHECK_SABOTAGE_NO_VACUITY
  return out;  // a sabotaged build, made only in tests/sabotage: the suite must notice
#endif
  const bool no_premises = theorem.statement().premises().empty();
  if (theorem.nonzero().empty() && theorem.nonnegative().empty() && no_premises) return out;
  const core::Setting setting =
      core::make_premise_setting(theorem.statement(), condition_expressions(theorem));
  const auto labels =
      inverse_labels({theorem.lhs_term().get(), theorem.rhs_term().get()}, in.program);
  Discharger d{in, setting, theorem, {}, {}, &labels};
  for (const auto& c : theorem.nonzero()) d.nonzero(c);
  for (const auto& e : theorem.nonnegative()) d.nonnegative(e);
  if (!d.theorem.nonzero().empty() || !d.theorem.nonnegative().empty()) {
    const Recogniser& recogniser = recogniser_for(in.program);
    out.shown =
        show_conditions(d.theorem.nonzero(), d.theorem.nonnegative(), recogniser, in.printer,
                        [&](const GiNaC::ex& f) { return factor_implied(d, f); });
    label_inverses(out.shown, labels, recogniser, in.printer);
  }
  out.theorem = d.theorem;
  out.discharged = d.notes;
  const core::Theorem& t = *out.theorem;
  if (t.nonzero().empty() && t.nonnegative().empty() && no_premises) return out;
  if ((out.witness = find_witness(t, in))) return out;
  if (auto c = contradiction(t.statement(), in.printer)) {
    out.status = Settled::Status::contradiction;
    out.message = *c;
    return out;
  }
  const core::RealSystem sys = core::make_real_system(setting, remaining_conditions(t));
  const auto why = find_infeasibility(sys, settle_budget());
  if (why && !why->used_constraints().empty()) {
    out.status = Settled::Status::vacuous;
    out.message = vacuity_message(*why, sys, setting, in.printer);
    return out;
  }
  out.status = Settled::Status::unsettled;
  out.message = "no admissible point found for the conditions";
  return out;
}

}  // namespace dc::check

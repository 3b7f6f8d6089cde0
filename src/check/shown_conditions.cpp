#include "check/shown_conditions.h"

#include <algorithm>

#include "core/positivity.h"
#include "search/factor.h"

namespace dc::check {

namespace {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;

// Past this many terms a numerator is not factored here (nor read back: the reports elide it).
constexpr std::size_t kFactorTerms = 4000;

std::size_t term_count(const ex& e) { return is_a<GiNaC::add>(e) ? e.nops() : 1; }

// Square roots and functions as fresh variables, so that FLINT can factor what holds them:
// sqrt(x) -> r, x^(3/2) -> r^3, sin(t) -> s. One variable per atom across every condition.
class Atoms {
 public:
  ex replace(const ex& e) {
    if (is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1))) {
      const numeric n = GiNaC::ex_to<numeric>(e.op(1));
      if (!n.is_integer() && n.denom() == 2)
        return GiNaC::pow(variable(GiNaC::sqrt(e.op(0)), e.op(0)), n.numer());
      if (n.is_integer()) return GiNaC::pow(replace(e.op(0)), e.op(1));
    }
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
      ex out = is_a<GiNaC::add>(e) ? ex(0) : ex(1);
      for (std::size_t i = 0; i < e.nops(); ++i)
        out = is_a<GiNaC::add>(e) ? out + replace(e.op(i)) : out * replace(e.op(i));
      return out;
    }
    if (is_a<GiNaC::symbol>(e) || is_a<numeric>(e)) return e;
    return variable(e, ex());  // sin(t), abs(x), pi ...: an atom
  }
  /// What a factor that is one of the variables says: sqrt(x) != 0 is x != 0.
  std::optional<ex> radicand(const ex& f) const {
    for (const auto& a : atoms_)
      if (f.is_equal(a.var) && !a.radicand.is_zero()) return a.radicand;
    return std::nullopt;
  }
  ex back(const ex& e) const {
    GiNaC::exmap m;
    for (const auto& a : atoms_) m[a.var] = a.atom;
    return GiNaC::expand(e.subs(m));
  }

 private:
  struct Atom {
    ex atom, radicand;
    GiNaC::symbol var;
  };
  ex variable(const ex& atom, const ex& radicand) {
    for (const auto& a : atoms_)
      if (a.atom.is_equal(atom)) return a.var;
    atoms_.push_back({atom, radicand, GiNaC::symbol("%a" + std::to_string(atoms_.size()))});
    return atoms_.back().var;
  }
  std::vector<Atom> atoms_;
};

void add_once(std::vector<ex>& out, const ex& f) {
  if (is_a<numeric>(f)) return;
  for (const auto& g : out)
    if (proportional(f, g)) return;
  out.push_back(f);
}

}  // namespace

bool proportional(const ex& a, const ex& b) {
  if (a.is_equal(b)) return true;
  if (term_count(GiNaC::expand(a)) != term_count(GiNaC::expand(b))) return false;
  try {
    const ex r = GiNaC::normal(a / b);
    return is_a<numeric>(r) && !r.is_zero();
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<ex> condition_factors(const std::vector<ex>& nonzero) {
  std::vector<ex> out;
  std::vector<ex> unsplit;
  for (const auto& c : nonzero) {
    try {
      unsplit.push_back(GiNaC::expand(GiNaC::normal(c).numer()));
    } catch (const std::exception&) {
      unsplit.push_back(c);
    }
  }
  // a radicand found as a factor is factored in the next round (sqrt(|x|^2|y|^2) -> |x|^2, |y|^2)
  for (int round = 0; round < 3 && !unsplit.empty(); ++round) {
    Atoms atoms;
    std::vector<ex> polys, whole;
    for (const auto& n : unsplit) {
      if (term_count(n) > kFactorTerms)
        whole.push_back(n);
      else
        polys.push_back(atoms.replace(n));
    }
    for (const auto& w : whole) add_once(out, w);
    const auto factors = search::numerator_factors(polys);
    std::vector<ex> next;
    for (std::size_t i = 0; i < polys.size(); ++i) {
      if (!factors[i]) {
        add_once(out, atoms.back(polys[i]));
        continue;
      }
      for (const auto& f : *factors[i]) {
        if (auto r = atoms.radicand(f))
          next.push_back(GiNaC::expand(*r));
        else
          add_once(out, atoms.back(f));
      }
    }
    unsplit = next;
  }
  for (const auto& n : unsplit) add_once(out, n);
  return out;
}

ShownCondition show_condition(const ex& lhs_in, bool nonzero, const Recogniser& recogniser,
                              const TextPrinter& printer) {
  ex lhs = lhs_in;
  // a factor's sign is FLINT's choice; for != 0 the one that prints without a leading minus
  if (nonzero && printer.print(lhs).rfind('-', 0) == 0) lhs = GiNaC::expand(-lhs);
  ShownCondition c;
  c.nonzero = nonzero;
  c.lhs = recogniser.scalar(lhs);
  if (c.lhs->kind == Form::Kind::sum && c.lhs->args.size() >= 2) {
    const Form& last = *c.lhs->args.back();
    if (last.kind == Form::Kind::poly && is_a<numeric>(last.leaf)) {
      c.rhs = -GiNaC::ex_to<numeric>(last.leaf);
      std::vector<FormPtr> rest(c.lhs->args.begin(), c.lhs->args.end() - 1);
      c.lhs = rest.size() == 1 ? rest[0] : Form::make(Form::Kind::sum, rest);
    }
  }
  c.text = printer.print(*c.lhs) + (nonzero ? " != " : " >= ") + printer.print(ex(c.rhs));
  return c;
}

std::vector<ShownCondition> show_conditions(const std::vector<ex>& nonzero,
                                            const std::vector<ex>& nonnegative,
                                            const Recogniser& recogniser,
                                            const TextPrinter& printer,
                                            const std::function<bool(const ex&)>& implied) {
  std::vector<ShownCondition> out;
  const core::SignFacts none;
  for (const auto& f : condition_factors(nonzero)) {
    if (core::termwise_positive(f, none) || core::termwise_positive(GiNaC::expand(-f), none))
      continue;  // never 0
    if (implied && implied(f)) continue;
    out.push_back(show_condition(f, true, recogniser, printer));
  }
  for (const auto& e : nonnegative) {
    if (core::termwise_nonnegative(GiNaC::expand(e), none)) continue;
    out.push_back(show_condition(e, false, recogniser, printer));
  }
  std::sort(out.begin(), out.end(),
            [](const ShownCondition& a, const ShownCondition& b) { return a.text < b.text; });
  out.erase(std::unique(
                out.begin(), out.end(),
                [](const ShownCondition& a, const ShownCondition& b) { return a.text == b.text; }),
            out.end());
  return out;
}

}  // namespace dc::check

#include "check/canonical_form.h"

#include <stdexcept>
#include <vector>

#include "core/fraction.h"
#include "core/symbol_order.h"

namespace dc::check {

using GiNaC::ex;
using GiNaC::is_a;

namespace {

// Replaces the atoms of e that are not polynomial by variables named after their keys (a
// printer's counterpart of core::Abstraction, which has its own names and defining relations): a root
// b^(p/q) becomes v^p with v standing for b^(1/q), so that sqrt(s) and 1/sqrt(s) share one.
class AtomVariables {
 public:
  ex abstract(const ex& e) {
    if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return e;
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
      GiNaC::exvector ops;
      ops.reserve(e.nops());
      for (std::size_t i = 0; i < e.nops(); ++i) ops.push_back(abstract(e.op(i)));
      if (is_a<GiNaC::add>(e)) return GiNaC::dynallocate<GiNaC::add>(ops);
      return GiNaC::dynallocate<GiNaC::mul>(ops);
    }
    if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      if (n.is_integer()) return GiNaC::pow(abstract(e.op(0)), n);
      if (n.is_rational()) {
        const ex v = variable(GiNaC::pow(e.op(0), GiNaC::numeric(1) / n.denom()));
        if (n.denom() == 2) note_square_root(v, e.op(0));
        return GiNaC::pow(v, n.numer());
      }
    }
    return variable(e);
  }

  ex restore(const ex& e) const { return e.subs(back_); }

  /// num/den with each square root v = sqrt(b) out of the denominator and in the numerator to
  /// the first power at most (v^2 = b): GiNaC merges sqrt(b)*sqrt(b) into b but not b/sqrt(b),
  /// so equal values can come as A*sqrt(b)/B or A*b/(B*sqrt(b)); this is one form for both.
  std::pair<ex, ex> rationalised(ex num, ex den) const {
    using GiNaC::info_flags;
    for (const auto& [v, b] : roots_) {
      // only where all three are polynomials over the rationals (sqrt(x/y): the radicand is not)
      if (!b.info(info_flags::rational_polynomial) || !num.info(info_flags::rational_polynomial) ||
          !den.info(info_flags::rational_polynomial))
        continue;
      const GiNaC::symbol& x = GiNaC::ex_to<GiNaC::symbol>(v);
      const ex relation = GiNaC::pow(v, 2) - b;
      const ex d = GiNaC::rem(GiNaC::expand(den), relation, x);
      const ex d0 = d.coeff(x, 0), d1 = d.coeff(x, 1);
      if (!d1.is_zero()) {
        num = GiNaC::expand(num * (d0 - d1 * v));
        den = GiNaC::expand(d0 * d0 - d1 * d1 * b);
      } else {
        den = d;
      }
      num = GiNaC::rem(GiNaC::expand(num), relation, x);
    }
    // a numerator that is a multiple of v alone reads better with v below: x/|x|, not x|x|/|x|^2
    // (but sqrt(2)*t, not 2t/sqrt(2))
    for (const auto& [v, b] : roots_) {
      const GiNaC::symbol& x = GiNaC::ex_to<GiNaC::symbol>(v);
      if (!is_a<GiNaC::numeric>(b) && !num.is_zero() && num.coeff(x, 0).is_zero())
        num = GiNaC::expand(num.coeff(x, 1) * b), den = den * v;
    }
    return core::lowest_terms(num / den);
  }

 private:
  void note_square_root(const ex& v, const ex& radicand) {
    for (const auto& [w, b] : roots_)
      if (w.is_equal(v)) return;
    roots_.emplace_back(v, abstract(radicand));
  }

  ex variable(const ex& atom) {
    for (const auto& [a, v] : atoms_)
      if (a.is_equal(atom)) return v;
    // the key sorts the variable in FLINT's ring (by name) the same way in every run
    const GiNaC::symbol v("\x01" + core::canonical_key(atom));
    atoms_.emplace_back(atom, v);
    back_[v] = atom;
    return v;
  }

  std::vector<std::pair<ex, ex>> atoms_;  // few: a linear search
  std::vector<std::pair<ex, ex>> roots_;  // v, b for v = sqrt(b), b with its atoms replaced
  GiNaC::exmap back_;
};

}  // namespace

std::pair<ex, ex> integer_coefficients(const ex& num, const ex& den) {
  ex n = GiNaC::expand(num), d = GiNaC::expand(den);
  const GiNaC::numeric cn = n.integer_content(), cd = d.integer_content();
  if (cn.is_zero() || cd.is_zero()) return {n, d};
  const GiNaC::numeric c = GiNaC::gcd(cn.numer(), cd.numer()) / GiNaC::lcm(cn.denom(), cd.denom());
  return {GiNaC::expand(n / c), GiNaC::expand(d / c)};
}

std::pair<ex, ex> canonical_fraction(const ex& e) {
  if (!core::has_atoms(e)) return core::lowest_terms(e);
  AtomVariables a;
  const auto [n, d] = core::lowest_terms(a.abstract(e));
  std::pair<ex, ex> nd{n, d};
  try {
    nd = a.rationalised(n, d);
  } catch (const std::exception&) {  // a printer never fails: the fraction as FLINT gave it
  }
  const auto& [num, den] = nd;
  return integer_coefficients(a.restore(num), a.restore(den));
}

std::pair<ex, ex> printed_fraction(const ex& e, const MonomialOrder& order) {
  const auto [n, d] = canonical_fraction(e);
  auto [num, den] = integer_coefficients(n, d);
  if (order.leads_negative(den)) num = -num, den = -den;
  return {num, den};
}

}  // namespace dc::check

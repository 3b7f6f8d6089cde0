#include "core/fraction.h"

#include "core/symbol_order.h"

namespace dc::core {

namespace {
// FLINT carries big exponents, but x^n with n past this is not worth building as a polynomial
constexpr long kMaxFlintExponent = 1L << 40;
}  // namespace

void collect_rational_symbols(const GiNaC::ex& e, std::vector<GiNaC::symbol>& out, bool& ok, ExSet& seen) {
  if (!ok || !seen.insert(e).second) return;
  if (is_a<GiNaC::symbol>(e)) {
    for (const auto& s : out)
      if (e.is_equal(s)) return;
    out.push_back(GiNaC::ex_to<GiNaC::symbol>(e));
    return;
  }
  if (is_a<GiNaC::numeric>(e)) {
    ok = GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
    return;
  }
  if (is_a<GiNaC::power>(e)) {
    if (!is_a<GiNaC::numeric>(e.op(1)) || !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
      ok = false;
      return;
    }
    collect_rational_symbols(e.op(0), out, ok, seen);
    return;
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) collect_rational_symbols(e.op(i), out, ok, seen);
    return;
  }
  ok = false;  // functions, constants such as pi, anything else
}

std::optional<Fraction> FractionConverter::convert(const GiNaC::ex& e) {
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  auto f = compute(e);
  if (f && !is_a<GiNaC::numeric>(e) && !is_a<GiNaC::symbol>(e)) memo_.emplace(e, *f);
  return f;
}

std::optional<Fraction> FractionConverter::compute(const GiNaC::ex& e) {
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e)) {
    auto p = to_poly(e, ring_);
    if (!p) return std::nullopt;
    return Fraction{std::move(*p), one()};
  }
  if (is_a<GiNaC::add>(e)) {
    std::optional<Fraction> sum;
    for (size_t i = 0; i < e.nops(); ++i) {
      auto t = convert(e.op(i));
      if (!t) return std::nullopt;
      if (!sum) {
        sum = std::move(t);
      } else if (sum->den == t->den) {
        sum->num += t->num;
      } else {
        sum = Fraction{sum->num * t->den + t->num * sum->den, sum->den * t->den};
      }
    }
    return sum;
  }
  if (is_a<GiNaC::mul>(e)) {
    Fraction prod{one(), one()};
    for (size_t i = 0; i < e.nops(); ++i) {
      auto f = convert(e.op(i));
      if (!f) return std::nullopt;
      prod = Fraction{prod.num * f->num, f->den == one() ? prod.den : prod.den * f->den};
    }
    return prod;
  }
  if (is_a<GiNaC::power>(e)) {
    auto b = convert(e.op(0));
    if (!b) return std::nullopt;
    const GiNaC::numeric& k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    // an exponent beyond a machine word is not truncated: GiNaC's exact arithmetic takes over
    if (!(GiNaC::abs(k) <= GiNaC::numeric(kMaxFlintExponent))) return std::nullopt;
    long n = k.to_long();
    if (n < 0) {
      if (b->num.is_zero()) return std::nullopt;  // division by the zero polynomial
      std::swap(b->num, b->den);
      n = -n;
    }
    return Fraction{power(b->num, n), power(b->den, n)};
  }
  return std::nullopt;
}

Poly FractionConverter::one() const {
  auto p = to_poly(1, ring_);
  return std::move(*p);
}

Poly FractionConverter::power(const Poly& base, long n) const {
  Poly result = one(), b = base;
  while (n > 0) {
    if (n & 1) result = result * b;
    n >>= 1;
    if (n) b = b * b;
  }
  return result;
}

std::optional<std::pair<GiNaC::ex, GiNaC::ex>> reduced_fraction(const GiNaC::ex& e) {
  std::vector<GiNaC::symbol> vars;
  bool ok = true;
  ExSet seen;
  collect_rational_symbols(e, vars, ok, seen);
  if (!ok) return std::nullopt;
  sort_by_name(vars);
  const PolyRing ring(vars);
  FractionConverter converter(ring);
  auto f = converter.convert(e);
  if (!f || f->den.is_zero()) return std::nullopt;
  if (f->num.is_zero()) return std::make_pair(GiNaC::ex(0), GiNaC::ex(1));
  Poly g(ring), num(ring), den(ring);
  if (!fmpq_mpoly_gcd(g.get(), f->num.get(), f->den.get(), ring.ctx())) return std::nullopt;
  // exact divisions by the gcd; a failure here would be FLINT's, and GiNaC takes over then
  if (!fmpq_mpoly_divides(num.get(), f->num.get(), g.get(), ring.ctx()) ||
      !fmpq_mpoly_divides(den.get(), f->den.get(), g.get(), ring.ctx()))
    return std::nullopt;
  // canonical: the denominator monic (1 when it is a constant), so that the same rational
  // function always gives the same pair, whatever form it came in
  Rational lc;
  fmpq_mpoly_get_term_coeff_fmpq(lc.get(), den.get(), 0, ring.ctx());
  fmpq_mpoly_scalar_div_fmpq(num.get(), num.get(), lc.get(), ring.ctx());
  fmpq_mpoly_scalar_div_fmpq(den.get(), den.get(), lc.get(), ring.ctx());
  return std::make_pair(to_ex(num), to_ex(den));
}

std::pair<GiNaC::ex, GiNaC::ex> lowest_terms(const GiNaC::ex& e) {
  if (auto f = reduced_fraction(e)) return *f;
  const GiNaC::ex nd = GiNaC::numer_denom(e);
  return {nd.op(0), nd.op(1)};
}

}  // namespace dc::core

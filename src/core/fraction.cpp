#include "core/fraction.h"

// after GiNaC's headers: FLINT defines `ulong` as a macro, which must not leak into GiNaC's
#include <flint/fmpq_mpoly.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/flint_numbers.h"
#include "core/symbol_order.h"

namespace dc::core {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// FLINT carries big exponents, but x^n with n past this is not worth building as a polynomial:
// GiNaC's exact arithmetic takes over (an exponent is never truncated)
constexpr long kMaxFlintExponent = 1L << 40;

// Q[vars] under degrevlex, vars[0] largest; FLINT wants at least one variable.
class Ring {
 public:
  explicit Ring(std::vector<GiNaC::symbol> symbols) : vars(std::move(symbols)) {
    fmpq_mpoly_ctx_init(ctx, slong(vars.empty() ? 1 : vars.size()), ORD_DEGREVLEX);
  }
  ~Ring() { fmpq_mpoly_ctx_clear(ctx); }
  Ring(const Ring&) = delete;
  Ring& operator=(const Ring&) = delete;
  const std::vector<GiNaC::symbol> vars;  // a few dozen at most: found by a linear search
  fmpq_mpoly_ctx_t ctx;
};

// An fmpq_mpoly of one ring that clears itself.
struct Poly {
  explicit Poly(const Ring& r) : ctx(r.ctx) { fmpq_mpoly_init(p, ctx); }
  ~Poly() { fmpq_mpoly_clear(p, ctx); }
  Poly(const Poly&) = delete;
  Poly& operator=(const Poly&) = delete;
  const fmpq_mpoly_ctx_struct* ctx;
  fmpq_mpoly_t p;
};

// An fmpq that clears itself.
struct Rational {
  Rational() { fmpq_init(q); }
  ~Rational() { fmpq_clear(q); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  fmpq_t q;
};

// num / den, wherever den != 0
struct Fraction {
  explicit Fraction(const Ring& r) : num(r), den(r) {}
  Poly num, den;
};

// The symbols of e, appended to out; false if e is not a rational function with rational
// coefficients in symbols. Each distinct node once: the expressions are DAGs with much sharing.
bool rational_symbols(const ex& e, std::vector<GiNaC::symbol>& out, std::unordered_set<ex>& seen) {
  if (!seen.insert(e).second) return true;
  if (is_a<GiNaC::symbol>(e)) {
    add_symbol(e, out);
    return true;
  }
  if (is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e).is_rational();
  if (is_a<GiNaC::power>(e))
    return is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_integer() &&
           rational_symbols(e.op(0), out, seen);
  if (!is_a<GiNaC::add>(e) && !is_a<GiNaC::mul>(e)) return false;  // functions, pi, ...
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (!rational_symbols(e.op(i), out, seen)) return false;
  return true;
}

// The ring of these expressions' symbols, sorted by name; nullptr unless all are rational functions.
std::unique_ptr<Ring> ring_of(std::initializer_list<ex> es) {
  std::vector<GiNaC::symbol> vars;
  std::unordered_set<ex> seen;
  for (const auto& e : es)
    if (!rational_symbols(e, vars, seen)) return nullptr;
  sort_by_name(vars);
  return std::make_unique<Ring>(std::move(vars));
}

// GiNaC's tree to fractions, every distinct subexpression once: a product of quaternions refers
// to each factor's components many times, and converting every node once keeps the work linear
// in the size of the DAG.
class Converter {
 public:
  explicit Converter(const Ring& ring) : ring_(ring) {}
  // nullptr if e divides by the zero polynomial (or is not a rational function of the ring)
  const Fraction* convert(const ex& e) {
    if (const auto it = memo_.find(e); it != memo_.end()) return it->second.get();
    auto f = std::make_unique<Fraction>(ring_);
    if (!compute(e, *f)) return nullptr;
    return memo_.emplace(e, std::move(f)).first->second.get();
  }

 private:
  bool compute(const ex& e, Fraction& out) {
    const auto* ctx = ring_.ctx;
    fmpq_mpoly_one(out.den.p, ctx);
    if (is_a<numeric>(e)) {
      Rational q;
      set_fmpq(q.q, GiNaC::ex_to<numeric>(e));
      fmpq_mpoly_set_fmpq(out.num.p, q.q, ctx);
      return true;
    }
    if (is_a<GiNaC::symbol>(e)) {
      const auto& v = ring_.vars;
      const auto i =
          std::find_if(v.begin(), v.end(), [&](const GiNaC::symbol& s) { return e.is_equal(s); });
      if (i != v.end()) fmpq_mpoly_gen(out.num.p, i - v.begin(), ctx);
      return i != v.end();
    }
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) return combine(e, out);
    if (!is_a<GiNaC::power>(e) || !is_a<numeric>(e.op(1))) return false;
    const Fraction* b = convert(e.op(0));
    const numeric& k = GiNaC::ex_to<numeric>(e.op(1));
    if (!b || !k.is_integer() || !(GiNaC::abs(k) <= numeric(kMaxFlintExponent))) return false;
    if (k.is_negative() && fmpq_mpoly_is_zero(b->num.p, ctx))
      return false;  // division by the zero polynomial
    const auto n = static_cast<ulong>(GiNaC::abs(k).to_long());
    const Poly &top = k.is_negative() ? b->den : b->num,
               &bottom = k.is_negative() ? b->num : b->den;
    return fmpq_mpoly_pow_ui(out.num.p, top.p, n, ctx) &&
           fmpq_mpoly_pow_ui(out.den.p, bottom.p, n, ctx);
  }

  // sums and products, operand by operand
  bool combine(const ex& e, Fraction& out) {
    const auto* ctx = ring_.ctx;
    const bool sum = is_a<GiNaC::add>(e);
    sum ? fmpq_mpoly_zero(out.num.p, ctx) : fmpq_mpoly_one(out.num.p, ctx);
    Poly t(ring_);
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const Fraction* f = convert(e.op(i));
      if (!f) return false;
      if (!sum) {
        fmpq_mpoly_mul(out.num.p, out.num.p, f->num.p, ctx);
        if (!fmpq_mpoly_is_one(f->den.p, ctx)) fmpq_mpoly_mul(out.den.p, out.den.p, f->den.p, ctx);
      } else if (fmpq_mpoly_equal(out.den.p, f->den.p, ctx)) {
        fmpq_mpoly_add(out.num.p, out.num.p, f->num.p, ctx);
      } else {  // a/b + c/d = (a d + c b) / (b d)
        fmpq_mpoly_mul(out.num.p, out.num.p, f->den.p, ctx);
        fmpq_mpoly_mul(t.p, f->num.p, out.den.p, ctx);
        fmpq_mpoly_add(out.num.p, out.num.p, t.p, ctx);
        fmpq_mpoly_mul(out.den.p, out.den.p, f->den.p, ctx);
      }
    }
    return true;
  }

  const Ring& ring_;
  std::unordered_map<ex, std::unique_ptr<Fraction>> memo_;
};

// The expanded GiNaC expression of p; nullopt if an exponent does not fit a machine word.
std::optional<ex> to_ex(const Poly& p, const Ring& ring) {
  std::vector<ulong> exps(ring.vars.empty() ? 1 : ring.vars.size());
  Rational c;
  GiNaC::exvector terms;
  for (slong i = 0; i < fmpq_mpoly_length(p.p, p.ctx); ++i) {
    if (!fmpq_mpoly_term_exp_fits_ui(p.p, i, p.ctx)) return std::nullopt;
    fmpq_mpoly_get_term_coeff_fmpq(c.q, p.p, i, p.ctx);
    fmpq_mpoly_get_term_exp_ui(exps.data(), p.p, i, p.ctx);
    GiNaC::exvector factors{to_numeric(fmpq_numref(c.q)) / to_numeric(fmpq_denref(c.q))};
    for (std::size_t v = 0; v < ring.vars.size(); ++v)
      if (exps[v] != 0) factors.push_back(GiNaC::pow(ring.vars[v], numeric(exps[v])));
    terms.push_back(GiNaC::mul(factors));
  }
  return GiNaC::add(terms);
}

// FLINT's lowest terms of e; nullopt where GiNaC must take over.
std::optional<std::pair<ex, ex>> reduced(const ex& e) {
  const auto ring = ring_of({e});
  if (!ring) return std::nullopt;
  Converter converter(*ring);
  const Fraction* f = converter.convert(e);
  if (!f) return std::nullopt;
  const auto* ctx = ring->ctx;
  if (fmpq_mpoly_is_zero(f->num.p, ctx)) return std::make_pair(ex(0), ex(1));
  Poly g(*ring), num(*ring), den(*ring);
  // exact divisions by the gcd; a failure here would be FLINT's, and GiNaC takes over then
  if (!fmpq_mpoly_gcd(g.p, f->num.p, f->den.p, ctx) ||
      !fmpq_mpoly_divides(num.p, f->num.p, g.p, ctx) ||
      !fmpq_mpoly_divides(den.p, f->den.p, g.p, ctx))
    return std::nullopt;
  Rational lc;  // the denominator monic
  fmpq_mpoly_get_term_coeff_fmpq(lc.q, den.p, 0, ctx);
  fmpq_mpoly_scalar_div_fmpq(num.p, num.p, lc.q, ctx);
  fmpq_mpoly_scalar_div_fmpq(den.p, den.p, lc.q, ctx);
  const auto n = to_ex(num, *ring), d = to_ex(den, *ring);
  if (!n || !d) return std::nullopt;
  return std::make_pair(*n, *d);
}

}  // namespace

std::optional<bool> equal_rational_functions(const ex& a, const ex& b) {
  const auto ring = ring_of({a, b});
  if (!ring) return std::nullopt;
  Converter c(*ring);
  const Fraction *fa = c.convert(a), *fb = c.convert(b);
  if (!fa || !fb) return std::nullopt;
  const auto* ctx = ring->ctx;
  if (fmpq_mpoly_equal(fa->den.p, fb->den.p, ctx))
    return fmpq_mpoly_equal(fa->num.p, fb->num.p, ctx) != 0;
  Poly l(*ring), r(*ring);
  fmpq_mpoly_mul(l.p, fa->num.p, fb->den.p, ctx);
  fmpq_mpoly_mul(r.p, fb->num.p, fa->den.p, ctx);
  return fmpq_mpoly_equal(l.p, r.p, ctx) != 0;
}

bool identically_zero(const ex& e) {
  if (const auto zero = equal_rational_functions(e, 0)) return *zero;
  return GiNaC::normal(GiNaC::expand(e)).is_zero();
}

std::pair<ex, ex> lowest_terms(const ex& e) {
  if (auto f = reduced(e)) return *f;
  const ex nd = GiNaC::numer_denom(e);
  return {nd.op(0), nd.op(1)};
}

ex numerator(const ex& e) {
  if (const auto ring = ring_of({e})) {
    Converter converter(*ring);
    if (const Fraction* f = converter.convert(e))
      if (auto n = to_ex(f->num, *ring)) return *n;
  }
  return GiNaC::expand(GiNaC::normal(e).numer());
}

// core/flint_numbers.h
bool fits_long(const GiNaC::numeric& n) {
  return n >= GiNaC::numeric(LONG_MIN) && n <= GiNaC::numeric(LONG_MAX);
}

void set_fmpq(fmpq* out, const GiNaC::numeric& n) {
  const GiNaC::numeric num = n.numer(), den = n.denom();
  if (fits_long(num) && fits_long(den)) {
    fmpq_set_si(out, num.to_long(), static_cast<ulong>(den.to_long()));
    return;
  }
  std::ostringstream os;
  os << num << '/' << den;  // GiNaC prints exact integers in plain decimal
  if (fmpq_set_str(out, os.str().c_str(), 10) != 0)
    throw std::logic_error("FLINT cannot read the number " + os.str());
}

GiNaC::numeric to_numeric(const fmpz* z) {
  if (fmpz_fits_si(z)) return GiNaC::numeric(fmpz_get_si(z));
  char* s = fmpz_get_str(nullptr, 10, z);
  const GiNaC::numeric n(s);
  flint_free(s);
  return n;
}

}  // namespace dc::core

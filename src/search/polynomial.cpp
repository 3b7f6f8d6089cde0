#include "search/polynomial.h"

#include "core/flint_numbers.h"

#include <climits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace dc::search {

using core::fits_long;
using core::set_fmpq;
using core::to_numeric;

namespace {

// An exponent vector as fmpz, in the pointer-array form FLINT's *_exp_fmpz functions take.
struct Exponents {
  explicit Exponents(std::size_t n) : values(n), ptrs(n) {
    for (std::size_t i = 0; i < n; ++i) {
      fmpz_init(&values[i]);
      ptrs[i] = &values[i];
    }
  }
  ~Exponents() {
    for (auto& z : values) fmpz_clear(&z);
  }
  Exponents(const Exponents&) = delete;
  Exponents& operator=(const Exponents&) = delete;
  std::vector<fmpz> values;
  std::vector<fmpz*> ptrs;
};

// Builds e into out, walking GiNaC's tree; false (out unspecified) when e is not a polynomial.
bool build(const GiNaC::ex& e, const PolyRing& ring, Poly& out) {
  const auto* ctx = ring.ctx();
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_rational()) return false;  // floats and complex numbers have no place in Q[vars]
    Rational q;
    set_fmpq(q.get(), n);
    fmpq_mpoly_set_fmpq(out.get(), q.get(), ctx);
    return true;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto i = ring.index_of(e);
    if (!i) return false;
    fmpq_mpoly_gen(out.get(), static_cast<slong>(*i), ctx);
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_exactly_a<GiNaC::add>(e);
    if (sum)
      fmpq_mpoly_zero(out.get(), ctx);
    else
      fmpq_mpoly_one(out.get(), ctx);
    Poly operand(ring);
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (!build(e.op(i), ring, operand)) return false;
      if (sum)
        fmpq_mpoly_add(out.get(), out.get(), operand.get(), ctx);
      else
        fmpq_mpoly_mul(out.get(), out.get(), operand.get(), ctx);
    }
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const GiNaC::ex& exponent = e.op(1);
    if (!GiNaC::is_exactly_a<GiNaC::numeric>(exponent)) return false;
    const auto& k = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (!k.is_nonneg_integer() || !fits_long(k)) return false;
    Poly base(ring);
    if (!build(e.op(0), ring, base)) return false;
    return fmpq_mpoly_pow_ui(out.get(), base.get(), static_cast<ulong>(k.to_long()), ctx) != 0;
  }
  return false;  // functions, constants, matrices, relations, ...
}

}  // namespace

PolyRing::PolyRing(std::vector<GiNaC::symbol> vars) : vars_(std::move(vars)) {
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (!index_.emplace(vars_[i], i).second)
      throw std::invalid_argument("PolyRing: the symbol " + vars_[i].get_name() + " occurs twice");
  fmpq_mpoly_ctx_init(ctx_, static_cast<slong>(flint_nvars()), ORD_DEGREVLEX);
}

PolyRing::~PolyRing() { fmpq_mpoly_ctx_clear(ctx_); }

std::size_t PolyRing::flint_nvars() const { return vars_.empty() ? 1 : vars_.size(); }

std::optional<std::size_t> PolyRing::index_of(const GiNaC::ex& s) const {
  const auto it = index_.find(s);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

Poly::Poly(const PolyRing& ring) : ring_(&ring) { fmpq_mpoly_init(p_, ctx()); }

Poly::Poly(const Poly& other) : ring_(other.ring_) {
  fmpq_mpoly_init(p_, ctx());
  fmpq_mpoly_set(p_, other.p_, ctx());
}

// A moved-from Poly is zero, still bound to its ring.
Poly::Poly(Poly&& other) noexcept : ring_(other.ring_) {
  fmpq_mpoly_init(p_, ctx());
  fmpq_mpoly_swap(p_, other.p_, ctx());
}

Poly& Poly::operator=(const Poly& other) {
  if (this == &other) return *this;
  if (ring_ != other.ring_) {
    fmpq_mpoly_clear(p_, ctx());
    ring_ = other.ring_;
    fmpq_mpoly_init(p_, ctx());
  }
  fmpq_mpoly_set(p_, other.p_, ctx());
  return *this;
}

Poly& Poly::operator=(Poly&& other) noexcept {
  if (this == &other) return *this;
  if (ring_ != other.ring_) {
    fmpq_mpoly_clear(p_, ctx());
    ring_ = other.ring_;
    fmpq_mpoly_init(p_, ctx());
  }
  fmpq_mpoly_swap(p_, other.p_, ctx());
  fmpq_mpoly_zero(other.p_, ctx());
  return *this;
}

Poly::~Poly() { fmpq_mpoly_clear(p_, ctx()); }

bool Poly::is_zero() const { return fmpq_mpoly_is_zero(p_, ctx()) != 0; }
bool Poly::is_unit() const { return !is_zero() && fmpq_mpoly_is_fmpq(p_, ctx()) != 0; }
std::size_t Poly::length() const { return static_cast<std::size_t>(fmpq_mpoly_length(p_, ctx())); }

bool operator==(const Poly& a, const Poly& b) {
  if (a.ring_ != b.ring_) throw std::logic_error("Poly: operands from different rings");
  return fmpq_mpoly_equal(a.p_, b.p_, a.ctx()) != 0;
}

Poly& Poly::operator+=(const Poly& b) {
  if (ring_ != b.ring_) throw std::logic_error("Poly: operands from different rings");
  fmpq_mpoly_add(p_, p_, b.p_, ctx());
  return *this;
}

Poly& Poly::operator-=(const Poly& b) {
  if (ring_ != b.ring_) throw std::logic_error("Poly: operands from different rings");
  fmpq_mpoly_sub(p_, p_, b.p_, ctx());
  return *this;
}

Poly operator+(const Poly& a, const Poly& b) {
  Poly r = a;
  return r += b;
}

Poly operator-(const Poly& a, const Poly& b) {
  Poly r = a;
  return r -= b;
}

Poly operator*(const Poly& a, const Poly& b) {
  if (a.ring_ != b.ring_) throw std::logic_error("Poly: operands from different rings");
  Poly r(*a.ring_);
  fmpq_mpoly_mul(r.p_, a.p_, b.p_, a.ctx());
  return r;
}

std::optional<Poly> to_poly(const GiNaC::ex& e, const PolyRing& ring) {
  Poly p(ring);
  if (build(e, ring, p)) return p;
  const GiNaC::ex expanded = GiNaC::expand(e);
  if (!expanded.is_equal(e) && build(expanded, ring, p)) return p;
  return std::nullopt;
}

GiNaC::ex to_ex(const Poly& p) {
  const auto* ctx = p.ctx();
  const auto& vars = p.ring().vars();
  const slong n = static_cast<slong>(p.ring().flint_nvars());
  Exponents e(static_cast<std::size_t>(n));
  Rational c;
  GiNaC::exvector terms;
  terms.reserve(p.length());
  for (slong i = 0; i < fmpq_mpoly_length(p.get(), ctx); ++i) {
    fmpq_mpoly_get_term_coeff_fmpq(c.get(), p.get(), i, ctx);
    // exponents as fmpz: a polynomial may carry exponents beyond a machine word
    fmpq_mpoly_get_term_exp_fmpz(e.ptrs.data(), p.get(), i, ctx);
    GiNaC::exvector factors;
    factors.push_back(to_numeric(fmpq_numref(c.get())) / to_numeric(fmpq_denref(c.get())));
    for (std::size_t v = 0; v < vars.size(); ++v)
      if (!fmpz_is_zero(e.ptrs[v])) factors.push_back(GiNaC::pow(vars[v], to_numeric(e.ptrs[v])));
    terms.push_back(GiNaC::mul(factors));
  }
  return GiNaC::add(terms);
}

}  // namespace dc::search

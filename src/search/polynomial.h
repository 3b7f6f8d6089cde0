#pragma once
// Exact polynomials: GiNaC expressions that are polynomials with rational coefficients in an
// ordered list of symbols, moved into FLINT's sparse fmpq_mpoly, where multiplication and
// Groebner-basis arithmetic are orders of magnitude faster than on GiNaC trees. The untrusted
// search computes with them (groebner.h, factor.h); whatever it finds goes back to the core as
// GiNaC expressions and is checked there (the core has its own conversion, core/fraction.h).
//
// GiNaC comes first: FLINT defines `ulong` as a macro, which must not leak into GiNaC's headers.
#include <ginac/ginac.h>

#include <flint/fmpq_mpoly.h>

#include <cstddef>
#include <map>
#include <optional>
#include <vector>

namespace dc::search {

/// The ring Q[vars] under degrevlex with vars[0] > vars[1] > ...; owns the FLINT context.
/// Every Poly keeps a pointer to its ring, so a ring must outlive its polynomials (it can be
/// neither copied nor moved for that reason).
class PolyRing {
 public:
  /// Throws std::invalid_argument if a symbol occurs twice.
  explicit PolyRing(std::vector<GiNaC::symbol> vars);
  ~PolyRing();
  PolyRing(const PolyRing&) = delete;
  PolyRing& operator=(const PolyRing&) = delete;

  const std::vector<GiNaC::symbol>& vars() const { return vars_; }
  /// Variables of the FLINT context: vars().size(), or 1 for an empty list (FLINT wants at least
  /// one variable; the extra one never occurs in a converted polynomial).
  std::size_t flint_nvars() const;
  const fmpq_mpoly_ctx_struct* ctx() const { return ctx_; }
  /// Index of a symbol in vars(), if it is one of them.
  std::optional<std::size_t> index_of(const GiNaC::ex& s) const;

 private:
  std::vector<GiNaC::symbol> vars_;
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index_;
  fmpq_mpoly_ctx_t ctx_;
};

/// An fmpq_mpoly_t with value semantics, bound to a ring. Term 0 is the leading term.
class Poly {
 public:
  explicit Poly(const PolyRing& ring);  // zero
  Poly(const Poly& other);
  Poly(Poly&& other) noexcept;
  Poly& operator=(const Poly& other);
  Poly& operator=(Poly&& other) noexcept;
  ~Poly();

  const PolyRing& ring() const { return *ring_; }
  const fmpq_mpoly_ctx_struct* ctx() const { return ring_->ctx(); }
  fmpq_mpoly_struct* get() { return p_; }
  const fmpq_mpoly_struct* get() const { return p_; }

  bool is_zero() const;
  /// A non-zero constant.
  bool is_unit() const;
  std::size_t length() const;  // number of terms

  friend bool operator==(const Poly& a, const Poly& b);
  friend Poly operator+(const Poly& a, const Poly& b);
  friend Poly operator-(const Poly& a, const Poly& b);
  friend Poly operator*(const Poly& a, const Poly& b);
  Poly& operator+=(const Poly& b);
  Poly& operator-=(const Poly& b);

 private:
  const PolyRing* ring_;
  fmpq_mpoly_t p_;
};

/// An fmpq_t scratch value that clears itself.
class Rational {
 public:
  Rational() { fmpq_init(q_); }
  ~Rational() { fmpq_clear(q_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  fmpq* get() { return q_; }
  const fmpq* get() const { return q_; }

 private:
  fmpq_t q_;
};

/// The polynomial an expression denotes, or nullopt if it is not a polynomial with rational
/// coefficients in the ring's symbols: other symbols, sqrt and other non-integer or negative
/// powers, functions, constants such as Pi, floating-point or complex numbers. The expression
/// is read as written (so (a+b)^9 costs no GiNaC expansion) and, failing that, once more after
/// GiNaC::expand, so that x*(1/x + 1) is accepted as 1 + x; a rational function such as
/// (x^2-1)/(x-1) is not a polynomial expression and is refused (take numer() of normal() first).
std::optional<Poly> to_poly(const GiNaC::ex& e, const PolyRing& ring);

/// The expanded GiNaC expression of a polynomial, in the ring's symbols.
GiNaC::ex to_ex(const Poly& p);

}  // namespace dc::search

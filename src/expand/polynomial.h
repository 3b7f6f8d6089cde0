#pragma once
// Polynomials in the scalar factors the vector-algebra rules produce, with exact rational
// coefficients. A sum keeps its terms in the order they first appear, which is the order the
// steps print them in (and follows the slide); combine() adds like terms in place. (GiNaC's
// polynomials would combine them too, but print in an order of their own.)
#include <ginac/ginac.h>

#include <compare>
#include <map>
#include <string>
#include <vector>

namespace dc::expand {

/// Beyond this many terms the steps are too long to read (or check quickly): ExpandError.
constexpr std::size_t kMaxTerms = 2000;

/// Throws ExpandError if a sum would have more than kMaxTerms terms.
void check_size(std::size_t terms);

/// A scalar factor: a scalar the rules do not look into (a real symbol, |x|, sin(t), a/b),
/// known by its printed form; the dot product a.b of two named vectors, names sorted; or the
/// triple product a.(b x c) of three, names sorted (the permutation's sign goes to the
/// coefficient). Products print their factors in this order: opaque scalars by their printed
/// form, then dot products, then triple products.
struct Factor {
  enum class Kind { opaque, dot, triple };
  Kind kind = Kind::opaque;
  std::vector<std::string>
      names;  // opaque: {the scalar as printed}; dot: {a, b}; triple: {a, b, c}

  friend auto operator<=>(const Factor&, const Factor&) = default;
  friend bool operator==(const Factor&, const Factor&) = default;
};

/// A coefficient times powers of factors.
struct ScalarTerm {
  GiNaC::numeric coefficient = 1;
  std::map<Factor, int> powers;
};
using ScalarSum = std::vector<ScalarTerm>;

inline GiNaC::numeric& coefficient_of(ScalarTerm& t) { return t.coefficient; }

ScalarTerm times(const ScalarTerm& a, const ScalarTerm& b);
ScalarSum times(const ScalarSum& a, const ScalarSum& b);
/// Like terms (the same powers) added, at the place of the first; zero terms dropped.
ScalarSum combine(const ScalarSum& in);

/// -s, for sums of scalar, vector or matrix terms (each has a coefficient_of).
template <class Term>
std::vector<Term> negated(std::vector<Term> s) {
  for (auto& t : s) coefficient_of(t) = -coefficient_of(t);
  return s;
}

/// a + b, terms not combined.
template <class Term>
std::vector<Term> concat(std::vector<Term> a, const std::vector<Term>& b) {
  a.insert(a.end(), b.begin(), b.end());
  check_size(a.size());
  return a;
}

}  // namespace dc::expand

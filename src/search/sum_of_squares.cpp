#include "search/sum_of_squares.h"

#include <algorithm>
#include <map>

#include "core/symbol_order.h"

namespace dc::search {

namespace {

using Exponents = std::vector<long>;
using Matrix = std::vector<std::vector<GiNaC::numeric>>;
constexpr std::size_t kMaxBasis = 40;

// The terms of expanded p by exponents over vars; nullopt for a non-polynomial or a coefficient
// that is not rational.
std::optional<std::map<Exponents, GiNaC::numeric>> terms_of(
    const GiNaC::ex& x, const std::vector<GiNaC::symbol>& vars) {
  std::map<Exponents, GiNaC::numeric> out;
  const std::size_t n = is_a<GiNaC::add>(x) ? x.nops() : 1;
  for (std::size_t k = 0; k < n; ++k) {
    const GiNaC::ex t = is_a<GiNaC::add>(x) ? x.op(k) : x;
    Exponents e;
    GiNaC::ex c = t;
    for (const auto& v : vars) {
      e.push_back(t.degree(v));
      c = c.coeff(v, e.back());
    }
    if (!is_a<GiNaC::numeric>(c) || !GiNaC::ex_to<GiNaC::numeric>(c).is_rational())
      return std::nullopt;
    out[e] += GiNaC::ex_to<GiNaC::numeric>(c);
  }
  return out;
}

GiNaC::ex monomial(const Exponents& e, const std::vector<GiNaC::symbol>& vars) {
  GiNaC::ex m = 1;
  for (std::size_t i = 0; i < vars.size(); ++i) m *= GiNaC::pow(vars[i], e[i]);
  return m;
}

Exponents sum(const Exponents& a, const Exponents& b) {
  Exponents s(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) s[i] = a[i] + b[i];
  return s;
}

// The Gram matrix over the basis: diagonal terms from the squares, every other term split over
// the pairs of basis monomials whose product it is. nullopt when a term has no such pair.
std::optional<Matrix> gram(const std::map<Exponents, GiNaC::numeric>& terms,
                           const std::vector<Exponents>& basis) {
  const std::size_t n = basis.size();
  Matrix g(n, std::vector<GiNaC::numeric>(n, 0));
  std::map<Exponents, std::size_t> square_of;
  std::map<Exponents, std::vector<std::pair<std::size_t, std::size_t>>> pairs_of;
  for (std::size_t i = 0; i < n; ++i) {
    square_of[sum(basis[i], basis[i])] = i;
    for (std::size_t j = i + 1; j < n; ++j) pairs_of[sum(basis[i], basis[j])].push_back({i, j});
  }
  for (const auto& [e, c] : terms) {
    if (const auto it = square_of.find(e); it != square_of.end()) {
      g[it->second][it->second] = c;
      continue;
    }
    const auto found = pairs_of.find(e);
    if (found == pairs_of.end()) return std::nullopt;
    const auto& pairs = found->second;
    const GiNaC::numeric share = c / GiNaC::numeric(2 * long(pairs.size()));
    for (const auto& [i, j] : pairs) g[i][j] += share, g[j][i] += share;
  }
  return g;
}

// LDL^T: g = sum_k d_k l_k l_k^T with every d_k > 0, or nullopt when a pivot is negative or a
// zero pivot has a nonzero row (the matrix is then not positive semidefinite).
std::optional<std::vector<WeightedSquare>> factor_gram(Matrix g,
                                                       const std::vector<GiNaC::ex>& monomials) {
  std::vector<WeightedSquare> out;
  const std::size_t n = g.size();
  for (std::size_t k = 0; k < n; ++k) {
    const GiNaC::numeric d = g[k][k];
    if (d.is_negative()) return std::nullopt;
    if (d.is_zero()) {
      for (std::size_t j = k + 1; j < n; ++j)
        if (!g[k][j].is_zero()) return std::nullopt;
      continue;
    }
    GiNaC::ex base = 0;
    for (std::size_t j = k; j < n; ++j) base += (g[k][j] / d) * monomials[j];
    out.push_back({d, base});
    for (std::size_t i = k + 1; i < n; ++i)
      for (std::size_t j = k + 1; j < n; ++j) g[i][j] -= g[i][k] * g[k][j] / d;
  }
  return out;
}

}  // namespace

std::optional<std::vector<WeightedSquare>> sum_of_squares(const GiNaC::ex& p,
                                                          std::size_t max_terms) {
  const GiNaC::ex x = GiNaC::expand(p);
  if (x.is_zero() || !x.info(GiNaC::info_flags::rational_polynomial)) return std::nullopt;
  if (is_a<GiNaC::add>(x) && x.nops() > max_terms) return std::nullopt;
  std::vector<GiNaC::symbol> vars;
  core::add_symbols(x, vars);
  core::sort_by_name(vars);
  const auto terms = terms_of(x, vars);
  if (!terms) return std::nullopt;
  std::vector<Exponents> basis;
  for (const auto& [e, c] : *terms) {
    bool even = c.is_positive();
    for (long k : e) even = even && k % 2 == 0;
    if (!even) continue;
    Exponents half = e;
    for (long& k : half) k /= 2;
    basis.push_back(half);
  }
  // the highest monomials first: the constant is then the last pivot, and a positive constant
  // left over shows as a square of its own (x^2 - 2x + 2 = (x - 1)^2 + 1: a strict inequality)
  std::reverse(basis.begin(), basis.end());
  if (basis.size() > kMaxBasis) return std::nullopt;  // the factorisation is cubic in it
  const auto g = gram(*terms, basis);
  if (!g) return std::nullopt;
  std::vector<GiNaC::ex> monomials;
  for (const auto& b : basis) monomials.push_back(monomial(b, vars));
  auto squares = factor_gram(*g, monomials);
  if (!squares || squares->empty()) return std::nullopt;
  GiNaC::ex rest = x;
  for (const auto& s : *squares) rest -= s.weight * GiNaC::pow(s.base, 2);
  if (!GiNaC::expand(rest).is_zero()) return std::nullopt;
  return squares;
}

}  // namespace dc::search

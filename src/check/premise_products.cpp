#include "check/premise_products.h"

#include <map>
#include <stdexcept>
#include <string>

#include "core/symbol_order.h"

namespace dc::check {

namespace {

using GiNaC::ex;

// A non-negative quantity a product may use: w (a slack or a variable >= 0 by definition), e
// what the system says it equals, and the generator e - w (none for a definitional variable,
// which is its own e).
struct Factor {
  ex w, e;
  int generator = -1;
};

// The coefficient of `v` in g when g = coeff * v + rest with v absent from coeff and rest;
// nullopt otherwise (degree() throws on what it cannot read as a polynomial).
std::optional<std::pair<ex, ex>> linear_part(const ex& g, const GiNaC::symbol& v) {
  try {
    if (g.degree(v) != 1 || g.ldegree(v) != 0) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const ex a = g.coeff(v, 1), b = g.coeff(v, 0);
  if (a.has(v) || b.has(v)) return std::nullopt;
  return std::make_pair(a, b);
}

bool is_slack(const GiNaC::symbol& v) {
  const std::string& n = v.get_name();
  return n.size() > 1 && n[0] == '%' && n[1] == 'w';
}

std::vector<Factor> factors_of(const core::RealSystem& sys) {
  std::vector<Factor> out;
  const auto& g = sys.generators();
  for (const auto& v : sys.facts().nonnegative) {
    if (!is_slack(v)) {
      out.push_back({v, v, -1});
      continue;
    }
    for (std::size_t i = 0; i < g.size(); ++i) {
      const auto part = linear_part(GiNaC::expand(g[i]), v);
      if (part && part->first.is_equal(ex(-1))) {  // g = e - w
        out.push_back({v, part->second, int(i)});
        break;
      }
    }
  }
  if (out.size() > 8) out.resize(8);  // at most 45 products: the search stays cheap
  return out;
}

// The products of at most two factors, as index pairs (-1: absent; (-1, -1) is the constant 1).
std::vector<std::pair<int, int>> products(std::size_t n) {
  std::vector<std::pair<int, int>> out{{-1, -1}};
  for (int a = 0; a < int(n); ++a) {
    out.push_back({a, -1});
    for (int b = a; b < int(n); ++b) out.push_back({a, b});
  }
  return out;
}

ex product_of(const std::vector<Factor>& f, std::pair<int, int> m, bool slack) {
  ex r = 1;
  for (int k : {m.first, m.second})
    if (k >= 0) r *= slack ? f[std::size_t(k)].w : f[std::size_t(k)].e;
  return r;
}

// The coefficients of a polynomial in the system's variables whose coefficients are linear in
// the unknowns: one expression per monomial, keyed by the monomial's canonical text.
std::vector<ex> coefficients(const ex& poly, const GiNaC::lst& unknowns) {
  std::map<std::string, ex> by_monomial;
  const ex x = GiNaC::expand(poly);
  auto term = [&](const ex& t) {
    ex c = 1, m = 1;
    const bool product = is_a<GiNaC::mul>(t);
    for (std::size_t i = 0; i < (product ? t.nops() : 1); ++i) {
      const ex f = product ? t.op(i) : t;
      (is_a<GiNaC::numeric>(f) || unknowns.has(f) ? c : m) *= f;
    }
    by_monomial[core::canonical_key(m)] += c;
  };
  if (is_a<GiNaC::add>(x))
    for (std::size_t i = 0; i < x.nops(); ++i) term(x.op(i));
  else
    term(x);
  std::vector<ex> out;
  for (const auto& [key, c] : by_monomial) out.push_back(c);
  return out;
}

// lambda >= 0 with -X = sum lambda_m m(e) over the products `use` (indices into ms), by GiNaC's
// lsolve with the free unknowns set to 0; one weight per product of ms, or nullopt
std::optional<std::vector<ex>> solve_over(const ex& minus_x, const std::vector<Factor>& f,
                                          const std::vector<std::pair<int, int>>& ms,
                                          const std::vector<std::size_t>& use) {
  GiNaC::lst unknowns;
  ex sum = 0;
  for (std::size_t k : use) {
    std::string name = "%lambda";
    name += std::to_string(k);
    const GiNaC::symbol l(name);
    unknowns.append(l);
    sum += l * product_of(f, ms[k], false);
  }
  GiNaC::lst equations;
  for (const auto& c : coefficients(minus_x - sum, unknowns)) equations.append(c == 0);
  const ex solved = GiNaC::lsolve(equations, unknowns);
  if (!is_a<GiNaC::lst>(solved) || solved.nops() != unknowns.nops()) return std::nullopt;
  GiNaC::exmap free;
  for (const auto& u : unknowns) free[u] = 0;
  std::vector<ex> w(ms.size(), 0);
  for (std::size_t i = 0; i < use.size(); ++i) {
    const ex value = solved.op(i).rhs().subs(free);
    if (!is_a<GiNaC::numeric>(value) || GiNaC::ex_to<GiNaC::numeric>(value).is_negative())
      return std::nullopt;
    w[use[i]] = value;
  }
  return w;
}

// lambda >= 0 with -X = sum lambda_m m(e): a single product, then all of them together, then
// each pair (when there are few: (1 - c^2) + (c - 2)(c + 2) = -3 is a pair of 9)
std::optional<std::vector<ex>> weights(const ex& minus_x, const std::vector<Factor>& f,
                                       const std::vector<std::pair<int, int>>& ms) {
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const ex m = GiNaC::expand(product_of(f, ms[k], false));
    if (m.is_zero()) continue;
    const ex q = GiNaC::normal(minus_x / m);
    if (is_a<GiNaC::numeric>(q) && GiNaC::ex_to<GiNaC::numeric>(q).is_rational() &&
        GiNaC::ex_to<GiNaC::numeric>(q).is_positive()) {
      std::vector<ex> w(ms.size(), 0);
      w[k] = q;
      return w;
    }
  }
  std::vector<std::size_t> all(ms.size());
  for (std::size_t k = 0; k < ms.size(); ++k) all[k] = k;
  if (auto w = solve_over(minus_x, f, ms, all)) return w;
  for (std::size_t i = 0; ms.size() <= 20 && i < ms.size(); ++i)
    for (std::size_t j = i + 1; j < ms.size(); ++j)
      if (auto w = solve_over(minus_x, f, ms, {i, j})) return w;
  return std::nullopt;
}

// p = 1 + v sum_k lambda_k m_k(w), with its cofactors: `positive` (the generator X v - 1 whose
// -X the products give; -1 when they give -1 and v is 1) with -1, and the products' own
// w_a w_b - e_a e_b = -w_a (e_b - w_b) - e_b (e_a - w_a), w_a - e_a = -(e_a - w_a)
core::InfeasibilityProof proof_of(const core::RealSystem& sys, const std::vector<Factor>& f,
                                  const std::vector<std::pair<int, int>>& ms,
                                  const std::vector<ex>& w, const ex& v, int positive) {
  core::InfeasibilityProof proof{1, std::vector<ex>(sys.generators().size(), 0), nullptr};
  if (positive >= 0) proof.cofactors[std::size_t(positive)] = -1;
  auto& c = proof.cofactors;
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const auto [a, b] = ms[k];
    proof.p += v * w[k] * product_of(f, ms[k], true);
    if (b >= 0 && f[std::size_t(b)].generator >= 0)
      c[std::size_t(f[std::size_t(b)].generator)] -= v * w[k] * f[std::size_t(a)].w;
    if (a >= 0 && f[std::size_t(a)].generator >= 0)
      c[std::size_t(f[std::size_t(a)].generator)] -=
          v * w[k] * (b >= 0 ? f[std::size_t(b)].e : ex(1));
  }
  proof.p = GiNaC::expand(proof.p);
  return proof;
}

}  // namespace

std::optional<core::InfeasibilityProof> premise_product_certificate(const core::RealSystem& sys) {
  const auto& g = sys.generators();
  const auto f = factors_of(sys);
  const auto ms = products(f.size());
  try {
    for (const auto& v : sys.facts().nonnegative) {
      if (!is_slack(v)) continue;
      for (std::size_t i = 0; i < g.size(); ++i) {
        const auto part = linear_part(GiNaC::expand(g[i]), v);  // g = X v - 1
        if (!part || !part->second.is_equal(ex(-1)) || is_a<GiNaC::numeric>(part->first)) continue;
        if (const auto w = weights(GiNaC::expand(-part->first), f, ms))
          return proof_of(sys, f, ms, *w, v, int(i));
      }
    }
    // the products alone give -1: (1 - c^2) + (c - 2)(c + 2) = -3 where c >= 2 and the
    // condition of acos(c) is 1 - c^2 >= 0 (a proof whose conditions never hold)
    const std::vector<std::pair<int, int>> proper(ms.begin() + 1, ms.end());
    if (const auto w = weights(ex(-1), f, proper)) return proof_of(sys, f, proper, *w, 1, -1);
  } catch (const std::exception&) {
    // a coefficient GiNaC cannot solve for: no certificate of this kind
  }
  return std::nullopt;
}

}  // namespace dc::check

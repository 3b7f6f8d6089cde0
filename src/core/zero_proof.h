#pragma once
// Certificates that a polynomial vanishes wherever the hypotheses hold. They are produced by
// untrusted search (check/, search/) and checked by the core (theorem.cpp) with nothing but
// expansion and a syntactic non-negativity test:
//   ideal   p = sum_i c_i g_i + sum_j d_j l_j      (g_i: hypotheses and definitional relations;
//                                                   l_j: lemmas, each with its own proof)
//   factor  p = h f, and f vanishes                 (one factor of a product is enough)
//   sign    p = +-(t - u), t >= 0 by definition, u >= 0 provably, and t^2 - u^2 vanishes
//           (then (t - u)(t + u) = 0 with t + u >= 0, and t + u = 0 forces t = u = 0)
//   squares p = +-a_k, and sum_i c_i a_i^2 vanishes with every c_i > 0 (over the reals each
//           a_i does then: core/sum_of_squares.h)
//   congruence  p = +-(t - f(u)), t the variable of an atom f(a) (a function of one argument,
//           or a power with a numeric exponent), u a rational number or another atom's
//           argument, and the numerator of a - u (translated) vanishes: then a = u, so
//           f(a) = f(u) (acos(q0/|q|) = acos(q0) where |q| = 1; GiNaC evaluates f(u): log(1) = 0)
#include <ginac/ginac.h>

#include <memory>
#include <vector>

namespace dc::core {

struct ZeroProof {
  enum class Kind { ideal, factor, sign, squares, congruence } kind = Kind::ideal;
  std::vector<GiNaC::ex> cofactors;  // ideal: one per generator (hypotheses first, then relations),
                                     // then one per lemma
  // ideal: l_j and its proof
  std::vector<std::pair<GiNaC::ex, std::shared_ptr<const ZeroProof>>> lemmas;
  GiNaC::ex cofactor, factor;                            // factor: h and f
  GiNaC::ex t, u;                                        // sign; congruence (u: the new argument)
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> squares;  // squares: (c_i, a_i)
  std::size_t which = 0;                                 // squares: k
  std::shared_ptr<const ZeroProof> sub;  // factor: proof for f; sign: proof for t^2 - u^2;
                                         // squares: proof for sum_i c_i a_i^2;
                                         // congruence: proof for the numerator of a - u
};

}  // namespace dc::core

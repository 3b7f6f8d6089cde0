#include "expand/matrix_form.h"

#include <algorithm>
#include <map>

#include "expand/error.h"
#include "syntax/print.h"

namespace dc::expand {

namespace {

using MK = MatrixMonomial::Kind;

// An order on matrix monomials by their structure, for collecting like terms.
bool less(const MatrixMonomial& x, const MatrixMonomial& y) {
  if (x.kind != y.kind) return x.kind < y.kind;
  if (x.a != y.a) return x.a < y.a;
  if (x.b != y.b) return x.b < y.b;
  if (x.kind != MK::outer) return false;
  if (const auto c = compare(*x.col, *y.col); c != 0) return c < 0;
  return compare(*x.row, *y.row) < 0;
}

struct MatrixLess {
  bool operator()(const MatrixMonomial& x, const MatrixMonomial& y) const { return less(x, y); }
};

bool names_target(const Factor& f, const std::string& p) {
  return f.kind != Factor::Kind::opaque &&
         std::find(f.names.begin(), f.names.end(), p) != f.names.end();
}

// the factor of s that is a dot or triple product with p, if any
const Factor* factor_with(const ScalarTerm& s, const std::string& p) {
  for (const auto& [f, n] : s.powers)
    if (names_target(f, p)) return &f;
  return nullptr;
}

MatrixMonomial skew(const std::string& a, const std::string& b = {}) {
  return {b.empty() ? MK::skew : MK::skew2, a, b, nullptr, nullptr};
}

}  // namespace

void MatrixForm::fail(const VectorTerm& t) const {
  throw ExpandError("the term '" + print_expr(*algebra_.print(VectorSum{t})) +
                    "' is not of a form expand can write as a matrix times " + algebra_.target());
}

MatrixTerm MatrixForm::of(const VectorTerm& t) const {
  const std::string& p = algebra_.target();
  const Monomial& m = *t.monomial;
  const Factor* with_p = factor_with(t.scalar, p);
  if (m.is_atom() && m.atom == p) {
    if (with_p) fail(t);
    return {{t.scalar}, {MK::identity, "", "", nullptr, nullptr}};
  }
  if (with_p) return outer_form(t, *with_p);
  return skew_form(t);
}

// (a.p) b = b a^T p; a.(b x p) c = (a x b).p c = c (a x b)^T p
MatrixTerm MatrixForm::outer_form(const VectorTerm& t, const Factor& with_p) const {
  const std::string& p = algebra_.target();
  if (t.scalar.powers.at(with_p) != 1 || mentions(*t.monomial, p)) fail(t);
  ScalarTerm rest = t.scalar;
  rest.powers.erase(with_p);
  if (factor_with(rest, p)) fail(t);
  std::vector<std::string> names = with_p.names;
  if (with_p.kind == Factor::Kind::dot) {
    const std::string other = names[0] == p ? names[1] : names[0];
    if (other == p) fail(t);
    return {{rest}, {MK::outer, "", "", t.monomial, atom_m(other)}};
  }
  // a triple product in sorted order x.(y x z), p among them: rotate p to the front
  while (names[0] != p) std::rotate(names.begin(), names.begin() + 1, names.end());
  return {{rest}, {MK::outer, "", "", t.monomial, cross_m(atom_m(names[1]), atom_m(names[2]))}};
}

// a x p = S_a p, p x a = -S_a p, a x (b x p) = S_a S_b p
MatrixTerm MatrixForm::skew_form(const VectorTerm& t) const {
  const std::string& p = algebra_.target();
  const Monomial& m = *t.monomial;
  if (m.is_atom()) fail(t);
  if (m.l->is_atom() && m.r->is_atom()) {
    if (m.r->atom == p) return {{t.scalar}, skew(m.l->atom)};
    if (m.l->atom == p) return {negated(ScalarSum{t.scalar}), skew(m.r->atom)};
    fail(t);
  }
  if (m.l->is_atom() && !m.r->is_atom() && m.r->l->is_atom() && m.r->r->is_atom() &&
      m.r->r->atom == p)
    return {{t.scalar}, skew(m.l->atom, m.r->l->atom)};
  fail(t);
}

MatrixSum MatrixForm::collect(const MatrixSum& in) {
  MatrixSum out;
  std::map<MatrixMonomial, std::size_t, MatrixLess> at;
  for (const auto& t : in) {
    auto [it, fresh] = at.emplace(t.matrix, out.size());
    if (fresh)
      out.push_back(t);
    else
      out[it->second].coefficient = concat(out[it->second].coefficient, t.coefficient);
  }
  for (auto& t : out) t.coefficient = combine(t.coefficient);
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const MatrixTerm& t) { return t.coefficient.empty(); }),
            out.end());
  return out;
}

ExprPtr matrix_e(const MatrixMonomial& m) {
  switch (m.kind) {
    case MK::identity: return name_e("I3");
    case MK::skew: return call_e("S", {name_e(m.a)});
    case MK::skew2:
      if (m.a == m.b) return pow_e(call_e("S", {name_e(m.a)}), 2);
      return mul_e(call_e("S", {name_e(m.a)}), call_e("S", {name_e(m.b)}));
    case MK::outer: return mul_e(monomial_e(*m.col), mk(K::transpose, {monomial_e(*m.row)}));
  }
  return nullptr;
}

ExprPtr MatrixForm::print(const MatrixSum& ms) const {
  std::vector<Signed> terms;
  for (const auto& t : ms) {
    if (t.coefficient.size() == 1)
      terms.push_back(algebra_.signed_term(t.coefficient[0], {matrix_e(t.matrix)}));
    else
      terms.push_back({false, {mk(K::group, {algebra_.print(t.coefficient)}), matrix_e(t.matrix)}});
  }
  if (terms.empty()) return mk(K::number, {}, "0");
  return mul_e(sum_of(terms), name_e(algebra_.target()));
}

}  // namespace dc::expand

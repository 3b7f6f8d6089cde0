#include "expand/vector_algebra.h"

#include <algorithm>

#include "expand/error.h"
#include "syntax/print.h"
#include "sema/elaborate.h"

namespace dc::expand {

namespace {

// a x b with a after b, as -(b x a): the orientation in which like terms meet
std::pair<MonomialPtr, int> canonical(const MonomialPtr& m) {
  if (m->is_atom()) return {m, 1};
  auto [l, sl] = canonical(m->l);
  auto [r, sr] = canonical(m->r);
  if (l->is_atom() && r->is_atom() && l->atom > r->atom) return {cross_m(r, l), -1};
  return {cross_m(l, r), sl * sr};
}

// Like vector terms: the same powers and the same monomial, up to orientation.
struct LikeTerm {
  std::map<Factor, int> powers;
  MonomialPtr monomial;
  bool operator<(const LikeTerm& o) const {
    if (powers != o.powers) return powers < o.powers;
    return compare(*monomial, *o.monomial) < 0;
  }
};

VectorSum one(const MonomialPtr& m) { return {{ScalarTerm{}, m}}; }

}  // namespace

MonomialPtr atom_m(const std::string& name) {
  return std::make_shared<const Monomial>(Monomial{name, nullptr, nullptr});
}
MonomialPtr cross_m(MonomialPtr a, MonomialPtr b) {
  return std::make_shared<const Monomial>(Monomial{"", std::move(a), std::move(b)});
}

std::strong_ordering compare(const Monomial& a, const Monomial& b) {
  if (a.is_atom() != b.is_atom())
    return a.is_atom() ? std::strong_ordering::less : std::strong_ordering::greater;
  if (a.is_atom()) return a.atom <=> b.atom;
  if (const auto c = compare(*a.l, *b.l); c != 0) return c;
  return compare(*a.r, *b.r);
}

bool mentions(const Monomial& m, const std::string& name) {
  return m.is_atom() ? m.atom == name : mentions(*m.l, name) || mentions(*m.r, name);
}

ExprPtr monomial_e(const Monomial& m) {
  return m.is_atom() ? name_e(m.atom) : call_e("cross", {monomial_e(*m.l), monomial_e(*m.r)});
}

VectorSum times(const ScalarSum& a, const VectorSum& b) {
  check_size(a.size() * b.size());
  VectorSum r;
  for (const auto& x : a)
    for (const auto& y : b) r.push_back({times(x, y.scalar), y.monomial});
  return r;
}

VectorSum combine(const VectorSum& in) {
  VectorSum out;
  std::map<LikeTerm, std::pair<std::size_t, int>> at;  // like term -> index, orientation sign
  for (const auto& t : in) {
    auto [m, sign] = canonical(t.monomial);
    auto [it, fresh] = at.emplace(LikeTerm{t.scalar.powers, m}, std::pair{out.size(), sign});
    if (fresh)
      out.push_back(t);
    else
      out[it->second.first].scalar.coefficient += t.scalar.coefficient * sign * it->second.second;
  }
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const VectorTerm& t) { return t.scalar.coefficient.is_zero(); }),
            out.end());
  return out;
}

// ---------------- the rules ----------------

ScalarTerm VectorAlgebra::factor(const Factor& f, const ExprPtr& shown) {
  shown_.emplace(f,
                 shown);  // the first orientation seen is the one printed (dot(p, n) or dot(n, p))
  ScalarTerm t;
  t.powers[f] = 1;
  return t;
}

ScalarTerm VectorAlgebra::opaque(const Expr& e) {
  return factor({Factor::Kind::opaque, {print_expr(e)}}, std::make_shared<Expr>(e));
}

ScalarSum VectorAlgebra::dot(const MonomialPtr& a, const MonomialPtr& b) {
  if (a->is_atom() && b->is_atom()) {
    if (a->atom == b->atom)
      return {factor({Factor::Kind::dot, {a->atom, a->atom}},
                     pow_e(mk(K::bars, {name_e(a->atom)}), 2))};
    const auto [lo, hi] = std::minmax(a->atom, b->atom);
    return {
        factor({Factor::Kind::dot, {lo, hi}}, call_e("dot", {name_e(a->atom), name_e(b->atom)}))};
  }
  if (!a->is_atom() && b->is_atom()) return dot(b, a);
  if (a->is_atom() && b->l->is_atom() && b->r->is_atom())
    return triple(a->atom, b->l->atom, b->r->atom);
  if (!a->is_atom() && a->l->is_atom() && a->r->is_atom() && b->l->is_atom() && b->r->is_atom())
    // (a x b).(c x d) = (a.c)(b.d) - (a.d)(b.c)
    return concat(times(dot(a->l, b->l), dot(a->r, b->r)),
                  negated(times(dot(a->l, b->r), dot(a->r, b->l))));
  // nested cross products: expand them first
  ScalarSum out;
  for (const auto& x : without_nested_cross(a))
    for (const auto& y : without_nested_cross(b))
      out = concat(out, times(ScalarSum{times(x.scalar, y.scalar)}, dot(x.monomial, y.monomial)));
  return out;
}

// a.(b x c), in the orientation of the sorted names; 0 if two are the same
ScalarSum VectorAlgebra::triple(const std::string& a, const std::string& b, const std::string& c) {
  std::vector<std::string> v{a, b, c};
  if (v[0] == v[1] || v[0] == v[2] || v[1] == v[2]) return {};  // a.(a x b) = 0
  int sign = 1;  // sort, tracking the permutation's parity
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j + 1 < 3 - i; ++j)
      if (v[j] > v[j + 1]) std::swap(v[j], v[j + 1]), sign = -sign;
  ScalarTerm t =
      factor({Factor::Kind::triple, v},
             call_e("dot", {name_e(v[0]), call_e("cross", {name_e(v[1]), name_e(v[2])})}));
  t.coefficient = sign;
  return {t};
}

// the monomial as a sum of monomials without nested cross products
VectorSum VectorAlgebra::without_nested_cross(const MonomialPtr& m) {
  if (m->is_atom() || (m->l->is_atom() && m->r->is_atom())) return one(m);
  VectorSum out;
  for (const auto& x : without_nested_cross(m->l))
    for (const auto& y : without_nested_cross(m->r))
      out = concat(
          out, times(ScalarSum{times(x.scalar, y.scalar)}, cross(x.monomial, y.monomial, false)));
  return out;
}

VectorSum VectorAlgebra::cross(const MonomialPtr& a, const MonomialPtr& b, bool keep_target) {
  if (compare(*a, *b) == 0) return {};  // a x a = 0
  if (a->is_atom() && b->is_atom()) return one(cross_m(a, b));
  if (a->is_atom()) return cross_of_cross(a, b, keep_target);
  // (x x y) x z = y(x.z) - x(y.z)
  return concat(times(dot(a->l, b), one(a->r)), negated(times(dot(a->r, b), one(a->l))));
}

// a x (b x c) = b(a.c) - c(a.b); towards p, a x (b x p) is kept for the matrix form S_a S_b p
VectorSum VectorAlgebra::cross_of_cross(const MonomialPtr& a, const MonomialPtr& b,
                                        bool keep_target) {
  const bool towards = keep_target && !target_.empty() && b->l->is_atom() && b->r->is_atom();
  if (towards && b->r->atom == target_ && b->l->atom != target_) return one(cross_m(a, b));
  if (towards && b->l->atom == target_)
    return {{ScalarTerm{-1, {}}, cross_m(a, cross_m(b->r, b->l))}};
  return concat(times(dot(a, b->r), one(b->l)), negated(times(dot(a, b->l), one(b->r))));
}

ScalarSum VectorAlgebra::scalar(const Expr& e) {
  switch (e.kind) {
    case K::number: return {ScalarTerm{sema::parse_number(e.text), {}}};
    case K::name:
      if (!types_.scalar(e)) throw ExpandError("'" + e.text + "' is not a scalar");
      return {factor({Factor::Kind::opaque, {e.text}}, name_e(e.text))};
    case K::group: return scalar(*e.args[0]);
    case K::neg: return negated(scalar(*e.args[0]));
    case K::add: return concat(scalar(*e.args[0]), scalar(*e.args[1]));
    case K::sub: return concat(scalar(*e.args[0]), negated(scalar(*e.args[1])));
    case K::mul:
      if (!types_.scalar(*e.args[0]) || !types_.scalar(*e.args[1])) break;
      return times(scalar(*e.args[0]), scalar(*e.args[1]));
    case K::div: {
      const ExprPtr d = strip(e.args[1]);
      if (d->kind != K::number) return {opaque(e)};
      ScalarSum r = scalar(*e.args[0]);
      for (auto& t : r) t.coefficient /= sema::parse_number(d->text);
      return r;
    }
    case K::power: return scalar_power(e);
    case K::call: return scalar_call(e);
    case K::bars: return {opaque(e)};
    default: break;
  }
  throw ExpandError("cannot expand the scalar '" + print_expr(e) + "'");
}

// s^n for a small constant n, |x|^(2k) as dot(x, x)^k; other powers are opaque
ScalarSum VectorAlgebra::scalar_power(const Expr& e) {
  const ExprPtr x = strip(e.args[1]), base = strip(e.args[0]);
  if (x->kind != K::number || !sema::parse_number(x->text).is_integer()) return {opaque(e)};
  const long n = sema::parse_number(x->text).to_long();
  if (n < 0 || n > 8) return {opaque(e)};
  const bool squared_norm = base->kind == K::bars && types_.vector(*base->args[0]) && n % 2 == 0;
  const ScalarSum b =
      squared_norm ? scalar(*call_e("dot", {base->args[0], base->args[0]})) : scalar(*base);
  ScalarSum r{ScalarTerm{}};
  for (long i = 0; i < (squared_norm ? n / 2 : n); ++i) r = times(r, b);
  return r;
}

ScalarSum VectorAlgebra::scalar_call(const Expr& e) {
  if (e.text == "dot" && e.args.size() == 2) {
    ScalarSum out;
    for (const auto& x : vector(*e.args[0]))
      for (const auto& y : vector(*e.args[1]))
        out = concat(out, times(ScalarSum{times(x.scalar, y.scalar)}, dot(x.monomial, y.monomial)));
    return out;
  }
  if (e.text == "norm2" && e.args.size() == 1 && types_.vector(*e.args[0]))
    return scalar(*call_e("dot", {e.args[0], e.args[0]}));
  if (types_.scalar(e)) return {opaque(e)};
  throw ExpandError("cannot expand the scalar '" + print_expr(e) + "'");
}

VectorSum VectorAlgebra::vector(const Expr& e) {
  switch (e.kind) {
    case K::number:
      if (is_zero(e)) return {};
      break;
    case K::name:
      if (types_.vector(e)) return one(atom_m(e.text));
      break;
    case K::group: return vector(*e.args[0]);
    case K::neg: return negated(vector(*e.args[0]));
    case K::add: return concat(vector(*e.args[0]), vector(*e.args[1]));
    case K::sub: return concat(vector(*e.args[0]), negated(vector(*e.args[1])));
    case K::mul:
      if (types_.scalar(*e.args[0])) return times(scalar(*e.args[0]), vector(*e.args[1]));
      if (types_.scalar(*e.args[1])) return times(scalar(*e.args[1]), vector(*e.args[0]));
      break;
    case K::div: {
      const ExprPtr d = strip(e.args[1]);
      if (d->kind != K::number) break;
      VectorSum r = vector(*e.args[0]);
      for (auto& t : r) t.scalar.coefficient /= sema::parse_number(d->text);
      return r;
    }
    case K::call:
      if (e.text != "cross" || e.args.size() != 2) break;
      {
        VectorSum out;
        for (const auto& x : vector(*e.args[0]))
          for (const auto& y : vector(*e.args[1]))
            out = concat(
                out, times(ScalarSum{times(x.scalar, y.scalar)}, cross(x.monomial, y.monomial)));
        return out;
      }
    default: break;
  }
  throw ExpandError("cannot expand the vector '" + print_expr(e) + "' on abstract vectors");
}

// ---------------- printing ----------------

// f^n as written: |x|^2 to the n-th is |x|^(2n)
ExprPtr VectorAlgebra::shown_power(const Factor& f, int n) const {
  const ExprPtr& shown = shown_.at(f);
  if (n == 1) return shown;
  if (f.kind == Factor::Kind::dot && f.names[0] == f.names[1])
    return pow_e(mk(K::bars, {name_e(f.names[0])}), 2 * n);
  if (n < 0) return mk(K::power, {shown, mk(K::neg, {mk(K::number, {}, std::to_string(-n))})});
  return pow_e(shown, n);
}

Signed VectorAlgebra::signed_term(const ScalarTerm& t, std::vector<ExprPtr> tail) const {
  Signed s;
  s.negative = t.coefficient < 0;
  const GiNaC::numeric c = abs(t.coefficient);
  // numbers first, then the factors in their order (opaque, dot, triple)
  if (c != 1 || (t.powers.empty() && tail.empty())) s.factors.push_back(number_e(c));
  for (const auto& [f, n] : t.powers) s.factors.push_back(shown_power(f, n));
  for (const auto& x : tail) append_factors(x, s.factors);
  return s;
}

ExprPtr VectorAlgebra::print(const ScalarSum& s) const {
  std::vector<Signed> terms;
  for (const auto& t : s) terms.push_back(signed_term(t, {}));
  return sum_of(terms);
}

ExprPtr VectorAlgebra::print(const VectorSum& v) const {
  std::vector<Signed> terms;
  for (const auto& t : v) terms.push_back(signed_term(t.scalar, {monomial_e(*t.monomial)}));
  return sum_of(terms);
}

}  // namespace dc::expand

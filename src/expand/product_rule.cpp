#include "expand/product_rule.h"

#include "expand/error.h"
#include "syntax/print.h"

namespace dc::expand {

namespace {

// sign and magnitude of a factor: -x is (true, x); the literal 0 is null
std::pair<bool, ExprPtr> split(const ExprPtr& e) {
  const ExprPtr x = strip(e);
  if (is_zero(*x)) return {false, nullptr};
  if (x->kind == K::neg) {
    auto [n, m] = split(x->args[0]);
    return {!n, m};
  }
  return {false, e};
}

}  // namespace

std::vector<ExprPtr> quaternion_factors(const ExprPtr& e, const Types& types) {
  const ExprPtr x = strip(e);
  if (x->kind == K::mul && types.quaternion(*x->args[0]) && types.quaternion(*x->args[1])) {
    std::vector<ExprPtr> out = quaternion_factors(x->args[0], types);
    for (const auto& f : quaternion_factors(x->args[1], types)) out.push_back(f);
    return out;
  }
  if (!types.quaternion(*x)) throw ExpandError("'" + print_expr(*x) + "' is not a quaternion");
  return {x};
}

Pair unfold(const ExprPtr& f, const Facts& facts, std::vector<std::string>& said) {
  if (f->kind == K::pair) return {f->args[0], f->args[1]};
  if (f->kind == K::name) {
    const ExprPtr pair = facts.quaternion_pair(f->text);
    if (!pair)
      throw ExpandError("cannot unfold the quaternion '" + f->text +
                        "': declare it as a pair, e.g. quaternion " + f->text + " = (" + f->text +
                        "0, w)");
    add_once(said, f->text + " = " + print_expr(*pair));
    return {pair->args[0], pair->args[1]};
  }
  if (f->kind == K::call && f->text == "pure" && f->args.size() == 1) {
    add_once(said, "pure(x) = (0, x)");
    return {mk(K::number, {}, "0"), f->args[0]};
  }
  if (f->kind == K::call && f->text == "conj" && f->args.size() == 1) {
    auto [s, v] = unfold(strip(f->args[0]), facts, said);
    add_once(said, "conj((s, w)) = (s, -w)");
    return {s, negate(v)};
  }
  throw ExpandError("cannot unfold '" + print_expr(*f) +
                    "': expand knows named quaternions, pure(x), conj(...) and pairs");
}

Pair product(const Pair& x, const Pair& y) {
  const auto [na, a] = split(x.first);
  const auto [nA, A] = split(x.second);
  const auto [nb, b] = split(y.first);
  const auto [nB, B] = split(y.second);
  std::vector<Signed> s, v;
  if (a && b) s.push_back({na != nb, {a, b}});
  if (A && B) s.push_back({nA == nB, {call_e("dot", {A, B})}});
  if (a && B) v.push_back({na != nB, {a, B}});
  if (b && A) v.push_back({nb != nA, {b, A}});
  if (A && B) v.push_back({nA != nB, {call_e("cross", {A, B})}});
  return {sum_of(s), sum_of(v)};
}

ExprPtr chain(const std::vector<Pair>& pairs) {
  ExprPtr out;
  for (const auto& [s, v] : pairs) {
    ExprPtr p = pair_e(s, v);
    out = out ? mul_e(out, p) : p;
  }
  return out;
}

}  // namespace dc::expand

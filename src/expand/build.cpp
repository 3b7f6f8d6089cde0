#include "expand/build.h"

#include <algorithm>
#include <sstream>

#include "sema/elaborate.h"

namespace dc::expand {

namespace {

std::string number_text(const GiNaC::numeric& n) {
  std::ostringstream ss;
  ss << n;
  return ss.str();
}

// -(a*b) as (-a)*b, which prints as -a*b
ExprPtr negate_leftmost(const ExprPtr& x) {
  if (x->kind == K::mul || x->kind == K::div)
    return mk(x->kind, {negate_leftmost(x->args[0]), x->args[1]});
  return mk(K::neg, {x});
}

ExprPtr product_of(const std::vector<ExprPtr>& f, bool negate_first) {
  ExprPtr out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    ExprPtr x = f[i];
    if (i == 0 && negate_first) x = negate_leftmost(x);
    out = out ? mul_e(out, x) : x;
  }
  return out;
}

}  // namespace

ExprPtr mk(K k, std::vector<ExprPtr> args, std::string text) {
  return Expr::make(k, {}, std::move(args), std::move(text));
}
ExprPtr name_e(const std::string& n) { return mk(K::name, {}, n); }
ExprPtr call_e(const std::string& f, std::vector<ExprPtr> args) {
  return mk(K::call, std::move(args), f);
}
ExprPtr mul_e(ExprPtr a, ExprPtr b) { return mk(K::mul, {std::move(a), std::move(b)}); }
ExprPtr pair_e(ExprPtr s, ExprPtr v) { return mk(K::pair, {std::move(s), std::move(v)}); }
ExprPtr pow_e(ExprPtr a, int n) {
  return mk(K::power, {std::move(a), mk(K::number, {}, std::to_string(n))});
}

ExprPtr number_e(const GiNaC::numeric& n) {
  if (n.is_integer()) return mk(K::number, {}, number_text(n));
  return mk(K::div,
            {mk(K::number, {}, number_text(n.numer())), mk(K::number, {}, number_text(n.denom()))});
}

bool is_zero(const Expr& e) { return e.kind == K::number && sema::parse_number(e.text).is_zero(); }
ExprPtr strip(const ExprPtr& e) { return e->kind == K::group ? strip(e->args[0]) : e; }

ExprPtr negate(const ExprPtr& v) {
  if (is_zero(*v)) return v;
  if (v->kind == K::neg) return v->args[0];
  const bool loose =
      v->kind == K::add || v->kind == K::sub || v->kind == K::mul || v->kind == K::div;
  return mk(K::neg, {loose ? mk(K::group, {v}) : v});
}

ExprPtr sum_of(std::vector<Signed> terms) {
  const auto first_positive =
      std::find_if(terms.begin(), terms.end(), [](const Signed& t) { return !t.negative; });
  if (first_positive != terms.end()) std::rotate(terms.begin(), first_positive, first_positive + 1);
  ExprPtr out;
  for (const auto& t : terms) {
    if (!out) {
      out = product_of(t.factors, t.negative);
      continue;
    }
    out = mk(t.negative ? K::sub : K::add, {out, product_of(t.factors, false)});
  }
  return out ? out : mk(K::number, {}, "0");
}

void append_factors(const ExprPtr& x, std::vector<ExprPtr>& out) {
  if (x->kind == K::mul) {
    append_factors(x->args[0], out);
    append_factors(x->args[1], out);
    return;
  }
  out.push_back(x);
}

}  // namespace dc::expand

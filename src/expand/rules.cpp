#include "expand/rules.h"

#include <algorithm>

#include "sema/elaborate.h"

namespace dc::expand {

namespace {

bool is_name(const ExprPtr& e, const std::string& name) {
  const ExprPtr x = strip(e);
  return x->kind == K::name && x->text == name;
}

bool is_number(const ExprPtr& e, int n) {
  const ExprPtr x = strip(e);
  return x->kind == K::number && sema::parse_number(x->text) == n;
}

// S(x)^2 + |x|^2*I3, structurally (grouping parentheses aside)
bool is_outer_rhs(const ExprPtr& e, const std::string& x) {
  const ExprPtr r = strip(e);
  if (r->kind != K::add) return false;
  const ExprPtr skew2 = strip(r->args[0]), norm_term = strip(r->args[1]);
  if (skew2->kind != K::power || !is_number(skew2->args[1], 2)) return false;
  const ExprPtr skew = strip(skew2->args[0]);
  if (skew->kind != K::call || skew->text != "S" || skew->args.size() != 1 ||
      !is_name(skew->args[0], x))
    return false;
  if (norm_term->kind != K::mul || !is_name(norm_term->args[1], "I3")) return false;
  const ExprPtr norm2 = strip(norm_term->args[0]);
  if (norm2->kind != K::power || !is_number(norm2->args[1], 2)) return false;
  const ExprPtr bars = strip(norm2->args[0]);
  return bars->kind == K::bars && is_name(bars->args[0], x);
}

// x*x^T = S(x)^2 + |x|^2*I3 for a name x: that name, or ""
std::string outer_claim_vector(const syntax::Block& b) {
  if (b.kind != syntax::Block::Kind::claim || b.steps.size() != 2 ||
      b.expect == syntax::Expectation::refuted)
    return {};
  const ExprPtr l = strip(b.steps[0].expr);
  if (l->kind != K::mul || strip(l->args[0])->kind != K::name) return {};
  const std::string x = strip(l->args[0])->text;
  const ExprPtr t = strip(l->args[1]);
  if (t->kind != K::transpose || !is_name(t->args[0], x)) return {};
  return is_outer_rhs(b.steps[1].expr, x) ? x : std::string();
}

// the x of |x| = 1 written norm2(x) = 1, norm(x) = 1, |x| = 1 or |x|^2 = 1
ExprPtr unit_of(const syntax::Relation& r) {
  if (r.kind != syntax::Relation::Kind::eq || !is_number(r.rhs, 1)) return nullptr;
  const ExprPtr l = strip(r.lhs);
  if (l->kind == K::call && (l->text == "norm2" || l->text == "norm") && l->args.size() == 1)
    return strip(l->args[0]);
  if (l->kind == K::bars) return strip(l->args[0]);
  if (l->kind == K::power && strip(l->args[0])->kind == K::bars && is_number(l->args[1], 2))
    return strip(strip(l->args[0])->args[0]);
  return nullptr;
}

}  // namespace

void add_once(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

std::string join(const std::vector<std::string>& v, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += separator;
    s += v[i];
  }
  return s;
}

Facts::Facts(const sema::Program& program) {
  if (program.ast)
    for (const auto& item : program.ast->items)
      if (const auto* d = std::get_if<syntax::Declaration>(&item))
        if (d->kind == syntax::Declaration::Kind::quaternion && d->init &&
            strip(d->init)->kind == K::pair)
          quaternions_[d->names[0].text] = strip(d->init);
  for (const auto& cb : program.blocks)
    if (cb.ast && outer_claim_.empty() && !outer_claim_vector(*cb.ast).empty())
      outer_claim_ = cb.ast->name.text;
  for (const auto& a : program.assumptions)
    if (a.ast)
      if (const ExprPtr x = unit_of(a.ast->relation); x && x->kind == K::name)
        units_.push_back({x->text, a.name});
}

ExprPtr Facts::quaternion_pair(const std::string& name) const {
  const auto it = quaternions_.find(name);
  return it == quaternions_.end() ? nullptr : it->second;
}

ScalarTerm Facts::unit_vectors(ScalarTerm t, std::vector<std::string>& by) const {
  for (const auto& u : units_)
    if (t.powers.erase(Factor{Factor::Kind::dot, {u.of, u.of}})) add_once(by, u.assumption);
  return t;
}

ScalarSum Facts::units(ScalarSum c, std::vector<std::string>& by) const {
  for (const auto& u : units_) {
    if (const ExprPtr pair = quaternion_pair(u.of)) {
      c = unit_quaternion(std::move(c), pair, u.assumption, by);
      continue;
    }
    for (auto& t : c) t = unit_vectors(t, by);
  }
  return combine(c);
}

// c s^2 F + c |w|^2 F = c F for a unit quaternion (s, w)
ScalarSum Facts::unit_quaternion(ScalarSum c, const ExprPtr& pair, const std::string& assumption,
                                 std::vector<std::string>& by) const {
  const ExprPtr s = strip(pair->args[0]), w = strip(pair->args[1]);
  if (s->kind != K::name || w->kind != K::name) return c;
  const Factor fs{Factor::Kind::opaque, {s->text}}, fw{Factor::Kind::dot, {w->text, w->text}};
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].powers.count(fs) || c[i].powers.at(fs) < 2) continue;
    ScalarTerm rest = c[i];
    if ((rest.powers[fs] -= 2) == 0) rest.powers.erase(fs);
    ScalarTerm other = rest;
    other.powers[fw] += 1;
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (j == i || c[j].powers != other.powers || c[j].coefficient != c[i].coefficient) continue;
      c[i] = rest;
      c.erase(c.begin() + long(j));
      add_once(by, assumption);
      break;
    }
  }
  return c;
}

std::string Facts::unit_rules(const std::vector<std::string>& assumptions) const {
  std::vector<std::string> out;
  for (const auto& n : assumptions)
    for (const auto& u : units_)
      if (u.assumption == n) out.push_back("|" + u.of + "| = 1 (" + n + ")");
  return join(out, "; ");
}

}  // namespace dc::expand

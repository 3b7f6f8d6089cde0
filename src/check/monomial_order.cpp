#include "check/monomial_order.h"

#include "check/canonical_form.h"

#include <algorithm>

namespace dc::check {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

long Monomial::degree() const {
  long d = 0;
  for (const auto& f : factors) d += f.constant ? 0 : f.exp;
  return d;
}

std::size_t Monomial::variables() const {
  std::size_t n = 0;
  for (const auto& f : factors) n += !f.constant;
  return n;
}

long Monomial::scalar_degree() const {
  long d = 0;
  for (const auto& f : factors) d += f.scalar ? f.exp : 0;
  return d;
}

namespace {

// whether e contains no symbol (a constant such as sqrt(2) or pi)
bool has_no_symbol(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return false;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (!has_no_symbol(e.op(i))) return false;
  return true;
}

bool factor_less(const Monomial::Factor& a, const Monomial::Factor& b) {
  if (a.constant != b.constant) return a.constant;
  return a.rank != b.rank ? a.rank < b.rank : a.key < b.key;
}

// the order of monomial_order.h
bool term_less(const Monomial& a, const Monomial& b) {
  if (a.degree() != b.degree()) return a.degree() > b.degree();
  const bool pa = a.variables() == 1, pb = b.variables() == 1;
  if (pa != pb) return pa;
  if (!pa && a.scalar_degree() != b.scalar_degree()) return a.scalar_degree() < b.scalar_degree();
  for (std::size_t i = 0; i < a.factors.size() && i < b.factors.size(); ++i) {
    const auto &fa = a.factors[i], &fb = b.factors[i];
    if (factor_less(fa, fb)) return true;
    if (factor_less(fb, fa)) return false;
    if (fa.exp != fb.exp) return fa.exp > fb.exp;
  }
  if (a.factors.size() != b.factors.size()) return a.factors.size() > b.factors.size();
  return a.coeff < b.coeff;
}

}  // namespace

bool MonomialOrder::is_vector_component(const GiNaC::symbol& s) const {
  for (const auto& nv : program_.names) {
    if (!nv.declared || !nv.term) continue;
    const core::Term* v = nv.term.get();
    if (v->op == core::Op::pair) v = v->args[1].get();  // quaternion (s, v): its vector part
    if (v->op != core::Op::vector_lit) continue;
    for (const auto& c : v->args)
      if (c->op == core::Op::symbol && c->atom.is_equal(s)) return true;
  }
  return false;
}

// A new factor a^n of a term: its rank in the declared symbol order, whether it is scalar or
// constant.
void MonomialOrder::add_factor(Monomial& t, const ex& a, long n) const {
  const auto& syms = program_.symbols;
  Monomial::Factor f{a, n, syms.size() + 1, {}, true};
  if (is_a<GiNaC::symbol>(a)) {
    const auto& s = ex_to<GiNaC::symbol>(a);
    if (const sema::SymbolInfo* info = program_.symbol_info(s)) {
      f.rank = static_cast<std::size_t>(info - syms.data());
      f.scalar = (info->group_kind == sema::SymbolInfo::Group::none && !is_vector_component(s)) ||
                 (info->group_kind == sema::SymbolInfo::Group::quaternion &&
                  info->name.substr(info->group.size()) == "0");
    } else {
      f.rank = syms.size();
      f.key = s.get_name();
    }
  } else {
    f.key = canonical_key(a);
    if (has_no_symbol(a)) f.constant = true, f.rank = 0;
  }
  t.factors.push_back(std::move(f));
}

// The coefficient and factors of one term, factors merged by atom.
void MonomialOrder::collect(Monomial& t, const ex& e) const {
  if (is_a<numeric>(e)) {
    t.coeff *= ex_to<numeric>(e);
    return;
  }
  if (is_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) collect(t, e.op(i));
    return;
  }
  const bool power = is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) &&
                     ex_to<numeric>(e.op(1)).is_pos_integer() && !is_a<numeric>(e.op(0));
  const ex a = power ? e.op(0) : e;
  const long n = power ? ex_to<numeric>(e.op(1)).to_long() : 1;
  for (auto& f : t.factors)
    if (f.atom.is_equal(a)) {
      f.exp += n;
      return;
    }
  add_factor(t, a, n);
}

std::vector<Monomial> MonomialOrder::terms(const ex& expanded) const {
  std::vector<Monomial> out;
  if (is_a<GiNaC::add>(expanded)) {
    for (std::size_t i = 0; i < expanded.nops(); ++i) collect(out.emplace_back(), expanded.op(i));
  } else if (!expanded.is_zero()) {
    collect(out.emplace_back(), expanded);
  }
  for (auto& t : out) std::sort(t.factors.begin(), t.factors.end(), factor_less);
  std::stable_sort(out.begin(), out.end(), term_less);
  return out;
}

bool MonomialOrder::leads_negative(const ex& expanded) const {
  const auto ts = terms(expanded);
  return !ts.empty() && ts[0].coeff.is_negative();
}

}  // namespace dc::check

#include "check/premise_shape.h"

#include <optional>

namespace dc::check {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

bool is_root(const ex& e) {
  return is_a<GiNaC::power>(e) && e.op(1).is_equal(GiNaC::numeric(1, 2));
}

bool is_abs(const ex& e) {
  return is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "abs";
}

// t = a * atom with a rational: the atom and a
std::optional<std::pair<ex, numeric>> split_term(const ex& t) {
  if (is_root(t) || is_abs(t)) return std::make_pair(t, numeric(1));
  if (!is_a<GiNaC::mul>(t)) return std::nullopt;
  std::optional<ex> atom;
  numeric a = 1;
  for (size_t i = 0; i < t.nops(); ++i) {
    const ex f = t.op(i);
    if (is_a<numeric>(f) && GiNaC::ex_to<numeric>(f).is_rational()) {
      a *= GiNaC::ex_to<numeric>(f);
    } else if (!atom && (is_root(f) || is_abs(f))) {
      atom = f;
    } else {
      return std::nullopt;
    }
  }
  if (!atom) return std::nullopt;
  return std::make_pair(*atom, a);
}

}  // namespace

ex solving_form(const ex& g) {
  const ex e = GiNaC::expand(g);
  numeric b = 0;
  std::optional<std::pair<ex, numeric>> term;
  const size_t n = is_a<GiNaC::add>(e) ? e.nops() : 1;
  for (size_t i = 0; i < n; ++i) {
    const ex t = is_a<GiNaC::add>(e) ? e.op(i) : e;
    if (is_a<numeric>(t) && GiNaC::ex_to<numeric>(t).is_rational()) {
      b += GiNaC::ex_to<numeric>(t);
      continue;
    }
    const auto s = split_term(t);
    if (!s || term) return g;  // a second root, or anything else: not this shape
    term = s;
  }
  if (!term || term->second.is_zero()) return g;
  const numeric c = -b / term->second;
  if (c.is_negative()) return g;  // no real point: leave it to fail as it is
  const ex inner = term->first.op(0);
  return is_root(term->first) ? GiNaC::expand(inner - c * c) : GiNaC::expand(inner * inner - c * c);
}

}  // namespace dc::check

#include "core/rational_identity.h"

#include "core/fraction.h"

namespace dc::core {

std::optional<bool> equal_rational_functions(const GiNaC::ex& a, const GiNaC::ex& b) {
  std::vector<GiNaC::symbol> vars;
  bool ok = true;
  ExSet seen;
  collect_rational_symbols(a, vars, ok, seen);
  collect_rational_symbols(b, vars, ok, seen);
  if (!ok) return std::nullopt;
  const PolyRing ring(vars);
  FractionConverter c(ring);
  auto fa = c.convert(a), fb = c.convert(b);
  if (!fa || !fb || fa->den.is_zero() || fb->den.is_zero()) return std::nullopt;
  if (fa->den == fb->den) return fa->num == fb->num;
  return fa->num * fb->den == fb->num * fa->den;
}

}  // namespace dc::core

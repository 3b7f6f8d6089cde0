#include "core/nonzero_premise.h"

namespace dc::core {

GiNaC::ex nonzero_generator(const std::vector<GiNaC::ex>& numerators, const GiNaC::symbol& t) {
  GiNaC::ex g = numerators.size() == 1 ? numerators[0] : GiNaC::ex(0);
  if (numerators.size() > 1)
    for (const auto& n : numerators) g += GiNaC::pow(n, 2);
  return GiNaC::expand(1 - t * g);
}

}  // namespace dc::core

#include "sema/program.h"

namespace dc::sema {

const SymbolInfo* Program::symbol_info(const GiNaC::symbol& s) const {
  for (const auto& i : symbols)
    if (i.symbol.is_equal(s)) return &i;
  return nullptr;
}

}  // namespace dc::sema

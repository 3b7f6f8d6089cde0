#include "sema/program.h"

namespace dc::sema {

const SymbolInfo* Program::symbol_info(const GiNaC::symbol& s) const {
  for (const auto& i : symbols)
    if (i.symbol.is_equal(s)) return &i;
  return nullptr;
}

const NamedValue* Program::named_value(std::string_view name) const {
  for (auto it = names.rbegin(); it != names.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

const Assumption* Program::assumption(std::string_view name, const CheckedBlock* block) const {
  if (block)
    for (const auto& a : block->assumptions)
      if (a.name == name) return &a;
  for (const auto& a : assumptions)
    if (a.name == name) return &a;
  return nullptr;
}

}  // namespace dc::sema

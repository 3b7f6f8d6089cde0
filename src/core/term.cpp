#include "core/term.h"

#include <set>

#include "core/symbol_order.h"

namespace dc::core {

namespace {
void collect(const Term& t, std::vector<GiNaC::symbol>& out, std::set<const Term*>& seen) {
  if (!seen.insert(&t).second) return;
  if (t.op == Op::symbol) add_symbol(t.atom, out);
  for (const auto& a : t.args) collect(*a, out, seen);
}
}  // namespace

std::vector<GiNaC::symbol> symbols_of(const Term& t) {
  std::vector<GiNaC::symbol> out;
  std::set<const Term*> seen;
  collect(t, out, seen);
  return out;
}

}  // namespace dc::core

#include "core/term.h"

#include <set>

namespace dc::core {

namespace {
void collect(const Term& t, std::vector<GiNaC::symbol>& out, std::set<const Term*>& seen) {
  if (!seen.insert(&t).second) return;
  if (t.op == Op::symbol) {
    const auto& s = GiNaC::ex_to<GiNaC::symbol>(t.atom);
    for (const auto& o : out)
      if (o.is_equal(s)) return;
    out.push_back(s);
  }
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

#include "core/symbol_order.h"

#include <algorithm>

namespace dc::core {

bool ByName::operator()(const GiNaC::ex& a, const GiNaC::ex& b) const {
  const bool sa = is_a<GiNaC::symbol>(a), sb = is_a<GiNaC::symbol>(b);
  if (sa != sb) return sa;
  if (sa) {
    const std::string& na = GiNaC::ex_to<GiNaC::symbol>(a).get_name();
    const std::string& nb = GiNaC::ex_to<GiNaC::symbol>(b).get_name();
    if (na != nb) return na < nb;
  }
  return a.compare(b) < 0;
}

void sort_by_name(std::vector<GiNaC::symbol>& vars) {
  std::sort(vars.begin(), vars.end(), ByName());
}

void add_symbol(const GiNaC::ex& s, std::vector<GiNaC::symbol>& out) {
  if (std::none_of(out.begin(), out.end(), [&](const GiNaC::symbol& o) { return s.is_equal(o); }))
    out.push_back(GiNaC::ex_to<GiNaC::symbol>(s));
}

void add_symbols(const GiNaC::ex& e, std::vector<GiNaC::symbol>& out) {
  if (is_a<GiNaC::symbol>(e)) add_symbol(e, out);
  for (size_t i = 0; i < e.nops(); ++i) add_symbols(e.op(i), out);
}

}  // namespace dc::core

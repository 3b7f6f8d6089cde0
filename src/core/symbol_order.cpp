#include "core/symbol_order.h"

#include <algorithm>
#include <sstream>
#include <string>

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

namespace {

std::string ginac_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// the keys of e's operands, sorted when their order is GiNaC's (sums and products)
std::string operand_keys(const GiNaC::ex& e, bool sorted) {
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < e.nops(); ++i) keys.push_back(canonical_key(e.op(i)));
  if (sorted) std::sort(keys.begin(), keys.end());
  std::string s;
  for (const auto& k : keys) {
    if (!s.empty()) s += ",";
    s += k;
  }
  return s;
}

}  // namespace

std::string canonical_key(const GiNaC::ex& e) {
  using GiNaC::is_a;
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e) || is_a<GiNaC::constant>(e))
    return ginac_text(e);
  if (is_a<GiNaC::add>(e)) return "+(" + operand_keys(e, true) + ")";
  if (is_a<GiNaC::mul>(e)) return "*(" + operand_keys(e, true) + ")";
  if (is_a<GiNaC::power>(e)) return "^(" + operand_keys(e, false) + ")";
  if (is_a<GiNaC::function>(e))
    return GiNaC::ex_to<GiNaC::function>(e).get_name() + "(" + operand_keys(e, false) + ")";
  return ginac_text(e);  // nothing else occurs in derivcheck's values
}

bool has_atoms(const GiNaC::ex& e) {
  using GiNaC::is_a;
  if (is_a<GiNaC::symbol>(e)) return false;
  if (is_a<GiNaC::numeric>(e)) return !GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
  if (is_a<GiNaC::power>(e))
    return !(is_a<GiNaC::numeric>(e.op(1)) && GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) ||
           has_atoms(e.op(0));
  if (!is_a<GiNaC::add>(e) && !is_a<GiNaC::mul>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_atoms(e.op(i))) return true;
  return false;
}

}  // namespace dc::core

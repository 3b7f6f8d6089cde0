#include "check/format.h"

#include <map>
#include <sstream>

namespace dc::check {

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

std::vector<std::string> component_texts(const core::Value& v) {
  std::vector<std::string> out;
  for (const auto& c : v.c) out.push_back(to_text(c));
  return out;
}

std::string to_text(const core::Value& v) {
  const auto c = component_texts(v);
  if (v.type.is_scalar()) return c[0];
  if (v.type.is_quaternion()) return "(" + c[0] + ", [" + c[1] + ", " + c[2] + ", " + c[3] + "])";
  auto row = [&](unsigned r) {
    std::string s = "[";
    for (unsigned j = 0; j < v.type.cols; ++j) s += (j ? ", " : "") + c[r * v.type.cols + j];
    return s + "]";
  };
  if (v.type.is_vector()) return "[" + c[0] + ", " + c[1] + ", " + c[2] + "]";
  std::string s = "[";
  for (unsigned r = 0; r < v.type.rows; ++r) s += (r ? ", " : "") + row(r);
  return s + "]";
}

std::vector<Assignment> describe_point(const ExactPoint& p, const sema::Program& program) {
  std::vector<Assignment> out;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> groups;
  std::vector<std::string> order;
  for (const auto& info : program.symbols) {
    auto it = p.find(info.symbol);
    if (it == p.end()) continue;
    if (info.group_kind == sema::SymbolInfo::Group::none) {
      out.push_back({info.name, to_text(it->second)});
      continue;
    }
    if (!groups.count(info.group)) order.push_back(info.group);
    groups[info.group].push_back({info.name, to_text(it->second)});
  }
  for (const auto& g : order) {
    const auto& members = groups[g];
    const sema::SymbolInfo* first = nullptr;
    for (const auto& info : program.symbols)
      if (info.group == g) {
        first = &info;
        break;
      }
    const bool quat = first && first->group_kind == sema::SymbolInfo::Group::quaternion;
    const std::size_t full = quat ? 4 : 3;
    if (members.size() != full) {  // only some components occur: list them
      for (const auto& [n, v] : members) out.push_back({n, v});
      continue;
    }
    std::string s = quat ? "(" + members[0].second + ", [" : "[";
    for (std::size_t i = quat ? 1 : 0; i < full; ++i) s += (i > (quat ? 1u : 0u) ? ", " : "") + members[i].second;
    s += quat ? "])" : "]";
    out.push_back({g, s});
  }
  return out;
}

}  // namespace dc::check

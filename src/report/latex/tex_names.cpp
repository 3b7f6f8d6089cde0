#include "report/latex/tex_names.h"

#include <array>

namespace dc::report::latex {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string part_tex(std::string_view s, bool subscript_part) {
  if (s.size() == 1 || all_digits(s)) return std::string(s);
  if (auto g = greek(s); !g.empty()) return g;
  std::string esc;
  for (char c : s) esc += c == '_' ? std::string("\\_") : std::string(1, c);
  return std::string(subscript_part ? "\\mathrm{" : "\\mathit{") + esc + "}";
}

// The letter inside a bold notation: "\boldsymbol{q}" -> "q", "\mathbf{\omega}" -> "\omega";
// empty when the notation is anything else.
std::string bold_letter(std::string_view tex) {
  static constexpr std::array wrappers = {"\\boldsymbol{", "\\bm{",       "\\mathbf{",
                                          "\\vec{",        "\\mathbfit{", "\\mathit{",
                                          "\\mathrm{",     "\\mathsf{",   "\\underline{"};
  for (std::string_view w : wrappers) {
    if (tex.size() <= w.size() + 1 || tex.substr(0, w.size()) != w || tex.back() != '}') continue;
    const std::string_view inner = tex.substr(w.size(), tex.size() - w.size() - 1);
    if (inner.size() == 1 &&
        ((inner[0] >= 'a' && inner[0] <= 'z') || (inner[0] >= 'A' && inner[0] <= 'Z')))
      return std::string(inner);
    if (inner.size() > 1 && inner[0] == '\\' && !greek(inner.substr(1)).empty())
      return std::string(inner);
  }
  return {};
}

}  // namespace

std::string greek(std::string_view n) {
  static constexpr std::array names = {
      "alpha",  "beta",     "gamma", "delta",   "epsilon", "varepsilon", "zeta",    "eta",
      "theta",  "vartheta", "iota",  "kappa",   "lambda",  "mu",         "nu",      "xi",
      "pi",     "varpi",    "rho",   "varrho",  "sigma",   "tau",        "upsilon", "phi",
      "varphi", "chi",      "psi",   "omega",   "Gamma",   "Delta",      "Theta",   "Lambda",
      "Xi",     "Pi",       "Sigma", "Upsilon", "Phi",     "Psi",        "Omega"};
  for (std::string_view g : names)
    if (g == n) return "\\" + std::string(n);
  return {};
}

std::string subscript(std::string_view base, std::string_view sub) {
  if (sub.empty()) return std::string(base);
  return std::string(base) + "_" +
         (sub.size() == 1 ? std::string(sub) : "{" + std::string(sub) + "}");
}

std::string superscript(std::string_view base, std::string_view sup) {
  if (sup.empty()) return std::string(base);
  return std::string(base) + "^" +
         (sup.size() == 1 ? std::string(sup) : "{" + std::string(sup) + "}");
}

std::string default_name_tex(std::string_view name, const core::Type& type) {
  std::string_view base = name, sub;
  if (const auto u = name.find('_'); u != std::string_view::npos && u > 0 && u + 1 < name.size()) {
    base = name.substr(0, u);
    sub = name.substr(u + 1);
  } else {
    std::size_t d = name.size();
    while (d > 0 && name[d - 1] >= '0' && name[d - 1] <= '9') --d;
    if (d > 0 && d < name.size()) base = name.substr(0, d), sub = name.substr(d);
  }
  std::string b = part_tex(base, false);
  if (type.is_vector() || type.is_quaternion()) {
    // \mathbf does not bold Greek letters; \boldsymbol does
    const bool upright = type.is_quaternion() && greek(base).empty();
    b = std::string(upright ? "\\mathbf{" : "\\boldsymbol{") + b + "}";
  }
  return subscript(b, sub.empty() ? std::string() : part_tex(sub, true));
}

core::Type TexNames::type_of(std::string_view n) const {
  if (const sema::NamedValue* v = program_.named_value(n)) return v->term->type;
  if (n == "I3") return core::Type::matrix(3, 3);
  return core::Type::scalar();
}

std::string TexNames::name(std::string_view n) const {
  if (auto it = notation_.find(std::string(n)); it != notation_.end()) return it->second;
  if (!program_.named_value(n)) {
    if (n == "I3") return "I_3";
    if (n == "pi") return "\\pi";
  }
  return default_name_tex(n, type_of(n));
}

std::string TexNames::symbol(const GiNaC::symbol& s) const {
  const sema::SymbolInfo* info = program_.symbol_info(s);
  if (!info) return default_name_tex(s.get_name(), core::Type::scalar());
  if (auto it = notation_.find(info->name); it != notation_.end()) return it->second;
  if (info->group_kind == sema::SymbolInfo::Group::none)
    return default_name_tex(info->name, core::Type::scalar());
  const std::string index = info->name.substr(info->group.size());
  std::string letter;
  if (auto it = notation_.find(info->group); it != notation_.end())
    letter = bold_letter(it->second);
  if (letter.empty()) letter = default_name_tex(info->group, core::Type::scalar());
  if (letter.find('_') != std::string::npos) letter = "{" + letter + "}";
  return subscript(letter, index);
}

std::optional<std::string> TexNames::call(std::string_view f, std::string_view arg) const {
  if (auto it = notation_.find(std::string(f) + "(" + std::string(arg) + ")");
      it != notation_.end())
    return it->second;
  return std::nullopt;
}

std::string TexNames::function(std::string_view n) const {
  if (auto it = notation_.find(std::string(n)); it != notation_.end()) return it->second;
  if (n.size() > 1 && greek(n).empty() && n.find('_') == std::string_view::npos &&
      !(n.size() > 1 && n.find_first_of("0123456789") != std::string_view::npos)) {
    std::string esc;
    for (char c : n) esc += c;
    return "\\operatorname{" + esc + "}";
  }
  return default_name_tex(n, core::Type::scalar());
}

}  // namespace dc::report::latex

#pragma once
// A strict check that text is XML 1.0 character data. pugixml's parser accepts much that
// strict parsers (expat, libxml2, hence most CI tools) reject, so the JUnit tests check this
// themselves.
#include <cstdlib>
#include <string>

namespace dc::test {

/// The first reason `s` is not UTF-8 made of XML 1.0 characters (also in character
/// references such as &#1;), or "".
inline std::string xml_char_problem(const std::string& s) {
  const auto allowed = [](unsigned long c) {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
           (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
  };
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t len = b < 0x80             ? 1
                            : (b & 0xE0) == 0xC0 ? 2
                            : (b & 0xF0) == 0xE0 ? 3
                            : (b & 0xF8) == 0xF0 ? 4
                                                 : 0;
    if (len == 0 || i + len > s.size()) return "bad UTF-8 lead byte at " + std::to_string(i);
    unsigned long c = len == 1 ? b : b & (0x7Fu >> len);
    for (std::size_t k = 1; k < len; ++k) {
      const auto t = static_cast<unsigned char>(s[i + k]);
      if ((t & 0xC0) != 0x80) return "bad UTF-8 continuation at " + std::to_string(i + k);
      c = (c << 6) | (t & 0x3Fu);
    }
    if (!allowed(c)) return "character " + std::to_string(c) + " at " + std::to_string(i);
    i += len;
  }
  for (auto at = s.find("&#"); at != std::string::npos; at = s.find("&#", at + 2)) {
    const bool hex = at + 2 < s.size() && s[at + 2] == 'x';
    const unsigned long c = std::strtoul(s.c_str() + at + (hex ? 3 : 2), nullptr, hex ? 16 : 10);
    if (!allowed(c))
      return "reference to character " + std::to_string(c) + " at " + std::to_string(at);
  }
  return "";
}

}  // namespace dc::test

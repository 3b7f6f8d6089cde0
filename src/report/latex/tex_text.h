#pragma once
// Small operations on TeX math strings that every printer needs: juxtaposing two pieces
// without gluing a control word to a letter (\lambda q, not \lambdaq), parentheses that grow
// with their content, and finding top-level super- and subscripts.
#include <string>
#include <string_view>

namespace dc::report::latex {

/// a followed by b, with a space when a ends in a control word and b starts with a letter.
std::string juxtapose(std::string_view a, std::string_view b);

/// (x), or \left(x\right) when x holds a fraction or an environment.
std::string parens(std::string_view x);
/// |x| likewise.
std::string bars(std::string_view x);

/// Whether c occurs outside every brace group of x ('^' in "x^*" but not in "S_{x^2}").
bool has_top_level(std::string_view x, char c);

/// Whether x is tall (a fraction, a matrix): delimiters around it should grow.
bool is_tall(std::string_view x);

}  // namespace dc::report::latex

#pragma once
// One order of symbols that is the same in every run: by name. GiNaC's own order (ex_is_less,
// and the order of the terms of its sums and products) hashes the addresses of type
// descriptors, which move from run to run with address-space layout randomisation. Whatever
// iterates in GiNaC's order where it shows (sample points drawn symbol by symbol, a polynomial
// ring's variable order, which fixes the signs FLINT gives gcds and factors and the path of
// the Groebner search) would differ between runs of the same file and seed.
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace dc::core {

/// Symbols by name; other expressions after all symbols, in GiNaC's order.
struct ByName {
  bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const;
};

void sort_by_name(std::vector<GiNaC::symbol>& vars);

/// Appends the symbol s to out unless out holds it already: the one "add the symbol if it is not
/// there yet" (lists of symbols are short, a few dozen at most: a linear search).
void add_symbol(const GiNaC::ex& s, std::vector<GiNaC::symbol>& out);

/// Appends every symbol of e that out does not hold yet.
void add_symbols(const GiNaC::ex& e, std::vector<GiNaC::symbol>& out);

/// A text for e that does not depend on GiNaC's operand order: the operands of sums and products
/// sorted by their own keys. Equal expressions (is_equal) get equal keys in every run; what is
/// numbered in the order it is met (abstraction variables, printed atoms) is met in this order.
std::string canonical_key(const GiNaC::ex& e);

/// Whether e holds anything but symbols and rational numbers under sums, products and integer
/// powers: roots, functions, constants.
bool has_atoms(const GiNaC::ex& e);

}  // namespace dc::core

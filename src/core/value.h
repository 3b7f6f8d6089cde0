#pragma once
// A value of the algebra: a shape and its scalar components, each a GiNaC expression in
// commuting real symbols. Every claim derivcheck checks reduces to identities between the
// components of two values.
#include <ginac/ginac.h>

#include <stdexcept>
#include <vector>

#include "core/type.h"

namespace dc::core {

struct Value {
  Type type;
  /// scalar: {s}; matrix: row-major rows*cols entries; quaternion: {w, x, y, z} (scalar first).
  std::vector<GiNaC::ex> c;

  static Value scalar(const GiNaC::ex& s) { return {Type::scalar(), {s}}; }
  static Value vector(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z) {
    return {Type::vector(), {x, y, z}};
  }
  static Value matrix(unsigned rows, unsigned cols, std::vector<GiNaC::ex> entries) {
    if (entries.size() != rows * cols)
      throw std::logic_error("Value::matrix: wrong number of entries");
    return {Type::matrix(rows, cols), std::move(entries)};
  }
  static Value quaternion(const GiNaC::ex& w, const GiNaC::ex& x, const GiNaC::ex& y,
                          const GiNaC::ex& z) {
    return {Type::quaternion(), {w, x, y, z}};
  }

  const GiNaC::ex& s() const { return c.at(0); }  // scalar
  // matrix entries
  const GiNaC::ex& at(unsigned r, unsigned col) const { return c.at(r * type.cols + col); }
  GiNaC::ex& at(unsigned r, unsigned col) { return c.at(r * type.cols + col); }
};

/// Applies f to every component (expand, normal, subs ...).
template <class F>
Value map_components(const Value& v, F&& f) {
  Value out = v;
  for (auto& e : out.c) e = f(e);
  return out;
}

}  // namespace dc::core

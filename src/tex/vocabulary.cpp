#include "tex/vocabulary.h"

#include <variant>

#include "diag/diagnostic.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"
#include "tex/math_lexer.h"
#include "tex/math_reader.h"

namespace dc::tex {

namespace {

Shape shape_of(const core::Type& t) {
  if (t.is_scalar()) return Shape::scalar;
  if (t.is_vector()) return Shape::vector;
  if (t.is_row()) return Shape::row;
  if (t.is_quaternion()) return Shape::quaternion;
  if (t.is_matrix()) return Shape::matrix;
  return Shape::other;
}

// Two notations with the same TeX cannot be read back: the atom is refused, naming both.
void add_atom(Vocabulary& v, const std::string& key, const std::string& text) {
  if (key.empty()) return;
  if (const auto it = v.atoms.find(key); it != v.atoms.end() && it->second != text) {
    v.shared[key] = it->second + " or " + text;
    return;
  }
  v.atoms[key] = text;
}

}  // namespace

const std::string* Vocabulary::plain_name(const std::string& spelling) const {
  const auto it = shapes.find(spelling);
  if (it == shapes.end() || noted.count(spelling)) return nullptr;
  return &it->first;
}

std::string canonical_atom(const std::string& tex) {
  const auto tokens = lex_math(tex);
  return atom_key(tokens);
}

Vocabulary vocabulary_of(const sema::Program& header, const syntax::File& ast) {
  Vocabulary v;
  for (const auto& s : header.symbols) v.shapes[s.name] = Shape::scalar;
  for (const auto& nv : header.names) v.shapes[nv.name] = shape_of(nv.term->type);
  for (const auto& item : ast.items)
    if (const auto* d = std::get_if<syntax::Def>(&item))
      v.functions[d->name.text] = unsigned(d->params.size());
  for (const auto& [key, tex] : header.notation) {
    add_atom(v, canonical_atom(tex), key);
    if (key.find('(') == std::string::npos) v.noted.insert(key);
  }
  // a name whose notation is its own spelling stays readable plainly
  for (auto it = v.noted.begin(); it != v.noted.end();)
    it = (v.atoms.count(*it) && v.atoms.at(*it) == *it) ? v.noted.erase(it) : std::next(it);
  return v;
}

Vocabulary header_vocabulary(const std::string& header, std::vector<std::string>* assumptions) {
  diag::SourceFile source("header", header);
  diag::Sink ignored;
  const syntax::File ast = syntax::parse(source, ignored);
  // trusted: derivcheck tex only reads notations back, it never pastes them into LaTeX
  const sema::Program program = sema::elaborate(ast, source, ignored, sema::TexTrust::trusted);
  if (assumptions)
    for (const auto& a : program.assumptions) assumptions->push_back(a.name);
  return vocabulary_of(program, ast);
}

}  // namespace dc::tex

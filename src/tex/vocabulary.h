#pragma once
// What TeX means in one file: the `notation` lines read in reverse (the TeX of a name or of a
// one-argument call maps back to it), the shapes of the declared names, the defined functions
// and the user's macros. Built from the header's declarations (tex/header.h), so that the
// reader never guesses what a symbol is.
#include <map>
#include <set>
#include <string>

#include "sema/program.h"

namespace dc::tex {

enum class Shape { scalar, vector, row, quaternion, matrix, other };

/// `% derivcheck: macro \RQ{1} = R(#1)`: a command with arguments, read as the language's text
/// with each #k replaced by the reading of argument k.
struct Macro {
  unsigned arity = 0;
  std::string body;
};

/// \newcommand{\vq}{\boldsymbol{q}} of the document: expanded as TeX would, before reading.
struct TexMacro {
  unsigned arity = 0;
  std::string body;
};

struct Vocabulary {
  std::map<std::string, std::string> atoms;    // canonical TeX of an atom -> the language's text
  std::map<std::string, std::string> shared;   // TeX two notations give: -> "q or p", refused
  std::map<std::string, Shape> shapes;         // every declared or let name -> its shape
  std::set<std::string> noted;                 // names with a notation: read only by their TeX
  std::map<std::string, unsigned> functions;   // def name -> number of parameters
  std::map<std::string, Macro> macros;         // "\RQ" -> its arity and body
  std::map<std::string, TexMacro> tex_macros;  // the document's own \newcommand definitions

  /// The text a name is read as when TeX writes it plainly (`x`, `\theta`), if any.
  const std::string* plain_name(const std::string& spelling) const;
};

/// The vocabulary of a type-checked header: every name, def and notation in it.
Vocabulary vocabulary_of(const sema::Program& header, const syntax::File& ast);

/// The same from the header's text in the derivation language (its errors are left to the
/// check of the whole transcription, which reports them at their lines); `assumptions`
/// receives the names of its `assume` statements.
Vocabulary header_vocabulary(const std::string& header,
                             std::vector<std::string>* assumptions = nullptr);

/// The canonical form of one atom's TeX (`\mathbf q` and `\mathbf{q}` are both `\mathbf{q}`,
/// `R_Q` is `R_{Q}`), or "" if the TeX is not one atom (such a notation cannot be read back).
std::string canonical_atom(const std::string& tex);

}  // namespace dc::tex

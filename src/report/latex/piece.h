#pragma once
// One typeset item of a derivation file (a block, an emit or a table): what the standalone
// article, the Beamer document and the fragments are each made of.
#include <string>
#include <vector>

#include "check/result.h"
#include "report/latex/latex_document.h"

namespace dc::report::latex {

struct Piece {
  std::string name;  // the block's name: the fragment file is <stem>-<name>.tex
  std::string kind;  // "derivation", "claim", "emit", "table"
  std::string
      heading;  // TeX of the title for a heading or frame title (escaped text and math); empty: none
  std::string body;  // the TeX
};

/// The file's pieces that options.layout selects, in source order.
std::vector<Piece> file_pieces(const check::FileResult& file, const LatexOptions& options);

/// The file's title for a heading: its `title`, else the file's stem; escaped.
std::string file_heading(const check::FileResult& file);

/// The comment every generated file starts with.
std::string generated_header(const LatexOptions& options, const std::string& what);

}  // namespace dc::report::latex

#pragma once
// The LaTeX rendering of a run (`derivcheck latex`): every derivation and claim as an align*
// (or aligned) block, one line per step, in the notation the file declares; every emit as
// `title = value`; every table as a booktabs table. Either one standalone document, or one
// fragment per block for \input into Beamer slides. It renders the result tree only: nothing
// is re-checked here, and a refuted step is never printed as if it held.
#include <string>
#include <vector>

#include "check/result.h"

namespace dc::report::latex {

struct LatexOptions {
  bool standalone = false;
  std::string env = "align*";               // or "aligned" (for use inside the author's own display)
  std::string mark = "\\overset{*}{=}";     // a step that needed an assumption
  std::string version;                      // printed in the generated files' first comment
};

/// A generated file: its name (relative to the output directory) and text.
struct TexFile {
  std::string name;
  std::string text;
};

/// One document that compiles as is (article, amsmath, amssymb, booktabs, geometry).
std::string render_document(const check::RunResult& run, const LatexOptions& options);

/// One fragment per block, emit and table: "<file-stem>-<name>.tex". Fragments need amsmath,
/// amssymb and booktabs in the including document's preamble.
std::vector<TexFile> render_fragments(const check::RunResult& run, const LatexOptions& options);

/// The packages a document including fragments must load.
inline constexpr const char* kFragmentPackages = "amsmath,amssymb,booktabs";

}  // namespace dc::report::latex

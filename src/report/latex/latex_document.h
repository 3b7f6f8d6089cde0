#pragma once
// The LaTeX rendering of a run (`derivcheck latex`): every derivation and claim as an align*
// (or aligned) block, one line per step, in the notation the file declares; every emit as
// `title = value`; every table as a booktabs table. Either one standalone document, or one
// fragment per block for \input into Beamer slides. It renders the result tree only: nothing
// is re-checked here, and a refuted step is never printed as if it held.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "check/result.h"
#include "report/latex/tex_expr.h"

namespace dc::report::latex {

/// What is typeset, and how its lines are laid out.
struct Layout {
  ParenStyle parens = ParenStyle::author;
  bool beamer = false;  // a Beamer document (one frame per block); fragments sized for a frame
  double width_pt = 0;  // break steps wider than this at top-level + and -; 0: the default
  std::vector<std::string> blocks;  // typeset only these blocks, emits and tables; empty: all
  bool exclude_expected_refuted = false;

  /// The width steps are broken at, in points: width_pt, else the text width of the document
  /// written (a Beamer frame, or the standalone article), else none (fragments of an article:
  /// only the author's breaks).
  double break_width(bool standalone) const;
};

/// The documents' font size: what an em is in points.
inline constexpr double kPointsPerEm = 11;
/// \textwidth of the standalone article (a4, 2 cm margins) and of a Beamer frame (measured).
inline constexpr double kArticleTextWidthPt = 483.7, kBeamerTextWidthPt = 307.3;

/// "300pt", "11cm", "30em" (1em = 11pt, the documents' font size) in points; nullopt if invalid.
std::optional<double> parse_tex_length(std::string_view text);

/// The names in layout.blocks that name no block, emit or table of the run, as "'a', 'b'";
/// empty when all exist.
std::string unknown_block_names(const check::RunResult& run, const Layout& layout);

struct LatexOptions {
  bool standalone = false;
  std::string env = "align*";            // or "aligned" (for use inside the author's own display)
  std::string mark = "\\overset{*}{=}";  // a step that needed an assumption
  Layout layout;
  std::string version;  // printed in the generated files' first comment
};

/// A generated file: its name (relative to the output directory) and text.
struct TexFile {
  std::string name;
  std::string text;
};

/// One document that compiles as is (article, amsmath, amssymb, booktabs, geometry).
std::string render_document(const check::RunResult& run, const LatexOptions& options);

/// A Beamer document that compiles as is: a title frame per file, then one frame per block,
/// emit and table, the block's title as the frame title. Math in the serif font
/// (\usefonttheme[onlymath]{serif}): under Beamer's sans-serif math \mathbf{q} and
/// \boldsymbol{q} look alike and the slides' quaternion/vector distinction is lost.
std::string render_beamer_document(const check::RunResult& run, const LatexOptions& options);

/// One fragment per block, emit and table: "<file-stem>-<name>.tex". Fragments need amsmath,
/// amssymb and booktabs in the including document's preamble.
std::vector<TexFile> render_fragments(const check::RunResult& run, const LatexOptions& options);

/// The packages a document including fragments must load.
inline constexpr const char* kFragmentPackages = "amsmath,amssymb,booktabs";

}  // namespace dc::report::latex

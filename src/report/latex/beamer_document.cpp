#include "report/latex/escape.h"
#include "report/latex/latex_document.h"
#include "report/latex/piece.h"

namespace dc::report::latex {

namespace {

const char* const kBeamerPreamble =
    "\\documentclass[11pt]{beamer}\n"
    // serif math: under Beamer's sans math \mathbf{q} and \boldsymbol{q} look the same
    "\\usefonttheme[onlymath]{serif}\n"
    "\\usepackage{amsmath}\n"
    "\\usepackage{amssymb}\n"
    "\\usepackage{booktabs}\n"
    "\\setbeamertemplate{navigation symbols}{}\n"
    "\\begin{document}\n";

std::string title_frame(const check::FileResult& f) {
  std::string s = "\\begin{frame}\n  \\centering\n  {\\Large " + file_heading(f) + "\\par}\n";
  if (!f.source.empty()) s += "  \\medskip{\\small " + escape_text(f.source) + "\\par}\n";
  return s + "\\end{frame}\n";
}

// \relax: a body that starts with a group ({\footnotesize ...}) must not be read as the
// frame's title or subtitle argument
std::string frame(const Piece& p) {
  std::string s = "\\begin{frame}\\relax\n";
  if (!p.heading.empty()) s += "\\frametitle{" + p.heading + "}\n";
  return s + p.body + "\\end{frame}\n";
}

}  // namespace

std::string render_beamer_document(const check::RunResult& run, const LatexOptions& options) {
  LatexOptions opt = options;
  opt.standalone = true;
  std::string s = generated_header(opt, "The derivations of " + std::to_string(run.files.size()) +
                                            (run.files.size() == 1 ? " file" : " files") +
                                            ", checked and typeset as Beamer frames.");
  s += kBeamerPreamble;
  for (const auto& f : run.files) {
    if (!f.parsed) continue;
    s += "\n% " + comment_text(f.path) + "\n";
    s += title_frame(f);
    for (const auto& p : file_pieces(f, opt)) s += frame(p);
  }
  s += "\n\\end{document}\n";
  return s;
}

}  // namespace dc::report::latex

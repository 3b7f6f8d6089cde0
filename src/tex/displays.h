#pragma once
// The parts of a LaTeX source that derivcheck reads: the `% derivcheck:` header, and every
// display (align, align*, equation, gather, \[ \], $$ $$) as a chain of expressions joined by
// `=`, each with its offset in the .tex file. Comments are blanked first (offsets kept), so
// commented-out math is never read.
#include <cstdint>
#include <string>
#include <vector>

#include <map>

#include "tex/math_lexer.h"
#include "tex/vocabulary.h"

namespace dc::tex {

/// One `;`-separated statement of a `% derivcheck:` line, and where it starts in the .tex.
struct HeaderStatement {
  std::string text;
  std::uint32_t offset = 0;
  bool sidecar = false;  // from the sidecar .deriv file (offset into it), not a comment of the .tex
};

/// An expression of a chain: its tokens (offsets in the .tex file), ending with Kind::end.
struct Expression {
  std::vector<MathToken> tokens;
  std::uint32_t offset = 0;  // where it starts
};

/// `lhs = rhs` between two expressions of a chain.
struct Relation {
  std::uint32_t offset = 0;        // of the `=` (or of \stackrel)
  bool starred = false;            // \stackrel{*}{=}, \overset{*}{=}: cites the assumptions
  std::vector<std::string> cited;  // `% derivcheck: by a, b` on its line
  std::uint32_t row_end = 0;       // where its row ends: its `\\`, or the end of the body
  bool row_tagged = false;         // the row has a \tag of its own
};

struct Display {
  std::uint32_t begin = 0, end = 0;  // the display, from \begin (or \[) to after \end (or \])
  std::string environment;           // "align*", "\[", "$$"
  std::string frame_title;           // of the Beamer frame it is in, if any
  std::string name;                  // % derivcheck: name NAME before it (default display_L<line>)
  bool skipped = false;              // % derivcheck: skip before it
  bool expect_refuted = false;       // % derivcheck: expect refuted before it
  std::vector<Expression> expressions;
  std::vector<Relation> relations;   // relations[k] joins expressions[k] and [k + 1]
  std::string not_understood;        // why the display cannot be a chain (empty: it can)
  std::uint32_t problem_offset = 0;  // where
  // A display of several equations (`a &= b \\ c &= d`: a row with its own left side) is one
  // Display per chain, all with the display's begin and end: `part` counts them from 0, and
  // `chain_begin` is where each chain starts.
  unsigned part = 0;
  std::uint32_t chain_begin = 0;
};

/// A `% derivcheck:` directive that applies to nothing (a `by` far from any step, a `skip` after
/// the last display): warning W602, never silently ignored.
struct StrayDirective {
  std::uint32_t offset = 0;
  std::string message;
};

struct TexDocument {
  std::map<std::string, TexMacro> macros;  // \newcommand, \DeclareMathOperator, \def of the source
  std::vector<HeaderStatement> header;
  std::vector<Display> displays;
  std::vector<StrayDirective> stray;
};

/// Scans a LaTeX source.
TexDocument scan_tex(const std::string& text);

}  // namespace dc::tex

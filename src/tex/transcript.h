#pragma once
// A LaTeX source written out in the derivation language: the header's statements, each on its
// own line, then a derivation per display that could be read (its steps are the TeX's readings),
// and a comment line for each display that could not. Every line records where it came from.
#include <cstdint>
#include <string>
#include <vector>

#include "check/result.h"
#include "tex/displays.h"

namespace dc::tex {

/// Where a line of the transcription comes from in the .tex file.
struct LineOrigin {
  std::uint32_t offset = 0;          // of its text (a header statement) or of its '=' (a step)
  bool verbatim = false;             // a header statement: its columns are the .tex file's columns
  std::vector<std::string> implied;  // assumptions cited by a \stackrel{*}{=}, not by name
  bool sidecar = false;  // a statement of the sidecar .deriv file: offset is into that file
};

/// A display that was found but not checked, and why: a W601 warning at `offset`; or a
/// directive that applies to nothing (W602).
struct Unread {
  std::uint32_t offset = 0;
  std::string why;
  std::vector<std::string> notes;
  bool stray_directive = false;
};

struct Transcript {
  std::string text;
  std::vector<LineOrigin> lines;            // lines[k]: line k + 1 of text
  std::vector<Unread> unread;               // in the order of their comment lines in text
  std::vector<std::uint32_t> unread_lines;  // the 1-based line of each one's comment
  check::DisplayCount count;
};

/// `text` is the .tex source the document was scanned from (for line numbers in block names).
Transcript transcribe(const TexDocument& doc, const std::string& text);

}  // namespace dc::tex

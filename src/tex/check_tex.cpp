#include "tex/check_tex.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "check/check_file.h"
#include "check/read_input.h"
#include "diag/render.h"
#include "tex/displays.h"
#include "tex/transcript.h"

namespace dc::tex {

namespace {

// Where offsets of the transcription stand in the .tex file: a header statement keeps its
// columns; any other line stands at its origin (the display's `=`, or the problem found).
class OriginMap {
 public:
  OriginMap(std::shared_ptr<const diag::SourceFile> tex,
            std::shared_ptr<const diag::SourceFile> sidecar, std::string transcript,
            std::vector<LineOrigin> lines)
      : tex_(std::move(tex)),
        sidecar_(std::move(sidecar)),
        text_(std::move(transcript)),
        lines_(std::move(lines)) {}

  std::uint32_t tex_offset(std::uint32_t offset) const {
    const std::size_t line_start = offset == 0 ? 0 : text_.rfind('\n', offset - 1) + 1;
    const auto line = std::size_t(std::count(
        text_.begin(), text_.begin() + long(std::min<std::size_t>(offset, text_.size())), '\n'));
    if (line >= lines_.size()) return std::uint32_t(tex_->text().size());
    const LineOrigin& o = lines_[line];
    return o.verbatim ? o.offset + std::uint32_t(offset - line_start) : o.offset;
  }
  diag::Location location(std::uint32_t offset) const {
    return file_of(offset).location(tex_offset(offset));
  }
  /// The file an offset of the transcription comes from: the .tex, or the sidecar header.
  const diag::SourceFile& file_of(std::uint32_t offset) const {
    const LineOrigin* o = origin_of(offset);
    return o && o->sidecar && sidecar_ ? *sidecar_ : *tex_;
  }
  bool verbatim(std::uint32_t offset) const {
    const auto line = std::size_t(std::count(
        text_.begin(), text_.begin() + long(std::min<std::size_t>(offset, text_.size())), '\n'));
    return line < lines_.size() && lines_[line].verbatim;
  }
  /// The transcription's line that holds the offset: what derivcheck read there.
  std::string reading_at(std::uint32_t offset) const {
    const std::size_t b = offset == 0 ? 0 : text_.rfind('\n', offset - 1) + 1;
    const std::size_t e = text_.find('\n', b);
    std::string s = text_.substr(b, e == std::string::npos ? std::string::npos : e - b);
    s.erase(0, s.find_first_not_of(' '));
    return s;
  }
  std::uint32_t line_offset(unsigned line) const {  // 1-based line of the transcription
    std::size_t at = 0;
    for (unsigned k = 1; k < line && at != std::string::npos; ++k) at = text_.find('\n', at) + 1;
    return std::uint32_t(at);
  }
  const diag::SourceFile& tex() const { return *tex_; }
  const LineOrigin* origin_of(std::uint32_t offset) const {
    const auto line = std::size_t(std::count(
        text_.begin(), text_.begin() + long(std::min<std::size_t>(offset, text_.size())), '\n'));
    return line < lines_.size() ? &lines_[line] : nullptr;
  }

 private:
  std::shared_ptr<const diag::SourceFile> tex_, sidecar_;
  std::string text_;
  std::vector<LineOrigin> lines_;
};

// "slides.tex:12:3" in a note (sema's "first declared at ...") names a place in the
// transcription: the same place in the user's files.
std::string note_at_origin(const std::string& note, const std::string& path, const OriginMap& map) {
  const std::string tag = path + ":";
  const auto at = note.find(tag);
  if (at == std::string::npos) return note;
  unsigned line = 0, column = 0;
  int used = 0;
  if (std::sscanf(note.c_str() + at + tag.size(), "%u:%u%n", &line, &column, &used) != 2 ||
      line == 0)
    return note;
  const std::uint32_t offset = map.line_offset(line) + (column > 0 ? column - 1 : 0);
  const auto loc = map.location(offset);
  return note.substr(0, at) + map.file_of(offset).path() + ":" + std::to_string(loc.line) + ":" +
         std::to_string(loc.column) + note.substr(at + tag.size() + std::size_t(used));
}

// A diagnostic of the transcription, shown at the .tex file's line with what was read there.
std::string render_at_origin(const diag::Diagnostic& d, const OriginMap& map) {
  diag::Diagnostic shown = d;
  for (auto& n : shown.notes) n = note_at_origin(n, map.tex().path(), map);
  const std::uint32_t at = map.tex_offset(d.span.begin);
  const bool verbatim = map.verbatim(d.span.begin);
  shown.span = {at, verbatim ? at + (d.span.end - d.span.begin) : at + 1};
  if (!verbatim && d.code != diag::Code::tex_not_understood &&
      d.code != diag::Code::tex_stray_directive)
    shown.notes.insert(shown.notes.begin(),
                       "derivcheck read this line as: " + map.reading_at(d.span.begin));
  return diag::render(shown, map.file_of(d.span.begin));
}

void remap_steps(check::FileResult& fr, const OriginMap& map) {
  for (auto& b : fr.blocks) {
    b.line = map.location(map.line_offset(b.line)).line;
    for (auto& s : b.steps) {
      const auto at = map.location(map.line_offset(s.line));
      s.line = at.line;
      s.column = at.column;
    }
  }
}

// A star cites every assumption; that it did not need some of them is no news (W402 is only
// for the names an author wrote).
void drop_star_notes(check::FileResult& fr, const OriginMap& map) {
  auto implied = [&](const diag::Diagnostic& d) {
    if (d.code != diag::Code::unneeded_citation) return false;
    const LineOrigin* o = map.origin_of(d.span.begin);
    if (!o) return false;
    for (const auto& name : o->implied)
      if (d.message.find("'" + name + "'") != std::string::npos) return true;
    return false;
  };
  fr.diagnostics.erase(std::remove_if(fr.diagnostics.begin(), fr.diagnostics.end(), implied),
                       fr.diagnostics.end());
}

void add_unread(check::FileResult& fr, const Transcript& t, const OriginMap& map) {
  for (std::size_t k = 0; k < t.unread.size(); ++k) {
    const std::uint32_t at = map.line_offset(t.unread_lines[k]);
    const Unread& u = t.unread[k];
    std::vector<std::string> notes = u.notes;
    if (u.stray_directive) {
      notes.push_back(
          "a 'by' goes on a line of the display, after the step's '='; skip, expect and name go "
          "before a display");
      fr.diagnostics.push_back(
          {diag::Severity::warning, diag::Code::tex_stray_directive, u.why, {at, at + 1}, notes});
      continue;
    }
    notes.push_back(
        "this display is not checked; --strict fails the run on it, and "
        "'% derivcheck: skip' before it leaves it out on purpose");
    fr.diagnostics.push_back({diag::Severity::warning,
                              diag::Code::tex_not_understood,
                              "display not understood: " + u.why,
                              {at, at + 1},
                              notes});
  }
  std::stable_sort(fr.diagnostics.begin(), fr.diagnostics.end(),
                   [](const diag::Diagnostic& a, const diag::Diagnostic& b) {
                     return a.span.begin < b.span.begin;
                   });
}

// The sidecar's lines as header statements (blank lines and comment lines left out).
void add_sidecar_header(TexDocument& doc, const Sidecar& sidecar) {
  std::size_t begin = 0;
  while (begin <= sidecar.text.size()) {
    std::size_t end = sidecar.text.find('\n', begin);
    if (end == std::string::npos) end = sidecar.text.size();
    const std::string line = sidecar.text.substr(begin, end - begin);
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') {
      const auto last = line.find_last_not_of(" \t\r");
      doc.header.push_back(
          {line.substr(first, last - first + 1), std::uint32_t(begin + first), true});
    }
    begin = end + 1;
  }
}

}  // namespace

check::FileResult check_tex_source(const std::string& path, const std::string& text,
                                   const check::CheckOptions& options, const Sidecar* sidecar) {
  TexDocument doc = scan_tex(text);
  const bool use_sidecar = sidecar && doc.header.empty();
  if (use_sidecar) add_sidecar_header(doc, *sidecar);
  const Transcript t = transcribe(doc, text);
  // The header's notation strings are only read back here, never typeset: the raw-TeX
  // allowlist (which keeps generated LaTeX safe) does not apply, so \bm{q} is a notation.
  check::CheckOptions reading = options;
  reading.unsafe_tex = true;
  check::FileResult fr = check::check_source(path, t.text, reading);
  const auto map = std::make_shared<OriginMap>(
      std::make_shared<diag::SourceFile>(path, text),
      use_sidecar ? std::make_shared<diag::SourceFile>(sidecar->path, sidecar->text) : nullptr,
      t.text, t.lines);
  remap_steps(fr, *map);
  drop_star_notes(fr, *map);
  add_unread(fr, t, *map);
  fr.rendered_diagnostics.clear();
  for (const auto& d : fr.diagnostics) fr.rendered_diagnostics.push_back(render_at_origin(d, *map));
  if (fr.diagnostics_dropped > 0)
    fr.rendered_diagnostics.push_back(path + ": note: " + std::to_string(fr.diagnostics_dropped) +
                                      " more diagnostics not shown\n");
  fr.origin = [map](std::uint32_t offset) { return map->location(offset); };
  fr.displays = t.count;
  return fr;
}

check::FileResult check_tex_file(const std::string& path, const check::CheckOptions& options) {
  check::InputText in = check::read_input(path, options.max_input_bytes);
  if (!in.ok()) return check::unreadable_file(path, "file", in.error);
  const std::string sidecar_path = std::filesystem::path(path).replace_extension(".deriv").string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(sidecar_path, ec))
    return check_tex_source(path, in.text, options);
  check::InputText side = check::read_input(sidecar_path, options.max_input_bytes);
  if (!side.ok()) return check::unreadable_file(sidecar_path, "the sidecar header", side.error);
  const Sidecar sidecar{sidecar_path, side.text};
  return check_tex_source(path, in.text, options, &sidecar);
}

}  // namespace dc::tex

#include "tex/annotate.h"

#include <algorithm>
#include <map>

#include "tex/displays.h"

namespace dc::tex {

namespace {

using check::Verdict;

struct Insertion {
  std::uint32_t offset;
  std::string text;
};

const char* const kMarkDefinitions =
    "% marks added by derivcheck tex --annotate\n"
    "\\providecommand{\\dcproved}{\\ensuremath{\\surd}}\n"
    "\\providecommand{\\dcrefuted}{\\ensuremath{\\times}}\n"
    "\\providecommand{\\dcunknown}{\\ensuremath{?}}\n";

std::string mark(Verdict v) {
  if (v == Verdict::proved) return "\\dcproved";
  if (v == Verdict::refuted || v == Verdict::vacuous) return "\\dcrefuted";
  return "\\dcunknown";
}

// Text for a footnote: TeX's special characters escaped.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{':
      case '}':
      case '$':
      case '&':
      case '#':
      case '%':
      case '_': out += std::string("\\") + c; break;
      case '^': out += "\\^{}"; break;
      case '~': out += "\\~{}"; break;
      default: out += c;
    }
  }
  return out;
}

std::string why_not_proved(const check::StepResult& s) {
  std::string why = "derivcheck: line " + std::to_string(s.line) + ": " +
                    std::string(check::verdict_name(s.verdict()));
  if (s.counterexample) {
    std::string at;
    for (const auto& a : s.counterexample->point)
      at += (at.empty() ? "" : ", ") + a.name + " = " + a.value;
    why += " at " + (at.empty() ? std::string("any point") : at);
    why += ", where the left side is " + s.counterexample->lhs_value + " and the right side " +
           s.counterexample->rhs_value;
  } else if (!s.message.empty()) {
    why += ": " + s.message;
  }
  return escaped(why);
}

// The marks of one display's checked block: one per row (steps on one row share it), and one
// footnote after the display for the steps not proved.
void annotate_display(const Display& d, const check::BlockResult& b, std::vector<Insertion>& out) {
  if (!b.well_typed || b.steps.size() != d.relations.size()) return;
  std::map<std::uint32_t, std::string> marks;  // row end -> its marks
  std::map<std::uint32_t, bool> tagged;
  std::string notes;
  for (std::size_t k = 0; k < b.steps.size(); ++k) {
    const Relation& r = d.relations[k];
    std::string& m = marks[r.row_end];
    m += (m.empty() ? "" : "\\,") + mark(b.steps[k].verdict());
    tagged[r.row_end] = r.row_tagged;
    if (b.steps[k].verdict() != Verdict::proved)
      notes += "\\footnote{" + why_not_proved(b.steps[k]) + "}";
  }
  for (const auto& [end, m] : marks) {
    if (tagged[end]) continue;  // the author's own \tag stays; the footnote still says it
    out.push_back({end, d.environment == "$$" ? " \\eqno{" + m + "}" : " \\tag*{" + m + "}"});
  }
  if (!notes.empty()) out.push_back({d.end, notes});
}

}  // namespace

std::string annotate(const std::string& text, const check::FileResult& checked) {
  const TexDocument doc = scan_tex(text);
  std::vector<Insertion> edits;
  const std::size_t document = text.find("\\begin{document}");
  edits.push_back({std::uint32_t(document == std::string::npos ? 0 : document), kMarkDefinitions});
  // blocks follow the checked displays in order; each stands at its display's first line
  auto line_of = [&](std::uint32_t offset) {
    return unsigned(1 + std::count(text.begin(), text.begin() + long(offset), '\n'));
  };
  std::size_t next = 0;
  for (const auto& d : doc.displays) {
    if (next >= checked.blocks.size()) break;
    const std::uint32_t at = d.part == 0 ? d.begin : d.chain_begin;
    if (d.skipped || !d.not_understood.empty() || line_of(at) != checked.blocks[next].line)
      continue;
    annotate_display(d, checked.blocks[next++], edits);
  }
  std::stable_sort(edits.begin(), edits.end(),
                   [](const Insertion& a, const Insertion& b) { return a.offset > b.offset; });
  std::string out = text;
  for (const auto& e : edits) out.insert(e.offset, e.text);
  return out;
}

}  // namespace dc::tex

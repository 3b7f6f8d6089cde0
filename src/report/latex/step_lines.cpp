#include "report/latex/step_lines.h"

#include <algorithm>

#include "report/latex/tex_expr.h"
#include "report/latex/tex_width.h"

namespace dc::report::latex {

namespace {

std::vector<std::string> split_at_breaks(const std::string& tex) {
  std::vector<std::string> parts(1);
  for (char c : tex) {
    if (c == kAuthorBreak)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  for (auto& p : parts) {  // the break sat next to an operator's spaces
    while (!p.empty() && p.front() == ' ') p.erase(p.begin());
    while (!p.empty() && p.back() == ' ') p.pop_back();
  }
  return parts;
}

// Greedy: as many terms on a line as fit in its budget, at least one.
std::vector<std::string> fill(const std::string& part, double first_budget, double later_budget) {
  if (first_budget <= 0) return {part};
  std::vector<std::string> lines;
  std::string line;
  double used = 0;
  for (const auto& term : top_level_terms(part)) {
    const double w = tex_width_em(term) + (line.empty() ? 0 : 0.3);
    const double budget = lines.empty() ? first_budget : later_budget;
    if (!line.empty() && used + w > budget) {
      lines.push_back(line);
      line.clear();
      used = 0;
    }
    line += (line.empty() ? "" : " ") + term;
    used += w;
  }
  lines.push_back(line);
  return lines;
}

// The positions of tex's characters that stand outside every group: braces and \begin ...
// \end, and with brackets also ( ) and [ ]. A control sequence is skipped whole (\{ and \(
// open nothing).
std::vector<std::size_t> top_level_positions(const std::string& tex, bool brackets) {
  std::vector<std::size_t> out;
  int depth = 0;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    const char c = tex[i];
    if (c == '\\') {
      if (tex.compare(i, 6, "\\begin") == 0) ++depth;
      if (tex.compare(i, 4, "\\end") == 0) --depth;
      ++i;
      continue;
    }
    if (c == '{' || (brackets && (c == '(' || c == '['))) ++depth;
    if (c == '}' || (brackets && (c == ')' || c == ']'))) --depth;
    if (depth == 0) out.push_back(i);
  }
  return out;
}

// the & that separates an align row's columns
std::size_t top_level_ampersand(const std::string& row) {
  for (std::size_t i : top_level_positions(row, false))
    if (row[i] == '&') return i;
  return std::string::npos;
}

}  // namespace

std::vector<std::string> top_level_terms(const std::string& tex) {
  std::vector<std::string> terms;
  std::size_t begin = 0;
  for (std::size_t i : top_level_positions(tex, true)) {
    // a binary + or -: spaces on both sides (a unary minus has none after it)
    const bool op = (tex[i] == '+' || tex[i] == '-') && i > 0 && tex[i - 1] == ' ' &&
                    i + 1 < tex.size() && tex[i + 1] == ' ';
    if (!op) continue;
    std::size_t end = i;
    while (end > begin && tex[end - 1] == ' ') --end;
    if (end == begin) continue;  // nothing before it yet
    terms.push_back(tex.substr(begin, end - begin));
    begin = i;
  }
  terms.push_back(tex.substr(begin));
  return terms;
}

std::string fitting_size(const std::vector<std::string>& rows, double width_em) {
  if (width_em <= 0) return {};
  double left = 0, right = 0;  // the two columns of the align
  for (const auto& row : rows) {
    const std::size_t amp = top_level_ampersand(row);
    left = std::max(left, tex_width_em(row.substr(0, amp)));
    if (amp != std::string::npos) right = std::max(right, tex_width_em(row.substr(amp + 1)));
  }
  const double natural = left + right;
  // the sizes of an 11pt document: \small 10pt, \footnotesize 9pt, \scriptsize 8pt
  static const std::pair<const char*, double> sizes[] = {{"\\small", 10.0 / 11},
                                                         {"\\footnotesize", 9.0 / 11}};
  if (natural <= width_em) return {};
  for (const auto& [name, scale] : sizes)
    if (natural * scale <= width_em) return name;
  return "\\scriptsize";
}

std::vector<std::string> step_lines(const StepText& step, double width_em) {
  std::vector<std::string> rows;
  const std::vector<std::string> lhs = split_at_breaks(step.lhs);
  for (std::size_t i = 0; i + 1 < lhs.size(); ++i)
    rows.push_back(i == 0 ? lhs[i] : "\\quad " + lhs[i]);
  const std::string lead = lhs.size() > 1 ? "\\quad " + lhs.back() : lhs.back();
  const double column = tex_width_em(lead);
  // a very wide start leaves little room: still break, into lines of at least 40 % of the width
  const double first =
      width_em > 0 ? std::max(width_em - column - tex_width_em(step.relation), 0.4 * width_em) : 0;
  const double later = width_em > 0 ? std::max(width_em - column - 1.0, 0.4 * width_em) : 0;
  bool first_row = true;
  for (const auto& part : split_at_breaks(step.rhs)) {
    for (const auto& line : fill(part, first_row ? first : later, later)) {
      rows.push_back(first_row ? (lead.empty() ? "" : lead + " ") + "&" + step.relation + " " + line
                               : "&\\qquad " + line);
      first_row = false;
    }
  }
  return rows;
}

}  // namespace dc::report::latex

namespace dc::report::latex {

namespace {

int size_rank(const std::string& size) {  // larger is smaller type
  if (size.empty()) return 0;
  if (size == "\\small") return 1;
  if (size == "\\footnotesize") return 2;
  return 3;
}

// the start alone on the first row, every step indented under it
std::vector<std::string> start_on_own_line(const std::vector<StepText>& steps, double width_em) {
  std::string start = steps.front().lhs;
  start.erase(std::remove(start.begin(), start.end(), kAuthorBreak), start.end());
  std::vector<std::string> rows{"&" + start};
  for (const auto& step : steps)
    for (auto& row : step_lines({"", step.relation, step.rhs}, width_em - 2.0))
      rows.push_back("&\\qquad " + row.substr(1));
  return rows;
}

}  // namespace

ChainLayout lay_out_chain(const std::vector<StepText>& steps, double width_em) {
  ChainLayout side_by_side;
  for (const auto& step : steps)
    for (auto& row : step_lines(step, width_em)) side_by_side.rows.push_back(std::move(row));
  side_by_side.size = fitting_size(side_by_side.rows, width_em);
  if (steps.empty() || steps.front().lhs.empty() || size_rank(side_by_side.size) <= 1)
    return side_by_side;
  // a conjunction's later equations have starts of their own: they stay side by side
  if (std::any_of(steps.begin() + 1, steps.end(), [](const StepText& s) { return !s.lhs.empty(); }))
    return side_by_side;
  ChainLayout stacked{start_on_own_line(steps, width_em), {}};
  stacked.size = fitting_size(stacked.rows, width_em);
  return size_rank(stacked.size) < size_rank(side_by_side.size) ? stacked : side_by_side;
}

}  // namespace dc::report::latex

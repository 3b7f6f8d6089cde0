#include "expand/blocks.h"

#include <regex>

#include "check/check_file.h"
#include "check/read_input.h"
#include "diag/render.h"
#include "expand/expand.h"
#include "expand/print.h"

namespace dc::expand {

namespace {

struct Line {
  std::string text;
  std::uint32_t offset = 0;  // of its first byte in the file
};

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t nl = text.find('\n', at);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    out.push_back({text.substr(at, end - at), std::uint32_t(at)});
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return out;
}

// The line without its comment and surrounding blanks (a '#' inside a string is not a comment).
std::string code_of(const std::string& line) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < line.size()) out += line[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '#') break;
    if (c == '"') in_string = true;
    out += c;
  }
  const auto b = out.find_first_not_of(" \t\r"), e = out.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : out.substr(b, e - b + 1);
}

std::string first_word(const std::string& code) {
  std::size_t i = 0;
  while (i < code.size() && (std::isalnum(static_cast<unsigned char>(code[i])) || code[i] == '_')) ++i;
  return code.substr(0, i);
}

struct Block {
  std::size_t header = 0, end = 0;  // line indices
  std::string name, title;          // title with its quotes, as written
  std::string expr, target;
  diag::Span expr_span, header_span;
  std::string error;                // malformed: why
};

std::vector<Block> find_blocks(const std::vector<Line>& lines) {
  static const std::regex header(R"(^expand\s+([A-Za-z][A-Za-z0-9_]*)\s*("(?:[^"\\]|\\.)*")?\s*:$)");
  static const std::regex towards(R"(^(.*\S)\s+towards\s+matrix_of\s+([A-Za-z][A-Za-z0-9_]*)$)");
  std::vector<Block> out;
  bool in_block = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string code = code_of(lines[i].text);
    const std::string w = first_word(code);
    if (in_block) {
      if (code == "end") in_block = false;
      continue;
    }
    if (w == "claim" || w == "derivation") {
      in_block = true;
      continue;
    }
    if (w != "expand") continue;
    Block b;
    b.header = i;
    b.header_span = {lines[i].offset, lines[i].offset + std::uint32_t(lines[i].text.size())};
    std::smatch m;
    if (!std::regex_match(code, m, header)) b.error = "expected 'expand NAME \"title\":' with the expression on the next line";
    else b.name = m[1], b.title = m[2];
    std::size_t j = i + 1;
    std::string expr;
    while (j < lines.size() && code_of(lines[j].text) != "end") {
      const std::string c = code_of(lines[j].text);
      const std::string cw = first_word(c);
      if (cw == "claim" || cw == "derivation" || cw == "expand") break;
      if (!c.empty()) {
        if (expr.empty()) b.expr_span = {lines[j].offset, lines[j].offset + std::uint32_t(lines[j].text.size())};
        else b.expr_span.end = lines[j].offset + std::uint32_t(lines[j].text.size());
        expr += (expr.empty() ? "" : " ") + c;
      }
      ++j;
    }
    if (j >= lines.size() || code_of(lines[j].text) != "end") {
      if (b.error.empty()) b.error = "expand block '" + b.name + "' is not closed: add 'end' on a line of its own";
      b.end = j == 0 ? 0 : j - 1;
    } else {
      b.end = j;
    }
    if (b.error.empty() && (expr.empty() || b.end < b.header + 2))
      b.error = "an expand block has the expression on a line of its own, then 'end'";
    if (std::regex_match(expr, m, towards)) b.expr = m[1], b.target = m[2];
    else b.expr = expr;
    if (b.expr_span.end == 0) b.expr_span = b.header_span;
    out.push_back(b);
    i = b.end;
  }
  return out;
}

}  // namespace

bool has_expand_blocks(const std::string& text) {
  if (text.find("expand") == std::string::npos) return false;
  return !find_blocks(split_lines(text)).empty();
}

check::FileResult check_source_with_expansions(const std::string& path, const std::string& text,
                                               const check::CheckOptions& options) {
  const auto lines = split_lines(text);
  const auto blocks = find_blocks(lines);
  if (blocks.empty()) return check::check_source(path, text, options);
  std::vector<std::string> out;
  for (const auto& l : lines) out.push_back(l.text);
  auto blank = [&](const Block& b) {
    for (std::size_t i = b.header; i <= b.end && i < out.size(); ++i) out[i].clear();
  };
  auto join = [&] {
    std::string s;
    for (std::size_t i = 0; i < out.size(); ++i) s += out[i] + (i + 1 < out.size() ? "\n" : "");
    return s;
  };
  // the file without its expand blocks: the declarations, claims and assumptions they use
  for (const auto& b : blocks) blank(b);
  check::FileResult base = check::check_source(path, join(), options);
  if (base.bad_input || !base.parsed) return base;

  std::vector<diag::Diagnostic> errors;
  for (const auto& b : blocks) {
    if (!b.error.empty()) {
      errors.push_back({diag::Severity::error, diag::Code::unexpected_token, b.error, b.header_span, {}});
      continue;
    }
    try {
      ExpandOptions eo;
      eo.target = b.target;
      const auto steps = expand_steps(base.parsed->ast, base.parsed->program, *parse_expression(b.expr), eo);
      // the same lines: header, the whole chain on the expression's line, blank lines, end
      out[b.header] = "derivation " + b.name + (b.title.empty() ? "" : " " + b.title) + ":";
      std::string chain = "  ";
      for (std::size_t i = 0; i < steps.size(); ++i) {
        chain += (i ? " = " : "") + print_expr(*steps[i].expr);
        for (std::size_t j = 0; j < steps[i].by.size(); ++j) chain += (j ? ", " : " by ") + steps[i].by[j];
      }
      out[b.header + 1] = chain;
      out[b.end] = "end";
    } catch (const ExpandError& e) {
      errors.push_back({diag::Severity::error, diag::Code::not_linear, std::string("cannot expand: ") + e.what(), b.expr_span,
                        {"expand takes a product of quaternions: named quaternions declared as pairs, pure(x), conj(...)"}});
    }
  }
  check::FileResult fr = check::check_source(path, join(), options);
  if (!errors.empty()) {
    const diag::SourceFile original(path, text);
    for (const auto& d : errors) {
      fr.diagnostics.push_back(d);
      fr.rendered_diagnostics.push_back(diag::render(d, original));
    }
    fr.bad_input = true;
  }
  return fr;
}

check::FileResult check_file_with_expansions(const std::string& path, const check::CheckOptions& options) {
  check::InputText in = check::read_input(path, options.max_input_bytes);
  if (!in.ok()) return check::unreadable_file(path, "file", in.error);
  if (!has_expand_blocks(in.text)) return check::check_source(path, std::move(in.text), options);
  return check_source_with_expansions(path, in.text, options);
}

}  // namespace dc::expand

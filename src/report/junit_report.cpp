#include "report/junit_report.h"

#include <charconv>
#include <cmath>
#include <pugixml.hpp>
#include <sstream>

#include "report/console.h"

namespace dc::report {

namespace {

using check::Verdict;

// A residual can be megabytes of polynomial; CI views choke on that, and the JSON report has it
// whole.
constexpr std::size_t kMaxResidual = 2000;

// The synthetic test cases; parentheses keep them apart from block names, which are identifiers.
constexpr const char* kInputCase = "(input)";
constexpr const char* kInternalCase = "(internal)";

/// Appends the code point as UTF-8.
void put_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

bool xml_char(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

/// The text with every byte sequence that is not a UTF-8 encoded XML 1.0 Char replaced by
/// U+FFFD. pugixml escapes markup but passes other bytes through (and writes control
/// characters as references like &#1;, which XML 1.0 forbids too), so strict parsers would
/// reject the report of a file that quotes such bytes.
std::string xml_safe(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    char32_t c = 0;
    if (b0 < 0x80) {
      len = 1, c = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      len = 2, c = b0 & 0x1Fu;
    } else if ((b0 & 0xF0) == 0xE0) {
      len = 3, c = b0 & 0x0Fu;
    } else if ((b0 & 0xF8) == 0xF0) {
      len = 4, c = b0 & 0x07u;
    }
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      ok = (b & 0xC0) == 0x80;
      c = (c << 6) | (b & 0x3Fu);
    }
    // Overlong forms and surrogates are not valid UTF-8.
    static constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && c >= kMin[len] && !(c >= 0xD800 && c <= 0xDFFF) && xml_char(c);
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      put_utf8(out, 0xFFFD);
      ++i;  // resynchronise at the next byte
    }
  }
  return out;
}

std::string seconds_text(double s) {
  if (!std::isfinite(s) || s < 0) s = 0;
  char buf[64];
  // to_chars, unlike printf, does not follow the locale's decimal separator.
  const auto r = std::to_chars(buf, buf + sizeof buf, s, std::chars_format::fixed, 3);
  return std::string(buf, r.ptr);
}

void set(pugi::xml_node node, const char* name, std::string_view value) {
  node.append_attribute(name).set_value(xml_safe(value).c_str());
}

void set(pugi::xml_node node, const char* name, std::size_t value) {
  node.append_attribute(name).set_value(std::to_string(value).c_str());
}

void text(pugi::xml_node node, std::string_view value) {
  node.append_child(pugi::node_pcdata).set_value(xml_safe(value).c_str());
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string step_name(const std::string& path, const check::StepResult& s) {
  return "step " + std::to_string(s.index) + ", " + step_location(path, s);
}

/// The step a failing block's <testcase> points at: the first that is not proved, or (all
/// proved, yet not met under --strict) the first that needs an assumption it does not cite.
/// None for a block that expected a refutation: no step is wrong there, the block is.
const check::StepResult* failing_step(const check::BlockResult& b) {
  if (b.met || b.expect == syntax::Expectation::refuted) return nullptr;
  for (const auto& s : b.steps)
    if (s.verdict() != Verdict::proved) return &s;
  for (const auto& s : b.steps)
    if (!s.uncited.empty()) return &s;
  return nullptr;
}

/// What a reader of a CI log needs about one step to fix it without rerunning: the claim,
/// where it fails, by how much, and what might help.
std::string step_details(const std::string& path, const check::StepResult& s) {
  std::string t = step_name(path, s) + ": " + std::string(check::verdict_name(s.verdict()));
  if (s.counterexample && !s.counterexample->exact) t += " (numerically)";
  t += "\n  claimed: " + s.lhs_text;
  t += " " + s.relation + " ";  // an inequality's relation, not '='
  t += s.rhs_text + "\n";
  if (!s.cited.empty()) t += "  cited: " + join(s.cited, ", ") + "\n";
  if (!s.instance.empty()) t += "  instance: " + s.instance + "\n";
  if (s.counterexample) {
    const auto& ce = *s.counterexample;
    std::vector<std::string> at;
    for (const auto& a : ce.point) at.push_back(a.name + " = " + a.value);
    t += "  counterexample: at " + (at.empty() ? std::string("any point") : join(at, ", ")) + "\n";
    t += "    left side:  " + s.lhs_text + " = " + value_text(ce.lhs) + "\n";
    t += "    right side: " + s.rhs_text + " = " + value_text(ce.rhs) + "\n";
  }
  if (!s.residual.empty() && s.verdict() != Verdict::proved) {
    std::string r = value_text(s.residual);
    if (r.size() > kMaxResidual)
      r = r.substr(0, kMaxResidual) + " ... (" + std::to_string(r.size() - kMaxResidual) +
          " more characters; the JSON report has all of it)";
    t += "  residual (left - right): " + r + "\n";
  }
  if (!s.message.empty() && s.verdict() != Verdict::proved) t += "  " + s.message + "\n";
  for (const auto& h : s.hints) t += "  hint: " + h + "\n";
  return t;
}

/// The <failure> of a block that was checked (it has steps) but did not meet its expectation.
void add_failure(pugi::xml_node tc, const check::BlockResult& b, const std::string& path) {
  std::string message, type, details;
  if (b.expect == syntax::Expectation::refuted) {
    message = "expected a refutation, but no step was refuted";
    type = "not_refuted";
    for (const auto& s : b.steps) details += step_details(path, s);
  } else {
    std::size_t wrong = 0;
    for (const auto& s : b.steps) {
      if (s.verdict() == Verdict::proved) continue;
      if (wrong++ == 0) {
        message = step_name(path, s) + ": " + std::string(check::verdict_name(s.verdict()));
        type = std::string(check::verdict_name(s.verdict()));
      }
      details += step_details(path, s);
    }
    if (wrong > 1) message += " (and " + std::to_string(wrong - 1) + " more steps not proved)";
  }
  // Every step proved yet not met: the model says so, the report must not contradict it.
  if (message.empty()) message = "the block did not meet its expectation", type = "not_met";
  auto failure = tc.append_child("failure");
  set(failure, "message", message);
  set(failure, "type", type);
  text(failure, details);
}

/// The rendered diagnostics that point into the block's text, so that a block's <error> says
/// what is wrong with it. With no source to map them (cannot happen for a file that has blocks)
/// or none inside the block, all of the file's.
std::string block_diagnostics(const check::FileResult& f, std::size_t block_index) {
  std::string inside, all;
  const bool mapped = f.parsed && f.parsed->program.blocks.size() == f.blocks.size() &&
                      f.rendered_diagnostics.size() >= f.diagnostics.size();
  for (std::size_t i = 0; i < f.rendered_diagnostics.size(); ++i) all += f.rendered_diagnostics[i];
  if (!mapped) return all;
  const diag::Span span = f.parsed->program.blocks[block_index].ast->span;
  for (std::size_t i = 0; i < f.diagnostics.size(); ++i) {
    const diag::Span d = f.diagnostics[i].span;
    if (d.begin >= span.begin && d.begin <= span.end) inside += f.rendered_diagnostics[i];
  }
  return inside.empty() ? all : inside;
}

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0;
};

pugi::xml_node add_testcase(pugi::xml_node suite, const check::FileResult& f,
                            const std::string& classname, std::string_view name, unsigned line,
                            double seconds) {
  auto tc = suite.append_child("testcase");
  set(tc, "classname", classname);
  set(tc, "name", name);
  set(tc, "file", f.path);
  if (line > 0) set(tc, "line", std::size_t{line});
  set(tc, "time", seconds_text(seconds));
  return tc;
}

/// The suite's <properties>: the run's version and seed, the file's title and source.
void add_properties(pugi::xml_node suite, const check::RunResult& run, const check::FileResult& f) {
  auto props = suite.append_child("properties");
  const auto property = [&](const char* name, const std::string& value) {
    auto p = props.append_child("property");
    set(p, "name", name);
    set(p, "value", value);
  };
  property("derivcheck.version", run.version);
  property("derivcheck.seed", std::to_string(run.seed));
  if (!f.title.empty()) property("title", f.title);
  if (!f.source.empty()) property("source", f.source);
}

/// The testcase of a file with bad input: one <error> naming the first error and its code.
void add_input_errors(pugi::xml_node suite, const check::FileResult& f,
                      const std::string& classname, Counts& n) {
  std::size_t n_errors = 0;
  const diag::Diagnostic* first = nullptr;
  for (const auto& d : f.diagnostics) {
    if (d.severity != diag::Severity::error) continue;
    ++n_errors;
    if (!first) first = &d;
  }
  unsigned line = 0;
  std::string message =
      std::to_string(n_errors) + (n_errors == 1 ? " error" : " errors") + " in the input";
  std::string type = "bad_input";
  if (first) {
    if (f.parsed) line = f.location(first->span.begin).line;
    message += "; first: " + (line ? "line " + std::to_string(line) + ": " : std::string()) +
               first->message;
    type = std::string(diag::code_name(first->code));
    message += " [" + type + "]";
  }
  auto tc = add_testcase(suite, f, classname, kInputCase, line, 0);
  auto error = tc.append_child("error");
  set(error, "message", message);
  set(error, "type", type);
  text(error, join(f.rendered_diagnostics, ""));
  ++n.tests, ++n.errors;
}

/// One testcase per block: an <error> if it was not checked, a <failure> if it missed its
/// expectation, and the console's text of the block as <system-out>.
void add_block(pugi::xml_node suite, const check::FileResult& f, std::size_t i,
               const std::string& classname, Counts& n) {
  const auto& b = f.blocks[i];
  double seconds = 0;
  for (const auto& s : b.steps) seconds += s.seconds;
  // a failing block points at its failing step: the line a CI annotation should mark
  const check::StepResult* failing = b.well_typed ? failing_step(b) : nullptr;
  auto tc = add_testcase(suite, f, classname, b.name, failing ? failing->line : b.line, seconds);
  ++n.tests;
  // A block without steps was not checked either: the parser dropped its only step (and said
  // so), even if what remained elaborated without errors.
  if (!b.well_typed || b.steps.empty()) {
    auto error = tc.append_child("error");
    set(error, "message", "not checked: the block has errors");
    set(error, "type", "not_checked");
    text(error, block_diagnostics(f, i));
    ++n.errors;
  } else if (!b.met) {
    add_failure(tc, b, f.path);
    ++n.failures;
  }
  std::ostringstream console;
  print_block(console, b, f.path, ConsoleOptions{}, f.displays.has_value());
  text(tc.append_child("system-out"), console.str());
}

/// The testcase for the exact verdict and the Eigen cross-check disagreeing.
void add_internal_errors(pugi::xml_node suite, const check::FileResult& f,
                         const std::string& classname, Counts& n) {
  auto tc = add_testcase(suite, f, classname, kInternalCase, 0, 0);
  auto error = tc.append_child("error");
  set(error, "message",
      "the exact verdict and the Eigen cross-check disagree: a bug in derivcheck");
  set(error, "type", "internal_error");
  text(error, join(f.internal_errors, "\n") + "\n");
  ++n.tests, ++n.errors;
}

Counts add_suite(pugi::xml_node root, const check::RunResult& run, const check::FileResult& f) {
  Counts n;
  auto suite = root.append_child("testsuite");
  set(suite, "name", f.path);
  // The counts are only known at the end; attributes keep their order of creation, and the
  // conventional order (name, tests, failures, errors, skipped, time) is easiest to read.
  auto tests = suite.append_attribute("tests"), failures = suite.append_attribute("failures"),
       errors = suite.append_attribute("errors");
  set(suite, "skipped", std::size_t{0});
  set(suite, "time", seconds_text(f.seconds));
  add_properties(suite, run, f);

  const std::string classname = junit_classname(f.path);
  if (f.bad_input) add_input_errors(suite, f, classname, n);
  for (std::size_t i = 0; i < f.blocks.size(); ++i) add_block(suite, f, i, classname, n);
  if (!f.internal_errors.empty()) add_internal_errors(suite, f, classname, n);
  // Diagnostics, warnings included, as the console printed them.
  if (!f.rendered_diagnostics.empty())
    text(suite.append_child("system-err"), join(f.rendered_diagnostics, ""));

  tests.set_value(std::to_string(n.tests).c_str());
  failures.set_value(std::to_string(n.failures).c_str());
  errors.set_value(std::to_string(n.errors).c_str());
  return n;
}

}  // namespace

std::string junit_classname(const std::string& path) {
  std::string p = path;
  constexpr std::string_view ext = ".deriv";
  if (p.size() > ext.size() && p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
    p.resize(p.size() - ext.size());
  std::string out, part;
  std::istringstream parts(p);
  while (std::getline(parts, part, '/')) {
    if (part.empty() || part == ".") continue;
    out += (out.empty() ? "" : ".") + part;
  }
  return out.empty() ? path : out;
}

std::string junit_report(const check::RunResult& run) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version").set_value("1.0");
  decl.append_attribute("encoding").set_value("UTF-8");

  auto root = doc.append_child("testsuites");
  set(root, "name", "derivcheck");
  auto tests = root.append_attribute("tests"), failures = root.append_attribute("failures"),
       errors = root.append_attribute("errors");
  set(root, "skipped", std::size_t{0});
  set(root, "time", seconds_text(run.seconds));

  Counts total;
  for (const auto& f : run.files) {
    const Counts n = add_suite(root, run, f);
    total.tests += n.tests, total.failures += n.failures, total.errors += n.errors;
  }
  tests.set_value(std::to_string(total.tests).c_str());
  failures.set_value(std::to_string(total.failures).c_str());
  errors.set_value(std::to_string(total.errors).c_str());

  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace dc::report

#include "report/console.h"

#include <algorithm>

#include "report/summary.h"

namespace dc::report {

namespace {

using check::Verdict;

struct Style {
  bool on;
  std::string green() const { return on ? "\033[32m" : ""; }
  std::string red() const { return on ? "\033[31m" : ""; }
  std::string yellow() const { return on ? "\033[33m" : ""; }
  std::string dim() const { return on ? "\033[2m" : ""; }
  std::string bold() const { return on ? "\033[1m" : ""; }
  std::string reset() const { return on ? "\033[0m" : ""; }
};

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string mark(Verdict v, const Style& st) {
  switch (v) {
    case Verdict::proved: return st.green() + "\u2713" + st.reset();
    case Verdict::refuted:
    case Verdict::vacuous: return st.red() + "\u2717" + st.reset();
    case Verdict::unknown: return st.yellow() + "?" + st.reset();
    case Verdict::limit: return st.yellow() + "!" + st.reset();
    case Verdict::error: return st.red() + "!" + st.reset();
  }
  return "?";
}

// A condition longer than this is elided: the JSON report (--report json=FILE) keeps it whole.
constexpr std::size_t kConditionWidth = 120;
constexpr std::size_t kResidualWidth = 400;

std::string elide_condition(const std::string& text) {
  if (text.size() <= kConditionWidth) return text;
  const std::size_t rel = text.rfind(text.find(" != ") != std::string::npos ? " != " : " >= ");
  const std::string tail = rel == std::string::npos ? std::string() : text.substr(rel);
  std::string head = text.substr(0, 60);
  while (!head.empty() && head.back() == ' ') head.pop_back();
  return head + " ..." + tail + " (" + std::to_string(text.size()) +
         " characters; whole in the JSON report)";
}

void print_step(std::ostream& out, const check::StepResult& s, const check::BlockResult& b,
                const std::string& path, const Style& st, const ConsoleOptions& opt,
                bool read_from_tex) {
  out << "      " << mark(s.verdict(), st) << " ";
  if (b.kind == "derivation" || b.steps.size() > 1) out << "step " << s.index << ", ";
  out << step_location(path, s) << ": " << check::verdict_name(s.verdict());
  if (s.counterexample && !s.counterexample->exact) out << " (numerically)";
  std::vector<std::string> conds;
  for (const auto& c : s.shown_conditions) conds.push_back(elide_condition(c.text));
  // a cited instance: the claim shows with its substitution, not among the assumptions used
  std::vector<std::string> used = s.used;
  const std::string claim = s.instance.substr(0, s.instance.find('['));
  if (!s.instance.empty()) used.erase(std::remove(used.begin(), used.end(), claim), used.end());
  if (!used.empty()) out << ", using " << join(used, ", ");
  if (!s.instance.empty()) out << ", by " << s.instance;
  if (!conds.empty()) out << st.dim() << " where " << join(conds, ", ") << st.reset();
  out << "\n";
  // from LaTeX: what derivcheck understood the TeX to say, so that a misreading shows at once
  if (read_from_tex) {
    // appended, not operator+ of temporaries: GCC 12 warns (-Wstringop-overflow, falsely)
    std::string reading = s.lhs_text;
    reading.append(" = ").append(s.rhs_text);
    if (reading.size() > kResidualWidth) reading.replace(kResidualWidth, std::string::npos, " ...");
    out << st.dim() << "          read as: " << reading << st.reset() << "\n";
  }
  if (!s.message.empty() && s.verdict() != Verdict::proved)
    out << "          " << s.message << "\n";
  for (const auto& h : s.hints) out << "          " << h << "\n";
  if (opt.certificates && !s.certificate.empty()) {
    for (std::size_t k = 0; k < s.certificate.size(); ++k)
      out << "          certificate[" << k << "]: " << join(s.certificate[k], "; ") << "\n";
  }
  if (s.counterexample) {
    const auto& ce = *s.counterexample;
    std::vector<std::string> pts;
    for (const auto& a : ce.point) pts.push_back(a.name + " = " + a.value);
    out << "          at " << (pts.empty() ? std::string("any point") : join(pts, ", ")) << "\n";
    out << "          left side:  " << s.lhs_text << " = " << ce.lhs_value << "\n";
    out << "          right side: " << s.rhs_text << " = " << ce.rhs_value << "\n";
  }
  if (s.verdict() != Verdict::proved && !s.residual.empty()) {
    std::string r = s.residual_shown.empty() || s.residual_shown.size() > kResidualWidth
                        ? s.residual_value
                        : s.residual_shown;
    // resize, not substr + " ...": GCC 12 warns (-Warray-bounds, falsely) about the temporary
    if (r.size() > kResidualWidth) {
      r.resize(kResidualWidth);
      r += " ... (whole in the JSON report)";
    }
    out << "          residual (left - right): " << r << "\n";
  }
}

}  // namespace

std::string step_location(const std::string& path, const check::StepResult& s) {
  return path + ":" + std::to_string(s.line) + ":" + std::to_string(s.column);
}

std::string value_text(const std::vector<std::string>& c) {
  if (c.size() == 1) return c[0];
  if (c.size() == 4) return "(" + c[0] + ", [" + c[1] + ", " + c[2] + ", " + c[3] + "])";
  return "[" + join(c, ", ") + "]";
}

std::string display_count_line(const check::DisplayCount& n) {
  return "displays: " + std::to_string(n.found) + " found, " + std::to_string(n.checked) +
         " checked, " + std::to_string(n.not_understood) + " not understood, " +
         std::to_string(n.skipped) + " skipped by the author";
}

std::string summary_line(const check::RunResult& run) {
  const Summary n = summarize(run);
  std::string s =
      std::to_string(n.files) + (n.files == 1 ? " file, " : " files, ") + std::to_string(n.blocks) +
      (n.blocks == 1 ? " block: " : " blocks: ") + std::to_string(n.blocks_met) + " as expected, " +
      std::to_string(n.blocks - n.blocks_met) + " not; steps: " + std::to_string(n.proved) +
      " proved, " + std::to_string(n.refuted) + " refuted, " + std::to_string(n.unknown) +
      " unknown, " + std::to_string(n.limit) + " limit";
  // the rarer verdicts only when they occur, so that the usual line stays short
  if (n.vacuous) s += ", " + std::to_string(n.vacuous) + " vacuous";
  if (n.error) s += ", " + std::to_string(n.error) + " error";
  if (n.files_with_errors)
    s += "; " + std::to_string(n.files_with_errors) +
         (n.files_with_errors == 1 ? " file" : " files") + " with errors";
  return s + " (seed " + std::to_string(run.seed) + ")";
}

void print_block(std::ostream& out, const check::BlockResult& b, const std::string& path,
                 const ConsoleOptions& opt, bool read_from_tex) {
  const Style st{opt.color};
  out << "  " << (b.met ? st.green() + "\u2713" : st.red() + "\u2717") << st.reset() << " "
      << b.kind << " " << st.bold() << b.name << st.reset();
  if (!b.title.empty()) out << " \"" << b.title << "\"";
  if (b.expect == syntax::Expectation::refuted)
    out << st.dim() << " (expect refuted)" << st.reset();
  if (!b.well_typed)
    out << ": not checked (errors above)";
  else if (!b.met) {
    const bool all_proved =
        !b.steps.empty() && std::all_of(b.steps.begin(), b.steps.end(), [](const auto& s) {
          return s.verdict() == check::Verdict::proved;
        });
    if (b.expect == syntax::Expectation::refuted)
      out << ": NOT REFUTED";
    else if (all_proved)
      out << ": NOT MET (--strict: a step needs an assumption it does not cite)";
    else
      out << ": NOT PROVED";
  }
  out << "\n";
  for (const auto& s : b.steps) print_step(out, s, b, path, st, opt, read_from_tex);
}

void print_console(std::ostream& out, const check::RunResult& run, const ConsoleOptions& opt) {
  const Style st{opt.color};
  for (const auto& f : run.files) {
    for (const auto& d : f.rendered_diagnostics) out << d;
    const bool all_met = !f.bad_input && std::all_of(f.blocks.begin(), f.blocks.end(),
                                                     [](const auto& b) { return b.met; });
    if (opt.quiet && all_met && f.internal_errors.empty()) continue;
    out << st.bold() << f.path << st.reset();
    if (!f.title.empty()) out << ": " << f.title;
    out << "\n";
    for (const auto& b : f.blocks) {
      if (opt.quiet && b.met) continue;
      print_block(out, b, f.path, opt, f.displays.has_value());
    }
    for (const auto& e : f.internal_errors)
      out << st.red() << "internal error: " << st.reset() << e << "\n";
    if (f.displays) out << "  " << display_count_line(*f.displays) << "\n";
  }
  out << "summary: " << summary_line(run) << "\n";
}

}  // namespace dc::report

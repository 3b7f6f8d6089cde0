#include "report/latex/latex_document.h"

#include <cstdlib>
#include <optional>
#include <filesystem>
#include <set>

#include "report/latex/escape.h"
#include "report/latex/piece.h"
#include "report/latex/step_lines.h"
#include "report/latex/tex_expr.h"
#include "report/latex/tex_form.h"
#include "report/latex/tex_poly.h"
#include "report/latex/tex_text.h"

namespace dc::report::latex {

namespace {

using check::Verdict;

const char* const kRefutedMark = "\\overset{\\times}{\\neq}";
const char* const kUnknownMark = "\\overset{?}{=}";

// An inequality's step prints its relation where an equation's prints '=' (issue 14): the
// mark's last '=' becomes it, and a refuted one is crossed out.
std::string with_relation(const std::string& mark, syntax::Relation::Kind r) {
  using K = syntax::Relation::Kind;
  if (r == K::eq || r == K::ne) return mark;
  const std::string rel = r == K::le ? "\\le" : r == K::lt ? "<" : r == K::ge ? "\\ge" : ">";
  if (mark == kRefutedMark || mark == "\\neq") {
    std::string crossed = "\\overset{\\times}{\\not";
    crossed += rel;
    crossed += "}";
    return crossed;
  }
  const std::size_t at = mark.rfind('=');
  if (at == std::string::npos) return mark;
  std::string out = mark.substr(0, at);
  out += rel;
  out += mark.substr(at + 1);
  return out;
}

// What a chain of steps shows between its ends: = when every step is an equation, <= (<) when
// each is = or <= (and one <), and so on; nullopt when the directions are mixed.
std::optional<syntax::Relation::Kind> chain_relation(const syntax::Block& b) {
  using K = syntax::Relation::Kind;
  bool below = false, above = false, strict = false;
  for (std::size_t i = 1; i < b.steps.size(); ++i) {
    const K r = b.steps[i].relation;
    below = below || r == K::le || r == K::lt;
    above = above || r == K::ge || r == K::gt;
    strict = strict || r == K::lt || r == K::gt;
  }
  if (below && above) return std::nullopt;
  if (below) return strict ? K::lt : K::le;
  if (above) return strict ? K::gt : K::ge;
  return K::eq;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// The printers a file's items share, with the notation in force at one item.
struct Printers {
  Printers(const sema::Program& p, const sema::NotationTable& n, ParenStyle style)
      : names(p, n), poly(names, known_squares(p, names)), parens(style) {}
  TexNames names;
  TexPoly poly;
  ParenStyle parens;

  std::string expr(const syntax::Expr& e) const { return tex_expr(e, names, parens); }
  std::string relation(const syntax::Relation& r) const { return tex_relation(r, names, parens); }
};

class FileRenderer {
 public:
  FileRenderer(const check::FileResult& file, const LatexOptions& options)
      : file_(file), opt_(options), prog_(file.parsed->program) {}

  std::vector<Piece> pieces() {
    std::vector<Piece> out;
    for (const auto& item : file_.parsed->ast.items) {
      if (const auto* b = std::get_if<syntax::Block>(&item)) {
        if (!selected(*b)) continue;
        if (const auto* cb = checked_block(*b)) out.push_back(block(*cb));
      } else if (const auto* x =
                     std::get_if<syntax::Expand>(&item)) {  // the derivation written for it
        for (const auto& cb : prog_.blocks)
          if (cb.expansion == x && selected(*cb.ast)) out.push_back(block(cb));
      } else if (const auto* e = std::get_if<syntax::Emit>(&item)) {
        if (!selected(e->name.text)) continue;
        for (const auto& ce : prog_.emits)
          if (ce.ast == e) {
            if (auto p = emit(ce)) out.push_back(*p);
          }
      } else if (const auto* t = std::get_if<syntax::Table>(&item)) {
        if (!selected(t->name.text)) continue;
        for (const auto& ct : prog_.tables)
          if (ct.ast == t) out.push_back(table(ct));
      }
    }
    return out;
  }

 private:
  // --blocks, --exclude-expected-refuted, `latex: hide`: what the author chose to typeset
  bool selected(const std::string& name) const {
    const auto& only = opt_.layout.blocks;
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  }
  bool selected(const syntax::Block& b) const {
    if (b.latex_hide) return false;
    if (opt_.layout.exclude_expected_refuted && b.expect == syntax::Expectation::refuted)
      return false;
    return selected(b.name.text);
  }

  const sema::CheckedBlock* checked_block(const syntax::Block& b) const {
    for (const auto& cb : prog_.blocks)
      if (cb.ast == &b) return &cb;
    return nullptr;
  }

  const check::BlockResult* block_result(const std::string& name) const {
    for (const auto& br : file_.blocks)
      if (br.name == name) return &br;
    return nullptr;
  }

  static const check::StepResult* step_result(const check::BlockResult* br, unsigned index) {
    if (!br) return nullptr;
    for (const auto& s : br->steps)
      if (s.index == index) return &s;
    return nullptr;
  }

  std::string mark_for(const check::StepResult* s) const {
    if (!s) return kUnknownMark;
    switch (s->verdict()) {
      case Verdict::proved: return s->used.empty() ? "=" : opt_.mark;
      case Verdict::refuted:
      case Verdict::vacuous: return kRefutedMark;
      case Verdict::unknown:
      case Verdict::limit:
      case Verdict::error: return kUnknownMark;
    }
    return kUnknownMark;
  }

  // The symbol that introduces the list of assumptions: * for \overset{*}{=} and \stackrel{*}{=}.
  std::string note_symbol() const {
    const std::string& m = opt_.mark;
    for (const std::string head : {"\\overset{", "\\stackrel{"}) {
      if (m.rfind(head, 0) != 0) continue;
      int depth = 1;
      for (std::size_t i = head.size(); i < m.size(); ++i) {
        if (m[i] == '\\')
          ++i;  // \{ and \} are not braces
        else if (m[i] == '{')
          ++depth;
        else if (m[i] == '}' && --depth == 0)
          return "${}^{" + m.substr(head.size(), i - head.size()) + "}$";
      }
    }
    return "$" + m + "$";
  }

  // ---- exact strings of the result tree back to TeX ----
  std::optional<GiNaC::ex> parse_exact(const std::string& text) const {
    GiNaC::symtab table;
    for (const auto& s : prog_.symbols) table[s.name] = s.symbol;
    try {
      GiNaC::parser reader(table, true);
      return reader(text);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }

  std::string exact_tex(const std::string& text, const Printers& pr, bool named = false) const {
    if (auto e = parse_exact(text)) {
      if (named && !GiNaC::is_a<GiNaC::numeric>(*e))
        return pr.poly.named_polynomial(GiNaC::expand(*e));
      return pr.poly.scalar(*e);
    }
    return "\\text{" + escape_text(text) + "}";
  }

  // "[1, 0, -2]" and "(1, [0, 0, 1])" as the describe_point of check/format.h writes them
  std::string point_value_tex(std::string_view text, const Printers& pr) const {
    auto trim = [](std::string_view s) {
      while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
      while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
      return s;
    };
    text = trim(text);
    if (text.size() >= 2 && (text.front() == '[' || text.front() == '(')) {
      const bool vec = text.front() == '[';
      std::vector<std::string> parts;
      int depth = 0;
      std::size_t start = 1;
      for (std::size_t i = 1; i + 1 < text.size(); ++i) {
        if (text[i] == '[' || text[i] == '(') ++depth;
        if (text[i] == ']' || text[i] == ')') --depth;
        if (text[i] == ',' && depth == 0) {
          parts.push_back(point_value_tex(text.substr(start, i - start), pr));
          start = i + 1;
        }
      }
      parts.push_back(point_value_tex(text.substr(start, text.size() - 1 - start), pr));
      return vec ? "[" + join(parts, ", ") + "]^{\\mathsf{T}}" : "(" + join(parts, ", ") + ")";
    }
    return exact_tex(std::string(text), pr);
  }

  std::string components_tex(const std::vector<std::string>& c, const Printers& pr) const {
    std::vector<std::string> t;
    for (const auto& x : c) t.push_back(exact_tex(x, pr));
    if (t.size() == 1) return t[0];
    // a long note may break after a component's comma rather than run into the margin
    if (t.size() == 3) return "[" + join(t, ",\\allowbreak ") + "]^{\\mathsf{T}}";
    if (t.size() == 4)
      return "(" + t[0] + ",\\allowbreak [" + t[1] + ",\\allowbreak " + t[2] + ",\\allowbreak " +
             t[3] + "]^{\\mathsf{T}})";
    if (t.size() == 9) {
      std::string s = "\\left[\\begin{smallmatrix} ";
      for (std::size_t i = 0; i < 9; ++i) s += (i == 0 ? "" : i % 3 == 0 ? " \\\\ " : " & ") + t[i];
      return s + " \\end{smallmatrix}\\right]";
    }
    return "[" + join(t, ", ") + "]";
  }

  std::string point_name_tex(const std::string& name, const Printers& pr) const {
    if (prog_.named_value(name)) return pr.names.name(name);
    for (const auto& s : prog_.symbols)
      if (s.name == name) return pr.names.symbol(s.symbol);
    return default_name_tex(name, core::Type::scalar());
  }

  // ---- statements of facts, for the notes and tables ----
  std::string fact_tex(const std::string& name, const sema::CheckedBlock* in,
                       const Printers& pr) const {
    if (const sema::Assumption* a = prog_.assumption(name, in); a && a->ast)
      return "$" + pr.relation(a->ast->relation) + "$";
    for (const auto& cb : prog_.blocks)
      if (cb.ast->name.text == name && cb.ast->steps.size() >= 2)
        return "$" + pr.expr(*cb.ast->steps.front().expr) + " = " +
               pr.expr(*cb.ast->steps.back().expr) + "$";
    return escape_text(name);
  }

  std::vector<std::string> used_facts(const check::BlockResult* br) const {
    std::vector<std::string> out;
    if (!br) return out;
    for (const auto& s : br->steps)
      if (s.verdict() == Verdict::proved)
        for (const auto& u : s.used)
          if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    return out;
  }

  // the conditions as the checker presents them (check/shown_conditions.h), each once
  std::vector<std::string> conditions_tex(const std::vector<check::ShownCondition>& shown,
                                          std::set<std::string>& seen, const Printers& pr) const {
    std::vector<std::string> out;
    for (const auto& c : shown)
      if (seen.insert(c.text).second)
        out.push_back(c.text.size() > kConditionWidth
                          ? elided_condition(c)
                          : "$" + tex_condition(c, pr.names, pr.poly) + "$");
    return out;
  }

  std::string conditions_note(const std::vector<check::ShownCondition>& shown,
                              const Printers& pr) const {
    std::set<std::string> seen;
    const std::vector<std::string> conds = conditions_tex(shown, seen, pr);
    if (conds.empty()) return {};
    return "where " + join(conds, ", ");
  }

  // left - right of a refuted step, when the checker read it as a scalar times a value
  std::string residual_sentence(const check::StepResult& s, const Printers& pr) const {
    if (!s.residual_form || s.residual_shown.size() > kConditionWidth) return {};
    try {
      return " The left side minus the right side is $" +
             tex_form(*check::resolve_leaves(*s.residual_form, prog_), pr.names, pr.poly) + "$.";
    } catch (const std::exception&) {
      return {};
    }
  }

  // The math lines and the notes under them, in the chosen environment.
  // size: a font size switch for the math lines when they are too wide even when broken
  std::string display(const std::vector<std::string>& lines, const std::vector<std::string>& notes,
                      const std::string& size = {}) const {
    std::string s = size.empty() ? "" : "{" + size + "\n";
    const bool aligned = opt_.env == "aligned";
    if (aligned && opt_.standalone) s += "\\[\n";
    s += "\\begin{" + opt_.env + "}\n";
    for (std::size_t i = 0; i < lines.size(); ++i)
      s += "  " + lines[i] +
           (i + 1 < lines.size() || (aligned && !notes.empty()) ? " \\\\\n" : "\n");
    if (aligned)
      for (std::size_t i = 0; i < notes.size(); ++i)
        s += "  &\\text{\\footnotesize " + notes[i] + "}" +
             (i + 1 < notes.size() ? " \\\\\n" : "\n");
    s += "\\end{" + opt_.env + "}\n";
    if (aligned && opt_.standalone) s += "\\]\n";
    if (!aligned)
      for (const auto& n : notes) s += "{\\footnotesize\\noindent " + n + "\\par}\n";
    if (!size.empty()) s += "\\par}\n";  // the group ends the paragraph in its own size
    return s;
  }

  // A title: its text escaped, its $...$ math typeset in the file's notation; the name if none.
  static std::string title_tex(const syntax::Title& title, const std::string& name,
                               const Printers& pr) {
    if (title.empty()) return escape_text(name);
    std::string s;
    for (const auto& part : title) {
      if (part.math.empty()) {
        s += escape_text(part.text);
        continue;
      }
      s += "$" + pr.expr(*part.math[0]);
      for (std::size_t i = 0; i < part.relations.size(); ++i)
        s += " " + tex_relation_op(part.relations[i]) + " " + pr.expr(*part.math[i + 1]);
      s += "$";
    }
    return s;
  }

  static std::string step_tex(const syntax::Step& step, const Printers& pr) {
    return tex_expr(*step.expr, pr.names, pr.parens, step.breaks);
  }

  Piece block(const sema::CheckedBlock& cb) {
    const syntax::Block& b = *cb.ast;
    const Printers pr(prog_, cb.notation, opt_.layout.parens);
    const check::BlockResult* br = block_result(b.name.text);
    Piece p{b.name.text,
            b.kind == syntax::Block::Kind::claim ? "claim" : "derivation",
            title_tex(b.title_parts, b.name.text, pr),
            {}};
    std::vector<std::string> notes;
    std::vector<check::ShownCondition> shown;
    const bool single = b.steps.size() == 2;
    const double width = opt_.layout.break_width(opt_.standalone) / kPointsPerEm;
    std::vector<StepText> texts;
    for (std::size_t i = 1; i < b.steps.size(); ++i) {
      if (b.steps[i].starts_chain) continue;  // the start of a conjunction's next equation
      const unsigned number = syntax::step_number(b, i);
      const check::StepResult* s = step_result(br, number);
      std::string lhs;
      if (i == 1)
        lhs = step_tex(b.steps[0], pr);
      else if (b.steps[i - 1].starts_chain)
        lhs = "\\text{and } " + step_tex(b.steps[i - 1], pr);
      texts.push_back(
          {lhs, with_relation(mark_for(s), b.steps[i].relation), step_tex(b.steps[i], pr)});
      if (!s) continue;
      const std::string which = single ? std::string("This does not hold")
                                       : "Step " + std::to_string(number) + " does not hold";
      if (s->verdict() == Verdict::proved) {
        shown.insert(shown.end(), s->shown_conditions.begin(), s->shown_conditions.end());
      } else if (s->verdict() == Verdict::refuted && s->counterexample) {
        const auto& ce = *s->counterexample;
        std::vector<std::string> at;
        for (const auto& a : ce.point)
          at.push_back("$" + point_name_tex(a.name, pr) + " = " + point_value_tex(a.value, pr) +
                       "$");
        notes.push_back("$\\times$~" + which + (ce.exact ? "" : " (numerically)") + ": at " +
                        (at.empty() ? std::string("every point") : join(at, ", ")) +
                        " the left side is $" + components_tex(ce.lhs, pr) +
                        "$ and the right side $" + components_tex(ce.rhs, pr) + "$." +
                        residual_sentence(*s, pr));
      } else if (s->verdict() == Verdict::refuted) {
        notes.push_back("$\\times$~" + which + ".");
      } else if (s->verdict() == Verdict::vacuous) {  // fails like a refutation, with its reason
        notes.push_back("$\\times$~" + which + ": " + escape_text(s->message) + ".");
      } else {
        std::string why = s->message.empty() ? std::string("not proved") : s->message;
        if (why[0] >= 'a' && why[0] <= 'z' && single)
          why[0] = static_cast<char>(why[0] - 'a' + 'A');
        notes.push_back("?~" + (single ? std::string() : "Step " + std::to_string(number) + ": ") +
                        escape_text(why) + ".");
      }
    }
    std::vector<std::string> facts;
    for (const auto& u : used_facts(br)) facts.push_back(fact_tex(u, &cb, pr));
    if (!facts.empty()) notes.insert(notes.begin(), note_symbol() + "~" + join(facts, ", "));
    if (auto c = conditions_note(shown, pr); !c.empty()) notes.push_back(c);
    const ChainLayout layout = lay_out_chain(texts, width);
    p.body = display(layout.rows, notes, layout.size);
    return p;
  }

  std::optional<Piece> emit(const sema::CheckedEmit& ce) {
    const check::EmitResult* er = nullptr;
    for (const auto& e : file_.emits)
      if (e.name == ce.ast->name.text) er = &e;
    if (!er) return std::nullopt;
    const Printers pr(prog_, ce.notation, opt_.layout.parens);
    std::vector<std::string> notes;
    if (auto c = conditions_note(er->shown_conditions, pr); !c.empty()) notes.push_back(c);
    const double width = opt_.layout.break_width(opt_.standalone) / kPointsPerEm;
    const ChainLayout layout =
        lay_out_chain({{ce.ast->title, "=", pr.poly.value(er->value)}}, width);
    return Piece{ce.ast->name.text, "emit", {}, display(layout.rows, notes, layout.size)};
  }

  // A table row's formula: a claim's equations with each relation as its step's verdict gives
  // it (=, \\neq, or the unknown mark); a derivation as its first and last expressions.
  std::string table_formula(const syntax::Block& b, const check::BlockResult* br, bool all_proved,
                            const Printers& pr) const {
    std::string formula;
    if (b.kind == syntax::Block::Kind::claim) {
      formula = pr.expr(*b.steps[0].expr);
      for (std::size_t i = 1; i < b.steps.size(); ++i) {
        if (b.steps[i].starts_chain) {
          formula += " \\quad\\text{and}\\quad " + pr.expr(*b.steps[i].expr);
          continue;
        }
        const check::StepResult* st = step_result(br, syntax::step_number(b, i));
        const std::string rel = !st                                 ? kUnknownMark
                                : st->verdict() == Verdict::proved  ? "="
                                : st->verdict() == Verdict::refuted ? "\\neq"
                                                                    : kUnknownMark;
        formula += " " + with_relation(rel, b.steps[i].relation) + " " + pr.expr(*b.steps[i].expr);
      }
    } else {
      const auto chain = chain_relation(b);
      formula = pr.expr(*b.steps.front().expr) + " " +
                (all_proved && chain
                     ? with_relation("=", *chain)
                     : with_relation(kUnknownMark, chain.value_or(syntax::Relation::Kind::eq))) +
                " " + pr.expr(*b.steps.back().expr);
    }
    return formula;
  }

  Piece table(const sema::CheckedTable& ct) {
    const Printers pr(prog_, ct.notation, opt_.layout.parens);
    Piece p{ct.ast->name.text, "table", title_tex(ct.ast->title_parts, ct.ast->name.text, pr), {}};
    // every column but the verdict's wraps: inline math breaks after its relations and binary
    // operators, so a long formula stays inside a Beamer frame too (0.84 of the line, plus the
    // column gaps and the verdict, fits 307 pt)
    std::string s =
        "\\begin{center}\n\\begin{tabular}{@{}p{0.22\\linewidth}p{0.34\\linewidth}p{0."
        "28\\linewidth}l@{}}\n"
        "\\toprule\nRule & Formula & Assumptions & \\\\\n\\midrule\n";
    for (std::size_t row : ct.rows) {
      const sema::CheckedBlock& cb = prog_.blocks[row];
      const syntax::Block& b = *cb.ast;
      const check::BlockResult* br = block_result(b.name.text);
      bool all_proved = br && !br->steps.empty(), refuted = false;
      if (br)
        for (const auto& st : br->steps) {
          all_proved = all_proved && st.verdict() == Verdict::proved;
          refuted = refuted || st.verdict() == Verdict::refuted;
        }
      const std::string formula = table_formula(b, br, all_proved, pr);
      std::vector<std::string> assumptions;
      for (const auto& a : cb.assumptions)
        if (a.ast) assumptions.push_back("$" + pr.relation(a.ast->relation) + "$");
      for (const auto& u : used_facts(br)) {
        const std::string f = fact_tex(u, &cb, pr);
        if (std::find(assumptions.begin(), assumptions.end(), f) == assumptions.end())
          assumptions.push_back(f);
      }
      // where the rule is defined: the divisors its proof needed non-zero
      std::set<std::string> seen;
      if (br)
        for (const auto& st : br->steps)
          for (const auto& c : conditions_tex(st.shown_conditions, seen, pr))
            assumptions.push_back(c);
      const std::string verdict = all_proved ? "$\\checkmark$" : refuted ? "$\\times$" : "?";
      // the wrapping columns ragged right: justified, a narrow column stretches its spaces (a
      // cell is a group, and neither column ends the row, so \\ keeps its meaning)
      auto ragged = [](const std::string& cell) {
        return cell.empty() ? cell : "\\raggedright " + cell;
      };
      s += ragged(title_tex(b.title_parts, b.name.text, pr)) + " & " + ragged("$" + formula + "$") +
           " & " + ragged(join(assumptions, ", ")) + " & " + verdict + " \\\\\n";
    }
    s += "\\bottomrule\n\\end{tabular}\n\\end{center}\n";
    p.body = s;
    return p;
  }

  const check::FileResult& file_;
  const LatexOptions& opt_;
  const sema::Program& prog_;
};

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

std::string generated_header(const LatexOptions& opt, const std::string& what) {
  return "% " + comment_text(what) + "\n% Generated by derivcheck " + comment_text(opt.version) +
         " (derivcheck latex): do not edit, regenerate.\n";
}

std::vector<Piece> file_pieces(const check::FileResult& file, const LatexOptions& options) {
  return FileRenderer(file, options).pieces();
}

std::string file_heading(const check::FileResult& f) {
  return escape_text(f.title.empty() ? stem(f.path) : f.title);
}

double Layout::break_width(bool standalone) const {
  if (width_pt > 0) return width_pt;
  if (beamer) return kBeamerTextWidthPt;
  return standalone ? kArticleTextWidthPt : 0;
}

std::optional<double> parse_tex_length(std::string_view text) {
  static const std::pair<std::string_view, double> units[] = {
      {"pt", 1.0},          {"bp", 72.27 / 72}, {"mm", 72.27 / 25.4},
      {"cm", 72.27 / 2.54}, {"in", 72.27},      {"em", kPointsPerEm}};
  for (const auto& [unit, points] : units) {
    if (text.size() <= unit.size() || text.substr(text.size() - unit.size()) != unit) continue;
    const std::string number(text.substr(0, text.size() - unit.size()));
    char* end = nullptr;
    const double v = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size() || !(v > 0) || v > 1e4) return std::nullopt;
    return v * points;
  }
  return std::nullopt;
}

std::string unknown_block_names(const check::RunResult& run, const Layout& layout) {
  std::set<std::string> known;
  for (const auto& f : run.files) {
    if (!f.parsed) continue;
    for (const auto& item : f.parsed->ast.items) {
      if (const auto* b = std::get_if<syntax::Block>(&item)) known.insert(b->name.text);
      if (const auto* x = std::get_if<syntax::Expand>(&item)) known.insert(x->name.text);
      if (const auto* e = std::get_if<syntax::Emit>(&item)) known.insert(e->name.text);
      if (const auto* t = std::get_if<syntax::Table>(&item)) known.insert(t->name.text);
    }
  }
  std::vector<std::string> unknown;
  for (const auto& name : layout.blocks)
    if (!known.count(name)) unknown.push_back("'" + name + "'");
  return join(unknown, ", ");
}

std::string render_document(const check::RunResult& run, const LatexOptions& options) {
  if (options.layout.beamer) return render_beamer_document(run, options);
  LatexOptions opt = options;
  opt.standalone = true;
  std::string s = generated_header(opt, "The derivations of " + std::to_string(run.files.size()) +
                                            (run.files.size() == 1 ? " file" : " files") +
                                            ", checked and typeset.");
  s += "\\documentclass[11pt]{article}\n"
       "\\usepackage[a4paper,margin=2cm]{geometry}\n"
       "\\usepackage{amsmath}\n"
       "\\usepackage{amssymb}\n"
       "\\usepackage{booktabs}\n"
       "\\setlength{\\parindent}{0pt}\n"
       "\\begin{document}\n";
  for (const auto& f : run.files) {
    if (!f.parsed) continue;
    s += "\n% " + comment_text(f.path) + "\n";
    s += "\\section*{" + file_heading(f) + "}\n";
    if (!f.source.empty()) s += "{\\small " + escape_text(f.source) + "\\par}\n";
    for (const auto& p : file_pieces(f, opt)) {
      if (!p.heading.empty()) s += "\\subsection*{" + p.heading + "}\n";
      s += p.body;
    }
  }
  s += "\n\\end{document}\n";
  return s;
}

std::vector<TexFile> render_fragments(const check::RunResult& run, const LatexOptions& options) {
  LatexOptions opt = options;
  opt.standalone = false;
  std::vector<TexFile> out;
  for (const auto& f : run.files) {
    if (!f.parsed) continue;
    for (const auto& p : file_pieces(f, opt)) {
      const std::string what = p.kind + " " + p.name + " of " + f.path + "; needs \\usepackage{" +
                               kFragmentPackages + "}";
      out.push_back({stem(f.path) + "-" + p.name + ".tex", generated_header(opt, what) + p.body});
    }
  }
  return out;
}

}  // namespace dc::report::latex

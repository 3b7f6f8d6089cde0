#include "sema/elaborate.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "diag/hints.h"
#include "diag/render.h"
#include "sema/builtins.h"
#include "sema/raw_tex.h"
#include "sema/type_name.h"
#include "syntax/parser.h"
#include "syntax/print.h"

namespace dc::sema {

using core::Op;
using core::Term;
using core::TermPtr;
using core::Type;
using diag::Code;
using syntax::Expr;
using K = syntax::Expr::Kind;

GiNaC::numeric parse_number(std::string_view lit) {
  GiNaC::numeric value = 0, scale = 1;
  bool frac = false;
  for (char c : lit) {
    if (c == '.') {
      frac = true;
      continue;
    }
    value = value * 10 + (c - '0');
    if (frac) scale *= 10;
  }
  return value / scale;
}

namespace {

struct TypeError {};  // unwinds to the statement; the diagnostic is in the sink

struct Binding {
  enum class Kind { value, def } kind = Kind::value;
  TermPtr term;                      // value
  const syntax::Def* def = nullptr;  // def
  syntax::Span declared;
  bool generic_vector = false;  // a `vector p` of fresh symbols (usable as matrix_of's variable)
  std::string component_of{};   // "vector p": this is one of p's components p1, p2, p3
};

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] != b[j - 1])});
      prev = cur;
    }
  }
  return row[b.size()];
}

class Elaborator {
 public:
  Elaborator(const syntax::SourceFile& src, diag::Sink& sink, TexTrust tex_trust,
             const Expander* expander = nullptr)
      : src_(src), sink_(sink), tex_trust_(tex_trust), expander_(expander) {}

  Program run(const syntax::File& file) {
    prog_.ast = &file;
    for (const auto& item : file.items) {
      try {
        std::visit([&](const auto& x) { item_(x); }, item);
      } catch (const TypeError&) {
      }
    }
    return std::move(prog_);
  }

  // The term of e among a program's names and definitions, or null (type_in in sema/expansion.h).
  TermPtr typed_among(const Program& p, const Expr& e) {
    for (const auto& s : p.symbols)
      env_[s.name] = Binding{
          Binding::Kind::value, Term::make(Op::symbol, Type::scalar(), {}, s.symbol), nullptr, {}};
    if (p.ast)
      for (const auto& item : p.ast->items)
        if (const auto* d = std::get_if<syntax::Def>(&item))
          env_[d->name.text] = Binding{Binding::Kind::def, nullptr, d, {}};
    for (const auto& nv : p.names)
      env_[nv.name] = Binding{Binding::Kind::value, nv.term, nullptr, {}};
    try {
      return elab(e);
    } catch (const TypeError&) {
      return nullptr;
    }
  }

 private:
  // ---------------- statements ----------------
  void item_(const syntax::Meta& m) { (m.key == "title" ? prog_.title : prog_.source) = m.value; }

  void item_(const syntax::Declaration& d) {
    using DK = syntax::Declaration::Kind;
    if (d.init) {
      const syntax::Name& n = d.names[0];
      check_new_name(n);
      TermPtr t = elab(*d.init);
      const Type want = d.kind == DK::vector ? Type::vector() : Type::quaternion();
      if (d.kind == DK::quaternion && t->type.is_scalar()) t = promote(t);
      if (!(t->type == want))
        error(Code::shape_mismatch, d.init->span,
              "'" + n.text + "' is declared a " + type_name(want) + " but its value is a " +
                  type_name(t->type));
      bind(n, Binding{Binding::Kind::value, t, nullptr, n.span}, true);
      return;
    }
    for (const auto& n : d.names) {
      try {
        check_new_name(n);
        switch (d.kind) {
          case DK::real:
            if (is_component_name(n.text))
              error(Code::duplicate_name, n.span,
                    "'" + n.text + "' is already a component of a declared vector or quaternion");
            bind(n,
                 {Binding::Kind::value, new_symbol(n, n.text, "", SymbolInfo::Group::none), nullptr,
                  n.span},
                 true);
            break;
          case DK::vector: {
            std::vector<TermPtr> c;
            for (int i = 1; i <= 3; ++i)
              c.push_back(
                  new_symbol(n, n.text + std::to_string(i), n.text, SymbolInfo::Group::vector));
            bind(n,
                 {Binding::Kind::value, Term::make(Op::vector_lit, Type::vector(), c), nullptr,
                  n.span, true},
                 true);
            bind_components(n, "vector", 1, c);
            break;
          }
          case DK::quaternion: {
            std::vector<TermPtr> c;
            for (int i = 0; i <= 3; ++i)
              c.push_back(
                  new_symbol(n, n.text + std::to_string(i), n.text, SymbolInfo::Group::quaternion));
            TermPtr v = Term::make(Op::vector_lit, Type::vector(), {c[1], c[2], c[3]});
            bind(n,
                 {Binding::Kind::value, Term::make(Op::pair, Type::quaternion(), {c[0], v}),
                  nullptr, n.span},
                 true);
            bind_components(n, "quaternion", 0, c);
            break;
          }
        }
      } catch (const TypeError&) {
      }
    }
  }

  void item_(const syntax::Let& l) {
    check_new_name(l.name);
    TermPtr t = elab(*l.value);
    bind(l.name, {Binding::Kind::value, t, nullptr, l.name.span});
  }

  void item_(const syntax::Def& d) {
    check_new_name(d.name);
    std::set<std::string> seen;
    for (const auto& p : d.params) {
      if (!seen.insert(p.text).second)
        error(Code::duplicate_name, p.span, "parameter '" + p.text + "' appears twice");
      if (find_builtin(p.text))
        error(Code::reserved_name, p.span,
              "'" + p.text + "' is a built-in function and cannot be a parameter");
    }
    bind(d.name, {Binding::Kind::def, nullptr, &d, d.name.span});
  }

  void item_(const syntax::Notation& n) {
    check_raw_tex_string(n.tex, n.tex_span, "notation");
    if (!env_.count(n.name.text) && !facts_.count(n.name.text) && !is_component_name(n.name.text))
      error(Code::unknown_name, n.name.span, "notation for unknown name '" + n.name.text + "'",
            {"declare the name before giving it a notation"});
    if (n.function.text.empty()) {
      prog_.notation[n.name.text] = n.tex;
      return;
    }
    // notation pure(p) "\mathbf{p}": the one-argument builtin applied to exactly that name
    const Builtin* b = find_builtin(n.function.text);
    if (!b || b->arity != 1)
      error(Code::invalid_notation, n.function.span,
            "a notation can be given to a one-argument built-in applied to a name, not to '" +
                n.function.text + "'",
            {"for example: notation pure(p) \"\\mathbf{p}\""});
    if (!env_.count(n.name.text) || env_.at(n.name.text).kind != Binding::Kind::value)
      error(Code::unknown_name, n.name.span, "notation for unknown name '" + n.name.text + "'",
            {"declare the name before giving it a notation"});
    prog_.notation[n.function.text + "(" + n.name.text + ")"] = n.tex;
  }

  // Raw TeX is pasted into generated documents: only the allowlisted math, unless trusted (E213).
  void check_raw_tex_string(const std::string& value, syntax::Span token, const char* what) {
    if (!validate_raw_tex(value, {src_, token}, std::string(what) + " string", tex_trust_, sink_))
      throw TypeError{};
  }

  void check_new_output(const syntax::Name& n) {
    check_new_fact(n);
    if (auto it = outputs_.find(n.text); it != outputs_.end())
      error(Code::duplicate_name, n.span,
            "a block, emit or table named '" + n.text + "' already exists",
            {"first defined at " + diag::position(src_, it->second)});
    outputs_.emplace(n.text, n.span);
  }

  void item_(const syntax::Emit& e) {
    CheckedEmit ce;
    ce.ast = &e;
    try {
      check_new_output(e.name);
      check_raw_tex_string(e.title, e.title_span, "emit title");
      ce.term = elab(*e.value);
    } catch (const TypeError&) {
      ce.term = nullptr;
    }
    ce.notation = prog_.notation;
    prog_.emits.push_back(std::move(ce));
  }

  void item_(const syntax::Table& t) {
    CheckedTable ct;
    ct.ast = &t;
    ct.notation = prog_.notation;
    check_title(t.title_parts);
    try {
      check_new_output(t.name);
    } catch (const TypeError&) {
    }
    for (const auto& r : t.rows) {
      std::size_t i = 0;
      while (i < prog_.blocks.size() && prog_.blocks[i].ast->name.text != r.text) ++i;
      if (i < prog_.blocks.size()) {
        ct.rows.push_back(i);
        continue;
      }
      std::vector<std::string> notes;
      if (facts_.count(r.text))
        notes.push_back("'" + r.text + "' is an assumption; a table lists claims and derivations");
      else
        notes = suggest_block(r.text);
      sink_.error(Code::unknown_citation, r.span,
                  "'" + r.text + "' is not a claim or derivation defined before the table", notes);
    }
    prog_.tables.push_back(std::move(ct));
  }

  std::vector<std::string> suggest_block(const std::string& name) {
    for (const auto& b : prog_.blocks)
      if (edit_distance(b.ast->name.text, name) <= 2)
        return {"did you mean '" + b.ast->name.text + "'?"};
    return {"a table lists claims and derivations defined above it"};
  }

  void item_(const syntax::Assume& a) {
    check_new_fact(a.name);
    prog_.assumptions.push_back(assumption(a));
    facts_.emplace(a.name.text, a.name.span);  // file-level facts are cited by name
  }

  // The math of a title names things of the file: unknown names and type errors are reported
  // as in a step (nothing is proved about it).
  void check_title(const syntax::Title& title) {
    for (const auto& part : title)
      for (const auto& e : part.math) {
        try {
          elab(*e);
        } catch (const TypeError&) {
        }
      }
  }

  // The block's own assumptions, typed into cb (a duplicate name is E202), by name.
  std::map<std::string, Assumption> block_assumptions(const syntax::Block& b, CheckedBlock& cb) {
    std::map<std::string, Assumption> local;
    for (const auto& a : b.assumes) {
      try {
        if (local.count(a.name.text) || facts_.count(a.name.text))
          error(Code::duplicate_name, a.name.span,
                "assumption '" + a.name.text + "' is already defined");
        cb.assumptions.push_back(assumption(a));
        local.emplace(a.name.text, cb.assumptions.back());
      } catch (const TypeError&) {
      }
    }
    return local;
  }

  // The typed term of the i-th expression of a chain and the claims it cites, its citations
  // checked; null after a type error (reported).
  TermPtr chain_term(const syntax::Block& b, std::size_t i,
                     const std::map<std::string, Assumption>& local,
                     std::vector<CheckedInstance>& instances) {
    const syntax::Step& s = b.steps[i];
    try {
      TermPtr t = elab(*s.expr);
      instances = cited_instances(s, b);
      for (const auto& c : s.by)
        if (!facts_.count(c.text) && !local.count(c.text))
          error(Code::unknown_citation, c.span, "'" + c.text + "' is not an assumption or claim",
                suggest_fact(c.text));
      return t;
    } catch (const TypeError&) {
      return nullptr;
    }
  }

  void item_(const syntax::Block& b) {
    check_new_output(b.name);
    check_title(b.title_parts);
    CheckedBlock cb;
    cb.ast = &b;
    cb.notation = prog_.notation;
    const std::size_t errors_before = sink_.error_count();
    const std::map<std::string, Assumption> local = block_assumptions(b, cb);
    std::vector<TermPtr> terms;
    std::vector<std::vector<CheckedInstance>> instances(b.steps.size());
    for (std::size_t i = 0; i < b.steps.size(); ++i)
      terms.push_back(chain_term(b, i, local, instances[i]));
    std::size_t chain_starts = 0;  // the first expressions of the later equations of a conjunction
    for (std::size_t i = 1; i < b.steps.size(); ++i) {
      if (b.steps[i].starts_chain) {
        ++chain_starts;
        continue;
      }
      if (!terms[i - 1] || !terms[i]) continue;
      auto [l, r] = unify_sides(terms[i - 1], terms[i]);
      if (!(l->type == r->type)) {
        sink_.error(Code::shape_mismatch, b.steps[i].span,
                    "the two sides have different shapes: " + type_name(terms[i - 1]->type) +
                        " and " + type_name(terms[i]->type),
                    {"the side before '=' is at " + diag::position(src_, b.steps[i - 1].span)});
        continue;
      }
      if (b.steps[i].relation != syntax::Relation::Kind::eq && !l->type.is_scalar()) {
        sink_.error(Code::shape_mismatch, b.steps[i].equals,
                    "an inequality compares scalars, not a " + type_name(l->type),
                    {"compare norms or components: norm(x) <= 1, x[1] >= 0"});
        continue;
      }
      cb.steps.push_back({l,
                          r,
                          &b.steps[i - 1],
                          &b.steps[i],
                          syntax::step_number(b, i),
                          b.steps[i].relation,
                          {},
                          std::move(instances[i])});
      try {
        cb.steps.back().cases = case_split(b.steps[i]);
      } catch (const TypeError&) {
        cb.steps.pop_back();
      }
    }
    if (b.kind == syntax::Block::Kind::claim) cb.generics = generics_of(terms);
    cb.well_typed = !b.has_errors && sink_.error_count() == errors_before &&
                    cb.steps.size() + 1 + chain_starts == b.steps.size();
    facts_.emplace(b.name.text, b.name.span);
    prog_.blocks.push_back(std::move(cb));
  }

  // ---------------- instances (issue 15) ----------------
  // The term of a name declared `real x`, `vector x` or `quaternion x` without a value: made of
  // fresh symbols, so a claim about it holds for every value and may be instantiated.
  TermPtr generic_term(const std::string& name) const {
    const auto it = env_.find(name);
    if (it == env_.end() || it->second.kind != Binding::Kind::value ||
        !it->second.component_of.empty())
      return nullptr;
    const TermPtr& t = it->second.term;
    std::vector<TermPtr> leaves;
    if (t->op == Op::symbol)
      leaves = {t};
    else if (t->op == Op::vector_lit)
      leaves = t->args;
    else if (t->op == Op::pair && t->args[1]->op == Op::vector_lit)
      leaves = {t->args[0], t->args[1]->args[0], t->args[1]->args[1], t->args[1]->args[2]};
    for (const auto& l : leaves) {
      const SymbolInfo* info =
          l->op == Op::symbol ? prog_.symbol_info(GiNaC::ex_to<GiNaC::symbol>(l->atom)) : nullptr;
      if (!info ||
          (t->op == Op::symbol ? info->name != name || !info->group.empty() : info->group != name))
        return nullptr;
    }
    return leaves.empty() ? nullptr : t;
  }

  // The generic names the claim's steps use, in the order the file declared them.
  std::vector<std::pair<std::string, TermPtr>> generics_of(
      const std::vector<TermPtr>& terms) const {
    std::vector<GiNaC::symbol> used;
    for (const auto& t : terms)
      if (t)
        for (const auto& x : core::symbols_of(*t)) used.push_back(x);
    std::vector<std::pair<std::string, TermPtr>> out;
    for (const auto& nv : prog_.names) {
      const TermPtr g = nv.declared ? generic_term(nv.name) : nullptr;
      if (!g ||
          std::any_of(out.begin(), out.end(), [&](const auto& o) { return o.first == nv.name; }))
        continue;
      const auto mine = core::symbols_of(*g);
      if (std::any_of(mine.begin(), mine.end(), [&](const GiNaC::symbol& x) {
            return std::any_of(used.begin(), used.end(),
                               [&](const GiNaC::symbol& u) { return u.is_equal(x); });
          }))
        out.emplace_back(nv.name, g);
    }
    return out;
  }

  // The claims a step cites, with the replacements of `by NAME[x := EXPR, ...]` typed (E220).
  std::vector<CheckedInstance> cited_instances(const syntax::Step& s, const syntax::Block& self) {
    std::vector<CheckedInstance> out;
    for (std::size_t k = 0; k < s.by.size(); ++k) {
      const syntax::Name& c = s.by[k];
      const syntax::Instance* inst = nullptr;
      for (const auto& i : s.instances)
        if (i.citation == k) inst = &i;
      if (inst && c.text == self.name.text)
        error(Code::bad_instance, c.span,
              "'" + c.text + "' cites itself: a claim can only cite claims proved before it",
              {"cycles are not allowed; cite a claim defined above this one"});
      std::size_t block = 0;
      while (block < prog_.blocks.size() && prog_.blocks[block].ast->name.text != c.text) ++block;
      if (block == prog_.blocks.size() ||
          prog_.blocks[block].ast->kind != syntax::Block::Kind::claim) {
        if (inst)
          error(Code::bad_instance, c.span,
                "'" + c.text + "' is not a claim defined before this step",
                {"only a claim can be cited as an instance NAME[x := EXPR, ...]"});
        continue;
      }
      CheckedInstance ci{block, {}, c.text, {}, &c, inst};
      if (inst) {
        ci.replacements = replacements(*inst, prog_.blocks[block]);
        ci.text += one_line(src_.slice(inst->span));
        ci.expected = expected_equations(*inst, prog_.blocks[block]);
      }
      out.push_back(std::move(ci));
    }
    return out;
  }

  // The claim's equations with each replaced name replaced by its expression, printed with the
  // parentheses the grammar needs (syntax/print.h): the instance a message shows.
  std::vector<std::string> expected_equations(const syntax::Instance& inst,
                                              const CheckedBlock& claim) const {
    std::map<std::string, syntax::ExprPtr> by;
    for (const auto& r : inst.replacements) by[r.symbol.text] = r.expr;
    std::vector<std::string> out;
    for (const auto& st : claim.steps)
      out.push_back(syntax::print_expr(*substituted(st.from->expr, by)) + " = " +
                    syntax::print_expr(*substituted(st.to->expr, by)));
    return out;
  }

  // e with every name that `by` maps replaced by its expression (a new tree; e is the claim's)
  static syntax::ExprPtr substituted(const syntax::ExprPtr& e,
                                     const std::map<std::string, syntax::ExprPtr>& by) {
    if (e->kind == K::name)
      if (const auto it = by.find(e->text); it != by.end()) return it->second;
    if (e->args.empty()) return e;
    std::vector<syntax::ExprPtr> args;
    for (const auto& a : e->args) args.push_back(substituted(a, by));
    return syntax::Expr::make(e->kind, e->span, std::move(args), e->text);
  }

  // the source text on one line, without the author's \\ line breaks
  static std::string one_line(std::string_view text) {
    std::string out;
    for (char c : text) {
      const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
      if (c == '\\' || (space && (out.empty() || out.back() == ' '))) continue;
      out += space ? ' ' : c;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
  }

  std::vector<CheckedInstance::Replacement> replacements(const syntax::Instance& inst,
                                                         const CheckedBlock& claim) {
    std::vector<CheckedInstance::Replacement> out;
    const std::string of = "claim '" + claim.ast->name.text + "'";
    for (const auto& r : inst.replacements) {
      const auto g = std::find_if(claim.generics.begin(), claim.generics.end(),
                                  [&](const auto& x) { return x.first == r.symbol.text; });
      if (g == claim.generics.end()) {
        std::string names;
        for (const auto& x : claim.generics) names += (names.empty() ? "" : ", ") + x.first;
        error(Code::bad_instance, r.symbol.span,
              "'" + r.symbol.text + "' is not a generic symbol of " + of,
              {names.empty() ? of + " has no generic symbols (declared real, vector or quaternion "
                                    "without a value)"
                             : "its generic symbols: " + names});
      }
      if (std::any_of(out.begin(), out.end(),
                      [&](const auto& o) { return o.name == r.symbol.text; }))
        error(Code::bad_instance, r.symbol.span, "'" + r.symbol.text + "' is replaced twice");
      TermPtr t = elab(*r.expr);
      if (g->second->type.is_quaternion() && t->type.is_scalar()) t = promote(t);
      if (!(t->type == g->second->type))
        error(Code::bad_instance, r.expr->span,
              "'" + r.symbol.text + "' is a " + type_name(g->second->type) +
                  " but its replacement is a " + type_name(t->type));
      out.push_back({r.symbol.text, g->second, t});
    }
    return out;
  }

  // expand NAME: the expander writes the steps, which are then checked as the derivation NAME,
  // in place (sema/expansion.h). A block that cannot be expanded stays, not checked.
  void item_(const syntax::Expand& x) {
    auto generated = std::make_shared<syntax::Block>();
    generated->kind = syntax::Block::Kind::derivation;
    generated->name = x.name;
    generated->title = x.title;
    generated->title_parts = x.title_parts;
    generated->span = x.span;
    if (auto steps = x.has_errors || !x.expr ? std::nullopt : expansion(x))
      generated->steps = std::move(*steps);
    generated->has_errors = generated->steps.empty();
    item_(*generated);  // throws before adding the block if its name is taken
    prog_.blocks.back().expansion = &x;
    prog_.blocks.back().generated = std::move(generated);
  }

  // The expander's steps for the block, or nothing (the error reported).
  std::optional<std::vector<syntax::Step>> expansion(const syntax::Expand& x) {
    TermPtr term;
    try {
      term = elab(*x.expr);
    } catch (const TypeError&) {
      return std::nullopt;
    }
    if (!expander_) {
      sink_.error(Code::cannot_expand, x.name.span,
                  "expand blocks are written by derivcheck check and latex, not here");
      return std::nullopt;
    }
    Expansion got = expander_->expand({x, *term, prog_});
    if (!got.error.empty() || got.steps.empty()) {
      sink_.error(Code::cannot_expand, x.expr->span, got.error, got.notes);
      return std::nullopt;
    }
    return std::move(got.steps);
  }

  Assumption assumption(const syntax::Assume& a) {
    using RK = syntax::Relation::Kind;
    TermPtr l = elab(*a.relation.lhs), r = elab(*a.relation.rhs);
    std::tie(l, r) = unify_sides(l, r);
    if (!(l->type == r->type))
      error(Code::shape_mismatch, a.relation.span,
            "the two sides have different shapes: " + type_name(l->type) + " and " +
                type_name(r->type));
    if (a.relation.kind != RK::eq && a.relation.kind != RK::ne && !l->type.is_scalar())
      error(Code::shape_mismatch, a.relation.span,
            "an inequality compares scalars, not a " + type_name(l->type));
    return {a.name.text, a.relation.kind, l, r, &a};
  }

  // `by cases e >= 0`: the case as an assumption, named for what it is (a file's names have no
  // spaces, so it never meets one of them)
  std::optional<Assumption> case_split(const syntax::Step& s) {
    if (!s.cases) return std::nullopt;
    TermPtr l = elab(*s.cases->lhs), r = elab(*s.cases->rhs);
    std::tie(l, r) = unify_sides(l, r);
    if (!l->type.is_scalar() || !r->type.is_scalar()) {
      error(
          Code::shape_mismatch, s.cases->span,
          "a case split compares scalars, not a " + type_name((l->type.is_scalar() ? r : l)->type));
      return std::nullopt;
    }
    return Assumption{"case 1", s.cases->kind, l, r, nullptr};
  }

  // Equations compare equal shapes; a scalar meets a quaternion as (s, 0), and the literal 0
  // stands for the zero of any shape.
  std::pair<TermPtr, TermPtr> unify_sides(TermPtr l, TermPtr r) {
    if (l->type.is_quaternion() && r->type.is_scalar()) r = promote(r);
    if (r->type.is_quaternion() && l->type.is_scalar()) l = promote(l);
    if (is_zero_literal(*l) && !r->type.is_scalar()) l = zero_like(r);
    if (is_zero_literal(*r) && !l->type.is_scalar()) r = zero_like(l);
    return {l, r};
  }

  static bool is_zero_literal(const Term& t) { return t.op == Op::number && t.atom.is_zero(); }
  TermPtr zero_like(const TermPtr& t) { return Term::make(Op::scale, t->type, {number(0), t}); }

  // ---------------- names ----------------
  void check_new_name(const syntax::Name& n) {
    if (find_builtin(n.text))
      error(Code::reserved_name, n.span, "'" + n.text + "' is a built-in and cannot be redefined");
    if (auto it = env_.find(n.text); it != env_.end()) {
      if (!it->second.component_of.empty())
        error(
            Code::duplicate_name, n.span,
            "'" + n.text + "' already exists: it is a component of the " + it->second.component_of,
            {"declared at " + diag::position(src_, it->second.declared) + "; use '" + n.text +
             "' as it is, or choose another name"});
      error(Code::duplicate_name, n.span, "'" + n.text + "' is already declared",
            {"first declared at " + diag::position(src_, it->second.declared)});
    }
  }

  void check_new_fact(const syntax::Name& n) {
    if (auto it = facts_.find(n.text); it != facts_.end())
      error(Code::duplicate_name, n.span,
            "a block or assumption named '" + n.text + "' already exists",
            {"first defined at " + diag::position(src_, it->second)});
  }

  bool is_component_name(const std::string& s) const {
    return std::any_of(prog_.symbols.begin(), prog_.symbols.end(),
                       [&](const SymbolInfo& i) { return i.name == s; });
  }

  void bind(const syntax::Name& n, Binding b, bool declared = false) {
    if (b.kind == Binding::Kind::value) prog_.names.push_back({n.text, b.term, declared});
    env_[n.text] = std::move(b);
  }

  // `vector p` makes p1, p2, p3 and `quaternion g` g0 ... g3 names of their components, as
  // docs/language.md says: usable in expressions, and taken (declaring one again is E202). Not
  // in prog_.names, which lists what the file declared (LaTeX prints components as symbols).
  void bind_components(const syntax::Name& n, const std::string& kind, int first,
                       const std::vector<TermPtr>& c) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::string name = n.text + std::to_string(first + int(i));
      if (env_.count(name)) continue;  // new_symbol has reported the clash
      Binding b{Binding::Kind::value, c[i], nullptr, n.span};
      b.component_of = kind + " '" + n.text + "'";
      env_[name] = std::move(b);
    }
  }

  TermPtr new_symbol(const syntax::Name& at, const std::string& name, const std::string& group,
                     SymbolInfo::Group kind) {
    if (is_component_name(name))
      error(Code::duplicate_name, at.span,
            "'" + at.text + "' would create the symbol '" + name + "', which is already declared");
    // TeX: q1 -> q_{1}; lam -> \lambda is left to `notation`
    std::string tex = name;
    if (!group.empty()) tex = group + "_{" + name.substr(group.size()) + "}";
    // a plain (complex) symbol: GiNaC's realsymbol is lost when copied as a symbol, which
    // derivcheck does everywhere; the core treats conjugate(e) as e instead (abstraction.cpp)
    GiNaC::symbol s(name, tex);
    prog_.symbols.push_back({name, s, group, kind});
    return Term::make(Op::symbol, Type::scalar(), {}, s);
  }

  std::vector<std::string> suggest(const std::string& name) {
    if (std::string hint = diag::unknown_name_hint(name); !hint.empty()) return {hint};
    std::string best;
    std::size_t best_d = 3;
    auto consider = [&](std::string_view cand) {
      const std::size_t d = edit_distance(name, cand);
      if (d < best_d && d < std::max<std::size_t>(2, name.size() / 2 + 1))
        best_d = d, best = std::string(cand);
    };
    for (const auto& [n, b] : env_) consider(n);
    for (const auto& b : builtins()) consider(b.name);
    if (best.empty()) return {};
    return {"did you mean '" + best + "'?"};
  }

  std::vector<std::string> suggest_fact(const std::string& name) {
    for (const auto& [n, s] : facts_)
      if (edit_distance(n, name) <= 2) return {"did you mean '" + n + "'?"};
    return {"assumptions and claims must be defined before they are cited"};
  }

  // ---------------- expressions ----------------
  [[noreturn]] void error(Code c, syntax::Span s, std::string msg,
                          std::vector<std::string> notes = {}) {
    sink_.error(c, s, std::move(msg), std::move(notes));
    throw TypeError{};
  }

  static TermPtr number(const GiNaC::numeric& n) {
    return Term::make(Op::number, Type::scalar(), {}, n);
  }
  static TermPtr promote(const TermPtr& s) {
    return Term::make(Op::promote, Type::quaternion(), {s});
  }

  // a / b: a divided by a scalar (a constant divisor is folded; 0 is an error)
  TermPtr quotient(const Expr& e) {
    TermPtr a = elab(*e.args[0]), b = elab(*e.args[1]);
    if (!b->type.is_scalar())
      error(
          Code::division_by_non_scalar, e.args[1]->span, "cannot divide by a " + type_name(b->type),
          {"'/' divides by scalars only; for a quaternion use *inv(q), for a matrix its inverse"});
    if (b->op == Op::number && b->atom.is_zero())
      error(Code::division_by_zero, e.args[1]->span, "division by zero");
    if (a->op == Op::number && b->op == Op::number)
      return number(GiNaC::ex_to<GiNaC::numeric>(a->atom) / GiNaC::ex_to<GiNaC::numeric>(b->atom));
    return Term::make(Op::div, a->type, {a, b});
  }

  // x^T, of a vector or a matrix
  TermPtr transpose(const Expr& e) {
    TermPtr a = elab(*e.args[0]);
    if (!a->type.is_matrix())
      error(Code::shape_mismatch, e.span, "cannot transpose a " + type_name(a->type),
            {"^T applies to vectors and matrices"});
    return Term::make(Op::transpose, Type::matrix(a->type.cols, a->type.rows), {a});
  }

  // [a, b, c]: three scalar components
  TermPtr vector_literal(const Expr& e) {
    if (e.args.size() != 3)
      error(Code::shape_mismatch, e.span,
            "a vector has 3 components, found " + std::to_string(e.args.size()));
    std::vector<TermPtr> c;
    for (const auto& a : e.args) c.push_back(scalar_arg(*a, "a vector component"));
    return Term::make(Op::vector_lit, Type::vector(), c);
  }

  // [[...], [...], [...]]: three rows of three scalar entries
  TermPtr matrix_literal(const Expr& e) {
    if (e.args.size() != 3)
      error(Code::shape_mismatch, e.span,
            "a matrix here has 3 rows, found " + std::to_string(e.args.size()));
    std::vector<TermPtr> c;
    for (const auto& row : e.args) {
      if (row->kind != K::vector || row->args.size() != 3)
        error(Code::shape_mismatch, row->span, "each row of a matrix is written [a, b, c]");
      for (const auto& a : row->args) c.push_back(scalar_arg(*a, "a matrix entry"));
    }
    return Term::make(Op::matrix_lit, Type::matrix(3, 3), c);
  }

  // (s, v): a quaternion from a scalar and a vector (0 as the vector: the zero vector)
  TermPtr pair(const Expr& e) {
    TermPtr s = elab(*e.args[0]), v = elab(*e.args[1]);
    if (!s->type.is_scalar())
      error(Code::shape_mismatch, e.args[0]->span,
            "the first part of a quaternion (s, v) is a scalar, found a " + type_name(s->type));
    if (is_zero_literal(*v))
      v = Term::make(Op::vector_lit, Type::vector(), {number(0), number(0), number(0)});
    if (!v->type.is_vector())
      error(Code::shape_mismatch, e.args[1]->span,
            "the second part of a quaternion (s, v) is a vector, found a " + type_name(v->type));
    return Term::make(Op::pair, Type::quaternion(), {s, v});
  }

  // |x|: the norm of a vector or quaternion, the absolute value of a scalar
  TermPtr bars(const Expr& e) {
    TermPtr a = elab(*e.args[0]);
    if (a->type.is_matrix() && !a->type.is_vector())
      error(Code::shape_mismatch, e.span, "|...| of a " + type_name(a->type) + " is not defined",
            {"|x| is the norm of a vector or quaternion, or the absolute value of a scalar; use "
             "det() for a determinant"});
    return Term::make(Op::norm, Type::scalar(), {a});
  }

  TermPtr elab(const Expr& e) {
    switch (e.kind) {
      case K::number: return number(parse_number(e.text));
      case K::name: return name(e);
      case K::call: return call(e);
      case K::group: return elab(*e.args[0]);
      case K::neg: {
        TermPtr a = elab(*e.args[0]);
        if (a->op == Op::number) return number(-GiNaC::ex_to<GiNaC::numeric>(a->atom));
        return Term::make(Op::neg, a->type, {a});
      }
      case K::add:
      case K::sub: return additive(e);
      case K::mul: return product(e);
      case K::div: return quotient(e);
      case K::power: return power(e);
      case K::transpose: return transpose(e);
      case K::vector: return vector_literal(e);
      case K::matrix: return matrix_literal(e);
      case K::pair: return pair(e);
      case K::index: return index(e);
      case K::bars: return bars(e);
    }
    throw std::logic_error("elaborate: unknown expression kind");
  }

  TermPtr scalar_arg(const Expr& e, std::string_view what) {
    TermPtr t = elab(e);
    if (!t->type.is_scalar())
      error(Code::shape_mismatch, e.span,
            std::string(what) + " must be a scalar, found a " + type_name(t->type));
    return t;
  }

  TermPtr name(const Expr& e) {
    if (auto it = params_.find(e.text); it != params_.end() && !params_stack_.empty())
      return it->second;
    if (const Builtin* b = find_builtin(e.text)) {
      if (b->arity >= 0)
        error(Code::wrong_arity, e.span, "'" + e.text + "' is a function",
              {"call it: " + std::string(b->signature)});
      if (b->op == Op::identity) return Term::make(Op::identity, Type::matrix(3, 3));
      return Term::make(Op::pi, Type::scalar());
    }
    auto it = env_.find(e.text);
    if (it == env_.end()) {
      error(Code::unknown_name, e.span, "unknown name '" + e.text + "'", suggest(e.text));
    }
    if (it->second.kind == Binding::Kind::def)
      error(Code::not_a_function, e.span,
            "'" + e.text + "' is a definition and needs its arguments",
            {"call it: " + e.text + "(...)"});
    return it->second.term;
  }

  TermPtr additive(const Expr& e) {
    TermPtr a = elab(*e.args[0]), b = elab(*e.args[1]);
    if (a->type.is_quaternion() && b->type.is_scalar()) b = promote(b);
    if (b->type.is_quaternion() && a->type.is_scalar()) a = promote(a);
    const bool sub = e.kind == K::sub;
    if (!(a->type == b->type))
      error(Code::shape_mismatch, e.span,
            std::string("cannot ") + (sub ? "subtract a " : "add a ") + type_name(b->type) +
                (sub ? " from a " : " to a ") + type_name(a->type));
    if (a->op == Op::number && b->op == Op::number) {
      const auto x = GiNaC::ex_to<GiNaC::numeric>(a->atom),
                 y = GiNaC::ex_to<GiNaC::numeric>(b->atom);
      return number(sub ? x - y : x + y);
    }
    return Term::make(sub ? Op::sub : Op::add, a->type, {a, b});
  }

  TermPtr product(const Expr& e) {
    TermPtr a = elab(*e.args[0]), b = elab(*e.args[1]);
    const Type &ta = a->type, &tb = b->type;
    if (ta.is_scalar() && tb.is_scalar() && a->op == Op::number && b->op == Op::number)
      return number(GiNaC::ex_to<GiNaC::numeric>(a->atom) * GiNaC::ex_to<GiNaC::numeric>(b->atom));
    if (ta.is_scalar()) return Term::make(Op::scale, tb, {a, b});
    if (tb.is_scalar()) return Term::make(Op::scale, ta, {b, a});
    if (ta.is_quaternion() && tb.is_quaternion())
      return Term::make(Op::hamilton, Type::quaternion(), {a, b});
    if (ta.is_matrix() && tb.is_matrix()) {
      if (ta.cols == tb.rows) {
        const Type r =
            (ta.rows == 1 && tb.cols == 1) ? Type::scalar() : Type::matrix(ta.rows, tb.cols);
        return Term::make(Op::matmul, r, {a, b});
      }
      if (ta.is_vector() && tb.is_vector())
        error(Code::shape_mismatch, e.span, "cannot multiply a vector by a vector",
              {"use dot(x, y) for the scalar product, cross(x, y) for the vector product, x*y^T "
               "for the outer product, "
               "or pure(x)*pure(y) for the quaternion product"});
      error(Code::shape_mismatch, e.span,
            "cannot multiply a " + type_name(ta) + " by a " + type_name(tb),
            {"the number of columns on the left must equal the number of rows on the right"});
    }
    if (ta.is_quaternion() || tb.is_quaternion()) {
      const bool left_vec = ta.is_vector(), right_vec = tb.is_vector();
      error(Code::shape_mismatch, e.span,
            "cannot multiply a " + type_name(ta) + " by a " + type_name(tb),
            {(left_vec || right_vec)
                 ? "a vector takes part in a quaternion product as pure(x) = (0, x)"
                 : "quaternions multiply with quaternions and scalars"});
    }
    error(Code::shape_mismatch, e.span,
          "cannot multiply a " + type_name(ta) + " by a " + type_name(tb));
  }

  std::optional<long> integer_constant(const Expr& e) {
    if (e.kind == K::group) return integer_constant(*e.args[0]);
    if (e.kind == K::neg) {
      auto v = integer_constant(*e.args[0]);
      if (v) return -*v;
      return std::nullopt;
    }
    if (e.kind != K::number) return std::nullopt;
    const GiNaC::numeric n = parse_number(e.text);
    if (!n.is_integer()) return std::nullopt;
    if (abs(n) > GiNaC::numeric(1000000000)) return 1000000001L;  // the evaluator reports the limit
    return n.to_long();
  }

  TermPtr power(const Expr& e) {
    TermPtr base = elab(*e.args[0]);
    const auto n = integer_constant(*e.args[1]);
    if (!n)
      error(Code::non_integer_power, e.args[1]->span, "the exponent must be an integer constant",
            {"use sqrt() for square roots; x^(1/2) is not supported"});
    const Type& t = base->type;
    if (t.is_matrix() && !t.is_square()) {
      if (t.is_vector())
        error(Code::shape_mismatch, e.span, "cannot raise a vector to a power",
              {"use dot(x, x) or |x|^2 for the squared norm, or pure(x)^" + std::to_string(*n) +
               " for the quaternion power"});
      error(Code::shape_mismatch, e.span, "only square matrices have powers");
    }
    if (base->op == Op::number && base->atom.is_zero() && *n < 0)
      error(Code::division_by_zero, e.span, "division by zero");
    // M^-n = (M^-1)^n: the inverse once, its condition det M != 0 with it
    if (t.is_matrix() && *n < 0) {
      TermPtr inverse = Term::make(Op::matinv, t, {base});
      return *n == -1 ? inverse : Term::make(Op::power, t, {inverse}, 0, -*n);
    }
    return Term::make(Op::power, t, {base}, 0, *n);
  }

  // x[i] (1-based), M[i, j], q[0] for the scalar part and q[1..3] for the vector's: constant
  // indices only, checked against the shape here
  TermPtr index(const Expr& e) {
    TermPtr base = elab(*e.args[0]);
    const Type& t = base->type;
    std::vector<long> at;
    for (std::size_t i = 1; i < e.args.size(); ++i) {
      const auto n = integer_constant(*e.args[i]);
      if (!n)
        error(Code::non_constant_index, e.args[i]->span, "an index must be an integer constant",
              {"write the component as a number: x[1], M[2, 3], q[0]"});
      at.push_back(*n);
    }
    auto check = [&](std::size_t which, long lo, long hi, const std::string& what) {
      if (at[which] < lo || at[which] > hi)
        error(Code::index_out_of_range, e.args[which + 1]->span,
              "index " + std::to_string(at[which]) + " is out of range for " + what,
              {"the indices of " + what + " run from " + std::to_string(lo) + " to " +
               std::to_string(hi)});
    };
    if (t.is_scalar())
      error(Code::shape_mismatch, e.span, "cannot index a scalar",
            {"x[i] takes a component of a vector, q[i] of a quaternion"});
    long n = 0;
    if (t.is_quaternion() || (t.is_matrix() && (t.rows == 1 || t.cols == 1))) {
      if (at.size() != 1)
        error(
            Code::shape_mismatch, e.span,
            "a " + type_name(t) + " takes one index, found " + std::to_string(at.size()),
            {t.is_quaternion() ? "q[0] is the scalar part, q[1], q[2], q[3] the vector's components"
                               : "x[1], x[2], x[3] are the components of a vector"});
      if (t.is_quaternion())
        check(0, 0, 3, "a quaternion (0 is the scalar part)");
      else
        check(0, 1, long(t.size()), "a " + type_name(t));
      n = t.is_quaternion() ? at[0] : at[0] - 1;
    } else {
      if (at.size() != 2)
        error(Code::shape_mismatch, e.span,
              "a " + type_name(t) + " takes two indices, found " + std::to_string(at.size()),
              {"M[i, j] is the entry in row i, column j"});
      check(0, 1, long(t.rows), "the rows of a " + type_name(t));
      check(1, 1, long(t.cols), "the columns of a " + type_name(t));
      n = (at[0] - 1) * long(t.cols) + (at[1] - 1);
    }
    return Term::make(Op::entry, Type::scalar(), {base}, 0, n);
  }

  TermPtr call(const Expr& e) {
    if (const Builtin* b = find_builtin(e.text)) return builtin_call(e, *b);
    auto it = env_.find(e.text);
    if (it == env_.end())
      error(Code::unknown_name, e.span.to(e.span), "unknown function '" + e.text + "'",
            suggest(e.text));
    if (it->second.kind != Binding::Kind::def)
      error(Code::not_a_function, e.span,
            "'" + e.text + "' is a " + type_name(it->second.term->type) + ", not a function",
            {"write a product with '*': " + e.text + "*(...)"});
    const syntax::Def& d = *it->second.def;
    if (d.params.size() != e.args.size())
      error(Code::wrong_arity, e.span,
            "'" + e.text + "' takes " + std::to_string(d.params.size()) + " argument" +
                (d.params.size() == 1 ? "" : "s") + ", found " + std::to_string(e.args.size()),
            {"defined at " + diag::position(src_, d.span)});
    if (std::find(params_stack_.begin(), params_stack_.end(), &d) != params_stack_.end())
      error(Code::recursive_definition, e.span, "definition '" + e.text + "' refers to itself",
            {"definitions are expanded in place and cannot recurse"});
    std::map<std::string, TermPtr> args;
    for (std::size_t i = 0; i < d.params.size(); ++i) args[d.params[i].text] = elab(*e.args[i]);
    // the body sees its parameters and the file's names, not the caller's parameters
    auto saved = std::move(params_);
    params_ = std::move(args);
    params_stack_.push_back(&d);
    struct Restore {
      Elaborator& el;
      std::map<std::string, TermPtr> saved;
      ~Restore() {
        el.params_ = std::move(saved);
        el.params_stack_.pop_back();
      }
    } restore{*this, std::move(saved)};
    if (params_stack_.size() > 64)
      error(Code::recursive_definition, e.span, "definitions nested too deeply");
    return elab(*d.body);
  }

  TermPtr builtin_call(const Expr& e, const Builtin& b) {
    if (b.arity < 0) {
      if (!e.args.empty())
        error(Code::wrong_arity, e.span, "'" + std::string(b.name) + "' takes no arguments");
      return b.op == Op::identity ? Term::make(Op::identity, Type::matrix(3, 3))
                                  : Term::make(Op::pi, Type::scalar());
    }
    if (int(e.args.size()) != b.arity)
      error(Code::wrong_arity, e.span,
            "'" + std::string(b.name) + "' takes " + std::to_string(b.arity) + " argument" +
                (b.arity == 1 ? "" : "s") + ", found " + std::to_string(e.args.size()),
            {std::string(b.signature)});
    std::vector<TermPtr> a;
    for (const auto& x : e.args) a.push_back(elab(*x));
    auto need = [&](std::size_t i, bool ok, const char* what) {
      if (!ok)
        error(
            Code::shape_mismatch, e.args[i]->span,
            "'" + std::string(b.name) + "' expects " + what + ", found a " + type_name(a[i]->type),
            {std::string(b.signature)});
    };
    auto make = [&](Type t) { return Term::make(b.op, t, a); };
    switch (b.op) {
      case Op::dot:
        need(0, a[0]->type.is_vector(), "a vector");
        need(1, a[1]->type.is_vector(), "a vector");
        return make(Type::scalar());
      case Op::cross:
        need(0, a[0]->type.is_vector(), "a vector");
        need(1, a[1]->type.is_vector(), "a vector");
        return make(Type::vector());
      case Op::skew: need(0, a[0]->type.is_vector(), "a vector"); return make(Type::matrix(3, 3));
      case Op::normalize:
        need(0, a[0]->type.is_vector() || a[0]->type.is_quaternion(), "a vector or quaternion");
        return make(a[0]->type);
      case Op::pure: need(0, a[0]->type.is_vector(), "a vector"); return make(Type::quaternion());
      case Op::inv:
        if (a[0]->type.is_matrix()) {
          need(0, a[0]->type.is_square(), "a quaternion or a square matrix");
          return Term::make(Op::matinv, a[0]->type, a);
        }
        [[fallthrough]];
      case Op::conj:
      case Op::re:
      case Op::vec: {
        if (a[0]->type.is_scalar()) a[0] = promote(a[0]);
        need(0, a[0]->type.is_quaternion(), "a quaternion");
        const Type t = b.op == Op::re    ? Type::scalar()
                       : b.op == Op::vec ? Type::vector()
                                         : Type::quaternion();
        return make(t);
      }
      case Op::norm:
      case Op::norm2:
        need(0, a[0]->type.is_scalar() || a[0]->type.is_vector() || a[0]->type.is_quaternion(),
             "a vector, quaternion or scalar");
        return make(Type::scalar());
      case Op::det:
      case Op::trace:
        need(0, a[0]->type.is_square(), "a square matrix");
        return make(Type::scalar());
      case Op::sin:
      case Op::cos:
      case Op::tan:
      case Op::sqrt:
      case Op::abs: need(0, a[0]->type.is_scalar(), "a scalar"); return make(Type::scalar());
      case Op::pair: {  // quat(w, x, y, z)
        for (std::size_t i = 0; i < 4; ++i) need(i, a[i]->type.is_scalar(), "scalar components");
        TermPtr v = Term::make(Op::vector_lit, Type::vector(), {a[1], a[2], a[3]});
        return Term::make(Op::pair, Type::quaternion(), {a[0], v});
      }
      case Op::exp:
      case Op::log:
        need(0, a[0]->type.is_scalar() || a[0]->type.is_quaternion(), "a scalar or a quaternion");
        if (a[0]->type.is_quaternion())
          return Term::make(b.op == Op::exp ? Op::qexp : Op::qlog, Type::quaternion(), a);
        return make(Type::scalar());
      case Op::acos: need(0, a[0]->type.is_scalar(), "a scalar"); return make(Type::scalar());
      case Op::atan2:
        need(0, a[0]->type.is_scalar(), "a scalar");
        need(1, a[1]->type.is_scalar(), "a scalar");
        return make(Type::scalar());
      case Op::matrix_of: {
        need(0, a[0]->type.is_vector(), "a vector");
        const Expr& p = *e.args[1];
        auto it = env_.find(p.text);
        if (p.kind != K::name || it == env_.end() || !it->second.generic_vector)
          error(Code::shape_mismatch, p.span,
                "the second argument of matrix_of must be a declared vector such as 'vector p'",
                {"matrix_of(e, p) is the matrix M with e = M p"});
        return make(Type::matrix(3, 3));
      }
      default: break;
    }
    throw std::logic_error("elaborate: builtin without typing rule");
  }

  const syntax::SourceFile& src_;
  diag::Sink& sink_;
  TexTrust tex_trust_;
  const Expander* expander_ = nullptr;
  Program prog_;
  std::map<std::string, Binding> env_;
  std::map<std::string, syntax::Span> facts_;    // blocks and assumptions, for citations
  std::map<std::string, syntax::Span> outputs_;  // blocks, emits and tables: one fragment file each
  std::map<std::string, TermPtr> params_;
  std::vector<const syntax::Def*> params_stack_;
};

}  // namespace

Program elaborate(const syntax::File& file, const syntax::SourceFile& source, diag::Sink& sink,
                  TexTrust tex_trust, const Expander* expander) {
  return Elaborator(source, sink, tex_trust, expander).run(file);
}

core::TermPtr type_in(const Program& program, const syntax::Expr& e) {
  const syntax::SourceFile nowhere("<expand>", "");
  diag::Sink unreported;
  return Elaborator(nowhere, unreported, TexTrust::untrusted).typed_among(program, e);
}

}  // namespace dc::sema

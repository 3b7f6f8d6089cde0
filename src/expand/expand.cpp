#include "expand/expand.h"

#include <memory>

#include "diag/render.h"
#include "expand/matrix_form.h"
#include "syntax/print.h"
#include "expand/product_rule.h"
#include "expand/rules.h"
#include "expand/vector_algebra.h"
#include "syntax/parser.h"

namespace dc::expand {

namespace {

// One fixed strategy: unfold, one product per step from the right, then the vector algebra
// and, towards a target, the matrix form; then the claims and assumptions.
class Driver {
 public:
  Driver(const sema::Program& program, const ExpandOptions& options)
      : types_(program), facts_(program), algebra_(types_, options.target), matrices_(algebra_) {
    const std::string& p = options.target;
    if (!p.empty() && !types_.vector(*name_e(p)))
      throw ExpandError("the target '" + p + "' is not a declared vector");
  }

  std::string normal(const Expr& e) {
    if (types_.scalar(e)) return print_expr(*algebra_.print(combine(algebra_.scalar(e))));
    if (types_.vector(e)) return print_expr(*algebra_.print(combine(algebra_.vector(e))));
    throw ExpandError("'" + print_expr(e) + "' is neither a scalar nor a vector");
  }

  std::vector<Step> run(const Expr& e) {
    const auto start = std::make_shared<Expr>(e);
    record(start, "");
    std::vector<Pair> pairs = unfolded(start);
    while (pairs.size() > 1) multiply_right_pair(pairs);
    const ScalarSum s = algebra_.scalar(*pairs[0].first);
    const VectorSum v = algebra_.vector(*pairs[0].second);
    if (algebra_.target().empty())
      finish_vector(s, v);
    else
      finish_matrix(s, v);
    return std::move(steps_);
  }

 private:
  // the unfold step: every factor as a pair
  std::vector<Pair> unfolded(const ExprPtr& e) {
    const std::vector<ExprPtr> factors = quaternion_factors(e, types_);
    if (factors.size() < 2)
      throw ExpandError(
          "expand takes a product of two or more quaternions, such as q*pure(p)*conj(q)");
    if (!types_.of(*e))
      throw ExpandError("'" + print_expr(*e) + "' has errors; derivcheck check says which");
    std::vector<Pair> pairs;
    std::vector<std::string> said;
    for (const auto& f : factors) pairs.push_back(unfold(f, facts_, said));
    record(chain(pairs), rule::unfold + join(said, ", "));
    return pairs;
  }

  // one product per step, the right-most pair first, as on the slide; between products the
  // parts are kept small by vector algebra, in a step of its own when it changes something
  void multiply_right_pair(std::vector<Pair>& pairs) {
    const Pair b = pairs.back();
    pairs.pop_back();
    const Pair a = pairs.back();
    pairs.pop_back();
    pairs.push_back(product(a, b));
    const bool more = pairs.size() > 1;
    std::string what = rule::product;
    if (more) what += rule::on_the_right_pair;
    record(chain(pairs), what);
    if (!more) return;
    auto& [s, v] = pairs.back();
    ExprPtr s2 = algebra_.print(combine(algebra_.scalar(*s))),
            v2 = algebra_.print(combine(algebra_.vector(*v)));
    if (print_expr(*s2) == print_expr(*s) && print_expr(*v2) == print_expr(*v)) return;
    s = s2, v = v2;
    record(chain(pairs), rule::vector_algebra);
  }

  void finish_vector(const ScalarSum& s, const VectorSum& v) {
    const ScalarSum cs = combine(s);
    push(pair_e(algebra_.print(cs), algebra_.print(v)), rule::vector_algebra, {});
    const VectorSum cv = combine(v);
    push(pair_e(algebra_.print(cs), algebra_.print(cv)), rule::combine, {});
    std::vector<std::string> by;
    const ScalarSum s2 = facts_.units(cs, by);  // |x|^2 -> 1, s^2 + |w|^2 -> 1
    VectorSum v2 = cv;
    for (auto& t : v2) t.scalar = facts_.unit_vectors(t.scalar, by);
    v2 = combine(v2);
    if (!by.empty())
      push(pair_e(algebra_.print(s2), algebra_.print(v2)), facts_.unit_rules(by), by);
  }

  void finish_matrix(const ScalarSum& s, const VectorSum& v) {
    MatrixSum ms;
    for (const auto& t : v) ms.push_back(matrices_.of(t));
    const ScalarSum cs = combine(s);
    push(pair_e(algebra_.print(cs), matrices_.print(ms)), rule::matrix_form, {});
    ms = MatrixForm::collect(ms);
    push(pair_e(algebra_.print(cs), matrices_.print(ms)), rule::combine, {});
    // claims and assumptions as rewrites: x x^T = S_x^2 + |x|^2 I3, then |q| = 1
    std::vector<std::string> by, rules;
    MatrixSum out = MatrixForm::collect(outer_rewritten(ms, by, rules));
    std::vector<std::string> assumed;
    for (auto& t : out) t.coefficient = facts_.units(t.coefficient, assumed);
    if (!assumed.empty()) rules.push_back(facts_.unit_rules(assumed));
    out = MatrixForm::collect(out);
    std::vector<std::string> cites = assumed;
    for (const auto& b : by) cites.push_back(b);
    if (!rules.empty())
      push(pair_e(algebra_.print(cs), matrices_.print(out)), join(rules, "; "), cites);
  }

  // x x^T as S_x^2 + |x|^2 I3, citing the file's claim of it if there is one
  MatrixSum outer_rewritten(const MatrixSum& ms, std::vector<std::string>& by,
                            std::vector<std::string>& rules) {
    MatrixSum out;
    const std::string& claim = facts_.outer_claim();
    for (const auto& t : ms) {
      const MatrixMonomial& m = t.matrix;
      if (m.kind != MatrixMonomial::Kind::outer || !m.row->is_atom() || !m.col->is_atom() ||
          m.row->atom != m.col->atom) {
        out.push_back(t);
        continue;
      }
      if (!claim.empty()) add_once(by, claim);
      if (rules.empty())
        rules.push_back(std::string(rule::outer) + (claim.empty() ? "" : " (" + claim + ")"));
      out.push_back({t.coefficient,
                     {MatrixMonomial::Kind::skew2, m.col->atom, m.col->atom, nullptr, nullptr}});
      ScalarSum norm_part = t.coefficient;
      for (auto& x : norm_part) x = times(x, algebra_.dot(m.row, m.row)[0]);
      out.push_back({norm_part, {MatrixMonomial::Kind::identity, "", "", nullptr, nullptr}});
    }
    return out;
  }

  // a step of the quaternion level, which changes something every time
  void record(ExprPtr e, std::string rule) {
    Step s;
    s.expr = std::move(e);
    s.rule = std::move(rule);
    steps_.push_back(std::move(s));
  }

  // a step, unless the rule changed nothing
  void push(ExprPtr e, std::string rule, std::vector<std::string> by) {
    if (print_expr(*e) == print_expr(*steps_.back().expr)) return;
    record(std::move(e), std::move(rule));
    steps_.back().by = std::move(by);
  }

  Types types_;
  Facts facts_;
  VectorAlgebra algebra_;
  MatrixForm matrices_;
  std::vector<Step> steps_;
};

}  // namespace

std::vector<Step> expand_steps(const sema::Program& program, const syntax::Expr& e,
                               const ExpandOptions& options) {
  return Driver(program, options).run(e);
}

std::string normal_form(const sema::Program& program, const syntax::Expr& e,
                        const ExpandOptions& options) {
  return Driver(program, options).normal(e);
}

std::string format_block(const std::vector<Step>& steps, const std::string& name,
                         const std::string& title) {
  std::string out = "derivation " + name;
  if (!title.empty()) out += " \"" + title + "\"";
  out += ":\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::string line = (i == 0 ? "    " : "  = ") + print_expr(*steps[i].expr);
    for (std::size_t j = 0; j < steps[i].by.size(); ++j)
      line += (j ? ", " : " by ") + steps[i].by[j];
    if (!steps[i].rule.empty()) line += "  # " + steps[i].rule;
    out += line + "\n";
  }
  return out + "end\n";
}

syntax::ExprPtr parse_expression(const std::string& text) {
  if (text.find('\n') != std::string::npos || text.find('#') != std::string::npos)
    throw ExpandError("the expression must be one line without comments");
  const diag::SourceFile src("<expr>", "derivation expand_input:\n" + text + "\n= 0\nend\n");
  diag::Sink sink;
  syntax::File f = syntax::parse(src, sink);
  if (sink.has_errors() || f.items.size() != 1 ||
      !std::holds_alternative<syntax::Block>(f.items[0])) {
    std::string msg = "cannot parse the expression '" + text + "'";
    for (const auto& d : sink.all()) msg += "\n" + diag::render(d, src);
    throw ExpandError(msg);
  }
  return std::get<syntax::Block>(f.items[0]).steps[0].expr;
}

}  // namespace dc::expand

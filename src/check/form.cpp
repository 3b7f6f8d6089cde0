#include "check/form.h"

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/algebra.h"
#include "core/evaluate.h"

namespace dc::check {

namespace alg = core::alg;
using core::Value;

FormPtr Form::make_poly(const GiNaC::ex& e) {
  auto f = std::make_shared<Form>();
  f->kind = Kind::poly;
  f->leaf = e;
  std::ostringstream os;
  os << e;
  f->leaf_text = os.str();
  return f;
}

FormPtr Form::make_name(const std::string& n) {
  auto f = std::make_shared<Form>();
  f->kind = Kind::name;
  f->name = n;
  return f;
}

FormPtr Form::make(Kind k, std::vector<FormPtr> args) {
  auto f = std::make_shared<Form>();
  f->kind = k;
  f->args = std::move(args);
  return f;
}

namespace {

Value scalar_of(const Value& v) {
  if (!v.type.is_scalar())
    throw std::runtime_error("a form used a non-scalar where a scalar belongs");
  return v;
}

}  // namespace

Value evaluate_form(const Form& f, const sema::Program& program) {
  auto arg = [&](std::size_t i) { return evaluate_form(*f.args.at(i), program); };
  switch (f.kind) {
    case Form::Kind::poly: return Value::scalar(f.leaf);
    case Form::Kind::name: {
      const sema::NamedValue* nv = program.named_value(f.name);
      if (!nv || !nv->term)
        throw std::runtime_error("a form names '" + f.name + "', which the file does not bind");
      core::Domain d;
      return core::evaluate(*nv->term, d);
    }
    case Form::Kind::identity: return alg::identity(3);
    case Form::Kind::norm2: return Value::scalar(alg::norm2(arg(0)));
    case Form::Kind::dot: return Value::scalar(alg::dot(arg(0), arg(1)));
    case Form::Kind::cross: return alg::cross(arg(0), arg(1));
    case Form::Kind::skew: return alg::skew(arg(0));
    case Form::Kind::outer: {
      const Value a = arg(0);
      return alg::outer(a, a);
    }
    case Form::Kind::pure: return alg::pure(arg(0));
    case Form::Kind::pair: return alg::pair(scalar_of(arg(0)), arg(1));
    case Form::Kind::sum: {
      Value s = arg(0);
      for (std::size_t i = 1; i < f.args.size(); ++i) s = alg::add(s, arg(i));
      return s;
    }
    case Form::Kind::product: {
      Value p = arg(f.args.size() - 1);
      for (std::size_t i = f.args.size() - 1; i-- > 0;) p = alg::scale(scalar_of(arg(i)).s(), p);
      return p;
    }
    case Form::Kind::quotient: return Value::scalar(scalar_of(arg(0)).s() / scalar_of(arg(1)).s());
    case Form::Kind::vector:
      return Value::vector(scalar_of(arg(0)).s(), scalar_of(arg(1)).s(), scalar_of(arg(2)).s());
  }
  throw std::logic_error("evaluate_form: unknown kind");
}

bool form_equals(const Form& f, const Value& v, const sema::Program& program) {
  Value fv;
  try {
    fv = evaluate_form(f, program);
  } catch (const std::exception&) {
    return false;
  }
  if (!(fv.type == v.type) || fv.c.size() != v.c.size()) return false;
  for (std::size_t i = 0; i < v.c.size(); ++i)
    if (!GiNaC::normal(GiNaC::expand(fv.c[i] - v.c[i])).is_zero()) return false;
  return true;
}

GiNaC::numeric leading_coefficient(const Form& f) {
  if (f.kind == Form::Kind::poly && GiNaC::is_a<GiNaC::numeric>(f.leaf))
    return GiNaC::ex_to<GiNaC::numeric>(f.leaf);
  if (f.kind == Form::Kind::product && !f.args.empty()) return leading_coefficient(*f.args[0]);
  return 1;
}

FormPtr without_coefficient(const FormPtr& f) {
  if (f->kind == Form::Kind::poly && GiNaC::is_a<GiNaC::numeric>(f->leaf)) return nullptr;
  if (f->kind != Form::Kind::product || f->args.empty()) return f;
  const Form& first = *f->args[0];
  if (!(first.kind == Form::Kind::poly && GiNaC::is_a<GiNaC::numeric>(first.leaf))) return f;
  std::vector<FormPtr> rest(f->args.begin() + 1, f->args.end());
  if (rest.size() == 1) return rest[0];
  return Form::make(Form::Kind::product, rest);
}

}  // namespace dc::check

namespace dc::check {

namespace {

nlohmann::json to_json(const Form& f) {
  nlohmann::json j = {{"k", int(f.kind)}};
  if (!f.name.empty()) j["n"] = f.name;
  if (f.kind == Form::Kind::poly) j["t"] = f.leaf_text;
  if (!f.args.empty()) {
    j["a"] = nlohmann::json::array();
    for (const auto& a : f.args) j["a"].push_back(to_json(*a));
  }
  return j;
}

FormPtr from_json(const nlohmann::json& j) {
  auto f = std::make_shared<Form>();
  f->kind = Form::Kind(j.at("k").get<int>());
  if (j.contains("n")) f->name = j["n"].get<std::string>();
  if (j.contains("t")) f->leaf_text = j["t"].get<std::string>();
  if (j.contains("a"))
    for (const auto& a : j["a"]) f->args.push_back(from_json(a));
  return f;
}

}  // namespace

std::string serialize_form(const Form& f) { return to_json(f).dump(); }

FormPtr deserialize_form(const std::string& text) {
  if (text.empty()) return nullptr;
  return from_json(nlohmann::json::parse(text));
}

FormPtr resolve_leaves(const Form& f, const sema::Program& program) {
  auto out = std::make_shared<Form>(f);
  if (f.kind == Form::Kind::poly) {
    GiNaC::symtab table;
    for (const auto& s : program.symbols) table[s.name] = s.symbol;
    GiNaC::parser reader(table, true);
    out->leaf = reader(f.leaf_text);
  }
  for (auto& a : out->args) a = resolve_leaves(*a, program);
  return out;
}

std::string join_signed_terms(const std::vector<std::string>& terms) {
  std::string s;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string& t = terms[i];
    if (i == 0)
      s = t;
    else if (!t.empty() && t[0] == '-')
      s += " - " + t.substr(1);
    else
      s += " + " + t;
  }
  return s;
}

}  // namespace dc::check

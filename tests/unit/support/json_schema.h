#pragma once
// A validator for the subset of JSON Schema (draft 2020-12) that docs/report.schema.json uses:
// type, const, enum, required, properties, additionalProperties, items, anyOf and local $ref,
// plus the annotations $schema, $id, title, description and $defs. Debian has no C++ JSON
// Schema validator, and the tests must not depend on Python packages CI may lack.
//
// A keyword outside the subset is an error, not ignored: otherwise a schema could grow a
// constraint ("minimum", "pattern") that these tests silently never check.
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dc::test {

class SchemaValidator {
 public:
  explicit SchemaValidator(nlohmann::json schema) : root_(std::move(schema)) {}

  /// Every violation, as "JSON-pointer: what is wrong"; empty when the document is valid.
  /// Throws std::invalid_argument for a schema that uses keywords outside the subset.
  std::vector<std::string> errors(const nlohmann::json& doc) const {
    std::vector<std::string> out;
    check(root_, doc, "", out);
    return out;
  }

 private:
  nlohmann::json root_;

  static bool has_type(const nlohmann::json& v, const std::string& t) {
    if (t == "null") return v.is_null();
    if (t == "boolean") return v.is_boolean();
    if (t == "string") return v.is_string();
    if (t == "array") return v.is_array();
    if (t == "object") return v.is_object();
    if (t == "number") return v.is_number();
    if (t == "integer") {
      if (v.is_number_integer()) return true;
      if (!v.is_number_float()) return false;
      const double d = v.get<double>();
      return std::isfinite(d) && d == std::floor(d);
    }
    throw std::invalid_argument("unknown type '" + t + "' in schema");
  }

  const nlohmann::json& resolve(const std::string& ref) const {
    if (ref.empty() || ref[0] != '#')
      throw std::invalid_argument("only local $ref is supported: " + ref);
    return root_.at(nlohmann::json::json_pointer(ref.substr(1)));
  }

  void check(const nlohmann::json& schema, const nlohmann::json& v, const std::string& at,
             std::vector<std::string>& out) const {
    static const std::set<std::string> known = {
        "$schema", "$id",   "title", "description", "$defs",      "$ref",
        "type",    "const", "enum",  "required",    "properties", "additionalProperties",
        "items",   "anyOf"};
    if (schema.is_boolean()) {
      if (!schema.get<bool>()) out.push_back(at + ": not allowed");
      return;
    }
    if (!schema.is_object())
      throw std::invalid_argument("a schema must be an object or a boolean, at " + at);
    for (const auto& [key, _] : schema.items())
      if (!known.count(key))
        throw std::invalid_argument("schema keyword '" + key + "' is outside the validated subset");
    const std::string where = at.empty() ? "/" : at;

    if (auto r = schema.find("$ref"); r != schema.end())
      check(resolve(r->get<std::string>()), v, at, out);
    if (auto t = schema.find("type"); t != schema.end()) {
      bool ok = false;
      if (t->is_string()) {
        ok = has_type(v, t->get<std::string>());
      } else {
        for (const auto& one : *t) ok = ok || has_type(v, one.get<std::string>());
      }
      if (!ok) {
        out.push_back(where + ": " + v.type_name() + " is not of type " + t->dump());
        return;  // the other keywords would only repeat the mismatch
      }
    }
    if (auto c = schema.find("const"); c != schema.end() && v != *c)
      out.push_back(where + ": " + v.dump() + " is not " + c->dump());
    if (auto e = schema.find("enum"); e != schema.end()) {
      bool found = false;
      for (const auto& one : *e) found = found || v == one;
      if (!found) out.push_back(where + ": " + v.dump() + " is not one of " + e->dump());
    }
    if (auto any = schema.find("anyOf"); any != schema.end()) {
      bool ok = false;
      for (const auto& alt : *any) {
        std::vector<std::string> sub;
        check(alt, v, at, sub);
        ok = ok || sub.empty();
      }
      if (!ok) out.push_back(where + ": matches none of anyOf");
    }
    if (v.is_object()) {
      if (auto req = schema.find("required"); req != schema.end())
        for (const auto& name : *req)
          if (!v.contains(name.get<std::string>()))
            out.push_back(where + ": missing '" + name.get<std::string>() + "'");
      const auto props = schema.find("properties");
      const auto extra = schema.find("additionalProperties");
      for (const auto& [key, value] : v.items()) {
        const std::string path = at + "/" + key;
        if (props != schema.end() && props->contains(key)) {
          check((*props)[key], value, path, out);
        } else if (extra != schema.end()) {
          check(*extra, value, path, out);
        }
      }
    }
    if (v.is_array()) {
      if (auto items = schema.find("items"); items != schema.end())
        for (std::size_t i = 0; i < v.size(); ++i)
          check(*items, v[i], at + "/" + std::to_string(i), out);
    }
  }
};

}  // namespace dc::test

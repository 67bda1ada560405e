#include "level_schema.hpp"

#include "edi/engine/errors.hpp"
#include "json_source.hpp"

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>

namespace edi::engine {

extern const char* const kLevelSchemaText;  // generated from levels/level.schema.json

namespace {

using nlohmann::json;

const valijson::Schema& compiled_schema() {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(level_schema_document());
    parser.populateSchema(adapter, *s);
    return s;
  }();
  return *schema;
}

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

const json& resolve_ref(const json& node) {
  const json* n = &node;
  for (int guard = 0; guard < 16 && n->is_object() && n->contains("$ref"); ++guard) {
    const std::string ref = (*n)["$ref"].get<std::string>();  // "#/definitions/x"
    n = &level_schema_document().at(json::json_pointer(ref.substr(1)));
  }
  return *n;
}

bool type_matches(const json& schema, const json& value) {
  if (schema.contains("const")) return schema["const"] == value;
  if (schema.contains("enum")) return value.is_string() || value.is_number();
  if (!schema.contains("type")) return true;
  const std::string t = schema["type"].get<std::string>();
  return (t == "object" && value.is_object()) || (t == "array" && value.is_array()) ||
         (t == "string" && value.is_string()) || (t == "number" && value.is_number()) ||
         (t == "integer" && value.is_number_integer()) || (t == "boolean" && value.is_boolean());
}

// Picks the oneOf branch that fits the value's JSON type, if any.
const json& pick_branch(const json& schema, const json* value) {
  const json& s = resolve_ref(schema);
  if (!s.contains("oneOf") || value == nullptr) return s;
  for (const auto& b : s["oneOf"]) {
    const json& rb = resolve_ref(b);
    if (type_matches(rb, *value)) return rb;
  }
  return s;
}

// Walks the schema alongside the document down to `tokens`.
const json& schema_at(const json& doc, const std::vector<std::string>& tokens) {
  const json* s = &resolve_ref(level_schema_document());
  const json* v = &doc;
  for (const auto& tok : tokens) {
    s = &pick_branch(*s, v);
    const json* child_value = nullptr;
    if (v && v->is_object() && v->contains(tok))
      child_value = &(*v)[tok];
    else if (v && v->is_array()) {
      const auto idx = std::stoul(tok);
      if (idx < v->size()) child_value = &(*v)[idx];
    }
    if (s->contains("properties") && (*s)["properties"].contains(tok))
      s = &(*s)["properties"][tok];
    else if (s->contains("items"))
      s = &(*s)["items"];
    v = child_value;
    s = &resolve_ref(*s);
  }
  return pick_branch(*s, v);
}

std::string number_text(double x) {
  std::ostringstream ss;
  ss.precision(15);
  ss << x;
  return ss.str();
}

std::string describe_expected(const json& raw) {
  const json& s = resolve_ref(raw);
  if (s.contains("oneOf")) {
    std::string out;
    for (const auto& b : s["oneOf"]) out += (out.empty() ? "" : " or ") + describe_expected(b);
    return out;
  }
  if (s.contains("const")) return s["const"].dump();
  if (s.contains("enum")) {
    std::string out = "one of ";
    for (std::size_t i = 0; i < s["enum"].size(); ++i) out += (i ? ", " : "") + s["enum"][i].dump();
    return out;
  }
  const std::string type = s.value("type", "");
  if (type == "number" || type == "integer") {
    std::string out = type == "integer" ? "an integer" : "a number";
    if (s.contains("exclusiveMinimum"))
      out += " > " + number_text(s["exclusiveMinimum"]);
    else if (s.contains("minimum"))
      out += " >= " + number_text(s["minimum"]);
    if (s.contains("maximum"))
      out += (out.find('>') != std::string::npos ? " and <= " : " <= ") + number_text(s["maximum"]);
    return out;
  }
  if (type == "string") {
    if (s.contains("pattern")) return "a string matching " + s["pattern"].get<std::string>();
    return "a string";
  }
  if (type == "boolean") return "true or false";
  if (type == "object") return "an object";
  if (type == "array") {
    const auto lo = s.value("minItems", 0), hi = s.value("maxItems", -1);
    std::string out = "an array";
    if (lo == hi)
      out += " of " + std::to_string(lo) + " items";
    else if (hi >= 0)
      out += " of " + std::to_string(lo) + " to " + std::to_string(hi) + " items";
    else if (lo > 0)
      out += " of at least " + std::to_string(lo) + " items";
    if (s.contains("items")) out += " (each " + describe_expected(s["items"]) + ")";
    return out;
  }
  return "a valid value";
}

std::string found_text(const json* v) {
  if (v == nullptr) return "nothing";
  std::string d = v->dump();
  if (d.size() > 40) d = d.substr(0, 37) + "...";
  return d;
}

struct Located {
  std::vector<std::string> tokens;
  std::string message;
};

Located explain(const json& doc, const valijson::ValidationResults::Error& e) {
  // Context is "<root>", "[key]", "[3]", ...: turn it into pointer tokens.
  Located out;
  for (const auto& c : e.context)
    if (c.size() >= 2 && c.front() == '[' && c.back() == ']') out.tokens.push_back(c.substr(1, c.size() - 2));

  const auto& d = e.description;
  if (auto p = d.find("Missing required property '"); p != std::string::npos) {
    const auto key = d.substr(p + 27, d.find('\'', p + 27) - (p + 27));
    out.message = "missing required key '" + key + "'";
    return out;
  }
  if (auto p = d.find("additionalProperties' constraints: '"); p != std::string::npos) {
    const auto start = p + 36;
    const auto key = d.substr(start, d.rfind('\'') - start);
    const json& s = schema_at(doc, out.tokens);
    std::vector<std::string> known;
    if (s.contains("properties"))
      for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it) known.push_back(it.key());
    out.tokens.push_back(key);
    std::string best;
    std::size_t best_d = 1000;
    for (const auto& k : known)
      if (auto dist = edit_distance(key, k); dist < best_d) {
        best_d = dist;
        best = k;
      }
    out.message = "unknown key '" + key + "'";
    if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3)) {
      out.message += "; did you mean '" + best + "'?";
    } else {
      out.message += "; expected one of";
      for (std::size_t i = 0; i < known.size(); ++i) out.message += (i ? ", '" : " '") + known[i] + "'";
    }
    return out;
  }
  const json* value = &doc;
  for (const auto& t : out.tokens) {
    if (value->is_object())
      value = &(*value)[t];
    else if (value->is_array())
      value = &(*value)[std::stoul(t)];
  }
  out.message = "found " + found_text(value) + ", expected " + describe_expected(schema_at(doc, out.tokens));
  return out;
}

}  // namespace

const nlohmann::json& level_schema_document() {
  static const json doc = json::parse(kLevelSchemaText);
  return doc;
}

void validate_level_schema(const json& doc, const std::string& file) {
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(doc);
  if (validator.validate(compiled_schema(), target, &results)) return;

  // The deepest error is the most specific; wrappers ("failed to validate item #2") and
  // oneOf summaries sit above it. At equal depth, prefer the first reported.
  std::optional<Located> best;
  valijson::ValidationResults::Error e;
  while (results.popError(e)) {
    Located l = explain(doc, e);
    const bool wrapper = e.description.rfind("Failed to validate", 0) == 0;
    if (wrapper && best) continue;
    if (!best || l.tokens.size() > best->tokens.size()) best = std::move(l);
  }
  throw InputError(file, json_pointer(best->tokens), best->message);
}

}  // namespace edi::engine

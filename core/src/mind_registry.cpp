#include "edi/core/mind_registry.hpp"

#include <mutex>

namespace edi {
namespace {

struct Scheme {
  std::string name, summary;
  std::function<MindFactory(const std::string&)> resolve;
};

struct Registry {
  std::vector<MindType> types;
  std::vector<Scheme> schemes;
  std::mutex mutex;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

const std::vector<MindType>& mind_types() { return registry().types; }

void add_mind_type(MindType type) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  for (auto& t : r.types)
    if (t.name == type.name) {
      t = std::move(type);
      return;
    }
  r.types.push_back(std::move(type));
}

void add_mind_scheme(const std::string& scheme, const std::string& summary,
                     std::function<MindFactory(const std::string& arg)> resolve) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  for (auto& s : r.schemes)
    if (s.name == scheme) {
      s = {scheme, summary, std::move(resolve)};
      return;
    }
  r.schemes.push_back({scheme, summary, std::move(resolve)});
}

std::string mind_names_expected() {
  auto& r = registry();
  std::vector<std::string> names;
  for (const auto& t : r.types) names.push_back(t.name);
  for (const auto& s : r.schemes) names.push_back(s.name + ":ARG");
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

const MindType& default_mind_type() {
  const auto& types = registry().types;
  if (types.empty()) throw UnknownMind("found no mind registered; expected a program linked with a mind library");
  return types.front();
}

MindType resolve_mind_type(const std::string& name) {
  auto& r = registry();
  for (const auto& t : r.types)
    if (t.name == name) return t;
  if (const auto colon = name.find(':'); colon != std::string::npos)
    for (const auto& s : r.schemes)
      if (name.compare(0, colon, s.name) == 0 && colon == s.name.size())
        return {name, s.summary, s.resolve(name.substr(colon + 1))};
  throw UnknownMind("found '" + name + "', expected " + mind_names_expected());
}

MindFactory resolve_mind(const std::string& name) { return resolve_mind_type(name).build; }

}  // namespace edi

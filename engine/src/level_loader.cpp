#include "edi/engine/level_loader.hpp"

#include "json_source.hpp"
#include "level_parse.hpp"
#include "level_schema.hpp"
#include "level_semantics.hpp"

#include "edi/engine/errors.hpp"
#include "edi/engine/prior_map.hpp"

namespace edi::engine {

LoadedLevel load_level_text(const std::string& text, const std::string& file) {
  const nlohmann::json doc = parse_json_text(text, file);
  validate_level_schema(doc, file);
  LoadedLevel out{parse_level(doc, file), {}};
  for (auto& w : check_level_semantics(out.level)) out.warnings.push_back(file + ": " + w);
  return out;
}

LoadedLevel load_level(const std::string& path) { return load_level_text(read_text_file(path), path); }

void check_for_mind(const LoadedLevel& loaded, const MindType& type) {
  if (!type.check) return;
  const Level& level = loaded.level;
  try {
    type.check(build_mind_setup(level, level.seed));
  } catch (const MindCheckError& e) {
    if (e.kind() == MindCheckError::Kind::bad_file)
      throw InputError(e.file(), "line " + std::to_string(e.line()) + ", column " + std::to_string(e.column()),
                       e.what());
    if (loaded.warnings.empty())
      throw InputError(level.file, level.task.spec.kind == TaskSpec::Kind::go_to ? "/task/place" : "/task", e.what());
  }
}

bool is_json_schema_file(const std::string& path) {
  try {
    const auto doc = nlohmann::json::parse(read_text_file(path), nullptr, false);
    return doc.is_object() && doc.contains("$schema") && !doc.contains("format");
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace edi::engine

#include "support/test_world.hpp"

#include "edi/engine/level_loader.hpp"

#include <cmath>

namespace edi::test {

std::string source_path(const std::string& relative) { return std::string(EDI_SOURCE_DIR) + "/" + relative; }

engine::Level level_from_json(const std::string& json) { return engine::load_level_text(json, "test.json").level; }

std::string room_json(double w, double h, double x, double y, double heading_deg, const std::string& robot_extra,
                      const std::string& extra) {
  auto n = [](double v) { return std::to_string(v); };
  std::string s = R"({"format": "edi-level/1", "name": "test", "size": [)" + n(w) + ", " + n(h) +
                  R"(], "walls": [{"points": [[0, 0], [)" + n(w) + ", 0], [" + n(w) + ", " + n(h) + "], [0, " + n(h) +
                  R"(]], "closed": true}], "robot": {"at": [)" + n(x) + ", " + n(y) + R"(], "heading_deg": )" +
                  n(heading_deg) + (robot_extra.empty() ? "" : ", " + robot_extra) +
                  R"(}, "task": {"kind": "wander", "duration_s": 600})";
  if (!extra.empty()) s += ", " + extra;
  return s + "}";
}

void drive_for(engine::World& world, double seconds, double speed_mps, double turn_rps) {
  world.command_robot({speed_mps, turn_rps});
  const auto steps = static_cast<int>(std::lround(seconds / engine::kPhysicsDt_s));
  for (int i = 0; i < steps; ++i) world.step();
}

}  // namespace edi::test

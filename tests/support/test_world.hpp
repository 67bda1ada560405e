#pragma once
// Helpers for tests: levels written inline as JSON, and worlds without a mind.

#include "edi/engine/level.hpp"
#include "edi/engine/world.hpp"

#include <string>

namespace edi::test {

/// The repository's root, for levels/ and tests/data/.
[[nodiscard]] std::string source_path(const std::string& relative);

/// Loads a level from JSON text (through the real loader: schema and semantic checks).
[[nodiscard]] engine::Level level_from_json(const std::string& json);

/// A closed rectangular room of w x h meters with the robot at (x, y, heading_deg) and
/// `extra` spliced into the top-level object (e.g. "\"people\": [...]").
[[nodiscard]] std::string room_json(double w, double h, double x, double y, double heading_deg,
                                    const std::string& robot_extra = "", const std::string& extra = "");

/// A mind that stands still and notices nothing: for tests of what hosts minds.
class StillMind final : public Mind {
public:
  Command step(const Perception&) override { return {}; }
  [[nodiscard]] const MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "still"; }

private:
  MindView view_;
};

/// Steps the world for `seconds` with a fixed command to the velocity layer.
void drive_for(engine::World& world, double seconds, double speed_mps, double turn_rps);

}  // namespace edi::test

#include "edi/behaviors/senses.hpp"

namespace edi::behaviors {

Senses::Senses(const BodySpec& body, std::size_t recent_points, std::size_t trail_points)
    : radius_m_(body.radius_m),
      recent_(recent_points),
      // Walls are fitted to the side beams only: an oblique beam's nearest echo comes from
      // the edge of its cone, not its axis (extract_features puts such echoes back, but
      // the more askew the beam, the less an echo says).
      trail_(trail_points, deg_to_rad(65), deg_to_rad(115)),
      grid_(OccupancyGrid::Def{.cone_rad = body.sonar_cone_rad}),
      wall_vote_(FeatureDef{.cone_rad = body.sonar_cone_rad}) {}

void Senses::take(const Perception& p, double mind_heading_rad) {
  recent_.update(p);
  trail_.update(p);
  // (The map's x axis, in the trail's frame, as far as the mind knows its heading.)
  percepts_ = extract_features(trail_, wall_vote_, trail_.pose().theta_rad - mind_heading_rad);
}

void Senses::place(const Pose2& pose, const std::vector<SonarReading>& sonar) {
  grid_.update(pose, sonar);
  sectors_ = behaviors::sectors(recent_, radius_m_);
}

}  // namespace edi::behaviors

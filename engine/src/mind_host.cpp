// Hosting the mind: each control cycle it gets a Perception (the sonar readings fired
// since the last cycle, the odometry increment, and the load cell under the cup) and
// returns a Command. Nothing else.
#include "edi/engine/world.hpp"

namespace edi::engine {

void mind_system(World& w) {
  for (std::size_t i = 0; i < w.minds.size(); ++i) {
    MindComp& m = w.minds.at(i);
    const Entity e = w.minds.owner(i);
    behaviors::Perception p;
    p.time_s = w.time_s();
    if (auto* s = w.sonars.find(e)) {
      p.sonar = std::move(s->pending);
      s->pending.clear();
    }
    if (auto* o = w.odometries.find(e)) p.odometry = o->increment;
    if (const auto* c = w.cups.find(e)) p.cup_full = c->filled;
    const behaviors::Command cmd = m.mind->step(p);
    if (auto* d = w.drives.find(e)) d->command = cmd;
    // What the mind noticed (a door found closed, a replan) goes into the episode's log.
    const auto& events = m.mind->view().events;
    for (; m.events_logged < events.size(); ++m.events_logged) w.log(events[m.events_logged]);
    m.last_perception = std::move(p);
  }
}

}  // namespace edi::engine

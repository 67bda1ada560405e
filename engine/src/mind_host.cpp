// Hosting the mind: each control cycle it gets a Perception (the sonar readings fired
// since the last cycle, the odometry increment, and the load cell under the cup) and
// returns a Command. Nothing else.
#include "edi/engine/world.hpp"

#include <string>

namespace edi::engine {

edi::Perception World::perception_of(Entity e) const {
  edi::Perception p;
  p.time_s = time_s();
  if (const auto* s = sonars.find(e)) p.sonar = s->pending;
  if (const auto* o = odometries.find(e)) p.odometry = o->increment;
  if (const auto* c = cups.find(e)) p.cup_full = c->filled;
  return p;
}

void mind_system(World& w) {
  for (std::size_t i = 0; i < w.minds.size(); ++i) {
    MindComp& m = w.minds.at(i);
    const Entity e = w.minds.owner(i);
    edi::Perception p = w.perception_of(e);
    if (auto* s = w.sonars.find(e)) s->pending.clear();
    const edi::Command cmd = m.mind->step(p);
    if (auto* d = w.drives.find(e)) d->command = cmd;
    // What the mind noticed (a door found closed, a replan) goes into the episode's log.
    const auto& events = m.mind->view().events;
    for (; m.events_logged < events.size(); ++m.events_logged) {
      const MindEvent& event = events[m.events_logged];
      // A door seen closed that is open now: the mind was wrong (scoring only).
      if (e == w.robot() && event.kind == MindEvent::Kind::door_seen_closed && !event.ids.empty())
        if (const DoorComp* d = w.door(event.ids.front()); d && d->state == DoorState::open)
          ++w.scoring().doors_seen_closed_open;
      w.log(std::string(kind_name(event.kind)), describe(event));
    }
    m.last_perception = std::move(p);
  }
}

}  // namespace edi::engine

// Doors: an open door is a gap; a closed one is a solid leaf. Timed events switch them.
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

namespace edi::engine {

void door_system(World& w) {
  const double t = w.time_s();
  for (std::size_t i = 0; i < w.doors.size(); ++i) {
    DoorComp& d = w.doors.at(i);
    while (d.next_event < d.def.events.size() && d.def.events[d.next_event].at_s <= t + 1e-9) {
      const DoorState s = d.def.events[d.next_event++].state;
      if (s == d.state) continue;
      d.state = s;
      w.bodies.get(w.doors.owner(i)).body->SetEnabled(s == DoorState::closed);
      w.static_changed();
      w.log(s == DoorState::closed ? "door_closed" : "door_opened",
            "door " + d.def.id + (s == DoorState::closed ? " closed" : " opened"));
    }
  }
}

}  // namespace edi::engine

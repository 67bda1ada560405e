// JSON (already schema-valid) to Level structs. Defaults are those of the level format.
#include "level_parse.hpp"

#include <cmath>

namespace edi::engine {
namespace {

using nlohmann::json;

Vec2 vec(const json& j) { return {j[0].get<double>(), j[1].get<double>()}; }
Rect rect(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()}; }
DoorState door_state(const json& j) { return j.get<std::string>() == "closed" ? DoorState::closed : DoorState::open; }

MapNote map_note(const json& parent) {
  MapNote m;
  if (!parent.contains("map")) return m;
  const json& j = parent["map"];
  m.known = j.value("known", true);
  if (j.contains("offset")) m.offset = vec(j["offset"]);
  m.rotate_rad = deg_to_rad(j.value("rotate_deg", 0.0));
  if (j.contains("state")) m.state = door_state(j["state"]);
  m.position_unknown = j.value("position", "known") == "unknown";
  return m;
}

SonarDef sonar(const json& j) {
  SonarDef s;
  s.transducers = ring16();
  if (j.contains("layout") && j["layout"].is_array()) {
    s.transducers.clear();
    for (const auto& e : j["layout"]) {
      const double a = wrap_angle(deg_to_rad(e["angle_deg"].get<double>()));
      s.transducers.push_back({a, a});
    }
  }
  s.range_m = j.value("range_m", s.range_m);
  s.min_range_m = j.value("min_range_m", s.min_range_m);
  s.cone_rad = deg_to_rad(j.value("cone_deg", 25.0));
  s.noise_m = j.value("noise_m", s.noise_m);
  s.noise_rel = j.value("noise_rel", s.noise_rel);
  s.specular_rad = deg_to_rad(j.value("specular_deg", 60.0));
  s.rate_hz = j.value("rate_hz", s.rate_hz);
  return s;
}

RobotDef robot(const json& j) {
  RobotDef r;
  r.at = vec(j["at"]);
  r.heading_rad = deg_to_rad(j.value("heading_deg", 0.0));
  r.radius_m = j.value("radius", r.radius_m);
  r.max_speed_mps = j.value("max_speed_mps", r.max_speed_mps);
  r.max_turn_rps = deg_to_rad(j.value("max_turn_dps", 100.0));
  r.sonar = sonar(j.value("sonar", json::object()));
  const json odo = j.value("odometry", json::object());
  r.odometry.noise_rel = odo.value("noise_rel", r.odometry.noise_rel);
  r.odometry.heading_noise_rad_per_m = deg_to_rad(odo.value("heading_noise_deg_per_m", 0.5));

  using K = behaviors::Belief::Kind;
  r.belief.pose = {r.at.x(), r.at.y(), r.heading_rad};
  if (j.contains("belief")) {
    const json& b = j["belief"];
    if (b.is_string()) {
      r.belief.kind = b.get<std::string>() == "ignorance" ? K::ignorance : K::exact;
    } else {
      r.belief.kind = K::uncertain;
      const Vec2 at = vec(b["at"]);
      r.belief.pose = {at.x(), at.y(), deg_to_rad(b.value("heading_deg", rad_to_deg(r.heading_rad)))};
      if (b.contains("uncertainty")) {
        r.belief.sigma_x_m = b["uncertainty"][0].get<double>();
        r.belief.sigma_y_m = b["uncertainty"][1].get<double>();
        r.belief.sigma_theta_rad = deg_to_rad(b["uncertainty"][2].get<double>());
      }
    }
  }
  if (j.contains("localization")) {
    const json& l = j["localization"];
    const std::string kind = l.is_string() ? l.get<std::string>() : l.value("kind", "grid");  // the object form defaults to the grid
    using LK = behaviors::LocalizationSpec::Kind;
    r.localization.kind = kind == "triangular" ? LK::triangular : kind == "none" ? LK::none : LK::grid;
    if (l.is_object()) r.localization.cell_m = l.value("cell_m", r.localization.cell_m);
  }
  return r;
}

TaskDef task(const json& j) {
  TaskDef t;
  using K = behaviors::TaskSpec::Kind;
  const std::string kind = j["kind"].get<std::string>();
  t.spec.kind = kind == "goto" ? K::go_to : kind == "fetch" ? K::fetch : kind == "localize" ? K::localize : K::wander;
  t.spec.place = j.value("place", "");
  t.spec.pickup = j.value("pickup", "");
  t.spec.deliver = j.value("deliver", "");
  t.spec.handoff_s = j.value("handoff_s", 5.0);
  t.spec.duration_s = j.value("duration_s", kind == "localize" ? 120.0 : 300.0);
  for (const auto& p : j.value("route", json::array())) t.spec.route.push_back(vec(p));
  t.spec.plan_file = j.value("plan", "");  // resolved and read by the semantic checks
  const json c = j.value("coffee", json::object());
  t.coffee.poured_c = c.value("poured_c", t.coffee.poured_c);
  t.coffee.ambient_c = c.value("ambient_c", t.coffee.ambient_c);
  t.coffee.cooling_tau_s = c.value("cooling_tau_s", t.coffee.cooling_tau_s);
  t.coffee.cup_radius_m = c.value("cup_radius_m", t.coffee.cup_radius_m);
  t.coffee.fill_m = c.value("fill_m", t.coffee.fill_m);
  t.coffee.freeboard_m = c.value("freeboard_m", t.coffee.freeboard_m);
  return t;
}

PassDef pass(const json& j) {
  PassDef p;
  p.time_limit_s = j.value("time_limit_s", p.time_limit_s);
  p.max_collisions = j.value("max_collisions", p.max_collisions);
  p.min_clearance_people_m = j.value("min_clearance_people_m", p.min_clearance_people_m);
  p.no_spill = j.value("no_spill", p.no_spill);
  p.min_coffee_c = j.value("min_coffee_c", p.min_coffee_c);
  p.min_distance_m = j.value("min_distance_m", p.min_distance_m);
  if (j.contains("max_position_error_m")) p.max_position_error_m = j["max_position_error_m"].get<double>();
  if (j.contains("max_mean_position_error_m")) p.max_mean_position_error_m = j["max_mean_position_error_m"].get<double>();
  if (j.contains("max_centerline_error_m")) p.max_centerline_error_m = j["max_centerline_error_m"].get<double>();
  if (j.contains("max_rms_jerk_mps3")) p.max_rms_jerk_mps3 = j["max_rms_jerk_mps3"].get<double>();
  return p;
}

}  // namespace

Level parse_level(const json& doc, const std::string& file) {
  Level L;
  L.file = file;
  L.name = doc["name"].get<std::string>();
  L.title = doc.value("title", "");
  L.description = doc.value("description", "");
  L.seed = doc.value("seed", 1ULL);
  L.size = vec(doc["size"]);

  for (std::size_t i = 0; i < doc["walls"].size(); ++i) {
    const json& w = doc["walls"][i];
    WallDef d;
    for (const auto& p : w["points"]) d.points.push_back(vec(p));
    d.closed = w.value("closed", false);
    d.thickness_m = w.value("thickness", 0.15);
    d.map = map_note(w);
    d.pointer = "/walls/" + std::to_string(i);
    L.walls.push_back(std::move(d));
  }
  for (const auto& p : doc.value("places", json::array())) {
    const std::string kind = p["kind"].get<std::string>();
    L.places.push_back({p["id"].get<std::string>(),
                        kind == "corridor" ? PlaceKind::corridor : kind == "spot" ? PlaceKind::spot : PlaceKind::room,
                        rect(p["rect"]), map_note(p)});
  }
  for (const auto& d : doc.value("doors", json::array())) {
    DoorDef door;
    door.id = d["id"].get<std::string>();
    door.at = vec(d["at"]);
    door.width_m = d.value("width", 0.9);
    door.state = d.contains("state") ? door_state(d["state"]) : DoorState::open;
    for (const auto& e : d.value("events", json::array()))
      door.events.push_back({e["at_s"].get<double>(), door_state(e["state"])});
    for (const auto& c : d.value("connects", json::array())) door.connects.push_back(c.get<std::string>());
    door.map = map_note(d);
    L.doors.push_back(std::move(door));
  }
  int auto_id = 0;
  auto id_or = [&](const json& j, const char* prefix) {
    return j.contains("id") ? j["id"].get<std::string>() : std::string(prefix) + "-" + std::to_string(++auto_id);
  };
  for (const auto& f : doc.value("furniture", json::array())) {
    ObstacleDef o;
    o.id = id_or(f, "furniture");
    o.circle = f.value("shape", "box") == "circle";
    o.center = vec(f["center"]);
    if (f.contains("size")) o.size = vec(f["size"]);
    o.radius_m = f.value("radius", 0.5);
    o.angle_rad = deg_to_rad(f.value("angle_deg", 0.0));
    o.map = map_note(f);
    if (!f.contains("map") || !f["map"].contains("known")) o.map.known = false;
    L.furniture.push_back(std::move(o));
  }
  for (const auto& c : doc.value("carts", json::array())) {
    CartDef k;
    k.id = id_or(c, "cart");
    k.center = vec(c["center"]);
    if (c.contains("size")) k.size = vec(c["size"]);
    k.angle_rad = deg_to_rad(c.value("angle_deg", 0.0));
    k.mass_kg = c.value("mass_kg", 40.0);
    L.carts.push_back(std::move(k));
  }
  for (const auto& p : doc.value("people", json::array())) {
    PersonDef d;
    d.id = id_or(p, "person");
    d.at = vec(p["at"]);
    d.radius_m = p.value("radius", 0.25);
    for (const auto& q : p.value("path", json::array())) d.path.push_back(vec(q));
    d.speed_mps = p.value("speed_mps", 1.2);
    d.loop = p.value("loop", true);
    d.pause_s = p.value("pause_s", 0.0);
    d.start_s = p.value("start_s", 0.0);
    d.sway_m = p.value("sway_m", 0.0);
    L.people.push_back(std::move(d));
  }
  for (const auto& z : doc.value("zones", json::array())) {
    ZoneDef d;
    d.kind = z.value("kind", "wet");
    d.rect = rect(z["rect"]);
    d.friction = z.value("friction", d.kind == "wet" ? 0.15 : 0.8);
    L.zones.push_back(d);
  }
  L.robot = robot(doc["robot"]);
  const json m = doc.value("map", json::object());
  L.map_noise.position_noise_m = m.value("position_noise_m", 0.0);
  L.map_noise.heading_noise_rad = deg_to_rad(m.value("heading_noise_deg", 0.0));
  const json dist = doc.value("disturbances", json::object());
  L.disturbances.people_m = dist.value("people_m", 0.0);
  L.disturbances.carts_m = dist.value("carts_m", 0.0);
  L.disturbances.zones_m = dist.value("zones_m", 0.0);
  L.map_noise.max_offset_m = dist.value("map_m", 0.0);
  L.task = task(doc["task"]);
  L.pass = pass(doc.value("pass", json::object()));
  return L;
}

std::vector<Transducer> ring16() {
  std::vector<Transducer> out;
  for (double a : {90.0, 50.0, 30.0, 10.0, -10.0, -30.0, -50.0, -90.0}) {
    const double mount = std::abs(a) == 90.0 ? a - std::copysign(20.0, a) : a;
    out.push_back({deg_to_rad(a), deg_to_rad(mount)});
  }
  for (double a : {-90.0, -130.0, -150.0, -170.0, 170.0, 150.0, 130.0, 90.0}) {
    const double mount = std::abs(a) == 90.0 ? a + std::copysign(20.0, a) : a;
    out.push_back({deg_to_rad(a), deg_to_rad(mount)});
  }
  return out;
}

}  // namespace edi::engine

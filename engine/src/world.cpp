#include "edi/engine/world.hpp"

#include "edi/core/mind_registry.hpp"
#include "edi/engine/level_geometry.hpp"
#include "edi/engine/prior_map.hpp"
#include "sonar_scene.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>

namespace edi::engine {

const char* to_string(BodyKind k) {
  switch (k) {
    case BodyKind::wall: return "wall";
    case BodyKind::door: return "door";
    case BodyKind::furniture: return "furniture";
    case BodyKind::cart: return "cart";
    case BodyKind::person: return "person";
    case BodyKind::robot: return "robot";
  }
  return "?";
}

namespace {

constexpr double kRobotMass_kg = 12.0;  // a Pioneer-class base with its load
constexpr double kPersonMass_kg = 70.0;
constexpr double kCartFloorFriction = 0.2;  // a loaded cart on stiff casters: the robot can just nudge it

b2Vec2 b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

}  // namespace

// Counts robot contacts: one per contact start, as the pass checks define a collision.
class World::ContactListener final : public b2ContactListener {
public:
  explicit ContactListener(World& w) : world_(w) {}
  void BeginContact(b2Contact* contact) override {
    const Entity a = Entity::unpack(contact->GetFixtureA()->GetBody()->GetUserData().pointer);
    const Entity b = Entity::unpack(contact->GetFixtureB()->GetBody()->GetUserData().pointer);
    const Entity r = world_.robot();
    if (a != r && b != r) return;
    const Entity other = a == r ? b : a;
    ++world_.scoring().collisions;
    std::string what = "collision";
    if (const auto* body = world_.bodies.find(other)) {
      what += std::string(" with ") + to_string(body->kind);
      if (!body->id.empty()) what += " " + body->id;
    }
    world_.log("collision", what);
  }

private:
  World& world_;
};

World::World(const Level& level, WorldDef def) : level_(disturbed(level, def.seed)), seed_(def.seed), def_(def) {
  physics_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  contacts_ = std::make_unique<ContactListener>(*this);
  physics_->SetContactListener(contacts_.get());
  build();
  // Cells about half the sonar's range (within 0.25..1 m): a cone's box covers a few.
  const double cell_m = std::clamp(level_.robot.sonar.range_m / 2, 0.25, 1.0);
  sonar_scene_ = std::make_unique<SonarScene>(*physics_, Vec2(0, 0), level_.size, cell_m);
}

World::~World() = default;

b2Body* World::create_body(Entity e, bool dynamic, const Vec2& at, double angle_rad, BodyKind kind,
                           const std::string& id) {
  b2BodyDef bd;
  bd.type = dynamic ? b2_dynamicBody : b2_staticBody;
  bd.position = b2(at);
  bd.angle = static_cast<float>(angle_rad);
  bd.userData.pointer = static_cast<uintptr_t>(e.packed());
  b2Body* body = physics_->CreateBody(&bd);
  bodies.add(e, {body, kind, id});
  return body;
}

namespace {
// One fixture; for a dynamic body, with the density that gives it `mass_kg`.
void add_fixture(b2Body* body, const b2Shape& shape, double mass_kg, double area_m2, float friction) {
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.friction = friction;
  if (mass_kg > 0) fd.density = static_cast<float>(mass_kg / area_m2);
  body->CreateFixture(&fd);
}
}  // namespace

namespace {
// A straight piece of wall or a door's leaf from a to b: a box on a static body.
void add_piece(b2Body* body, const Vec2& a, const Vec2& b, double thickness) {
  b2PolygonShape shape;
  const Vec2 c = (a + b) / 2, d = b - a;
  shape.SetAsBox(static_cast<float>(d.norm() / 2), static_cast<float>(thickness / 2), b2(c),
                 static_cast<float>(std::atan2(d.y(), d.x())));
  add_fixture(body, shape, 0, 0, 0.3f);
}
}  // namespace

Entity World::add_static_piece(const Vec2& a, const Vec2& b, double thickness, BodyKind kind, const std::string& id) {
  const Entity e = entities.create();
  add_piece(create_body(e, false, {0, 0}, 0.0, kind, id), a, b, thickness);
  return e;
}

void World::build() {
  b2BodyDef gd;
  ground_ = physics_->CreateBody(&gd);

  // Every piece of wall is a fixture of one static body: Box2D walks its list of bodies
  // several times a step (flags, islands, forces), and an office has dozens of pieces.
  // Doors keep a body each, to be switched on and off; furniture, for its id.
  b2Body* walls = create_body(entities.create(), false, {0, 0}, 0.0, BodyKind::wall, "");
  for (const auto& piece : cut_walls(level_, [](const DoorDef&) { return true; }))
    add_piece(walls, piece.a, piece.b, piece.thickness_m);

  for (const auto& d : level_.doors) {
    const WallPiece leaf = door_leaf(d);
    const Entity e = add_static_piece(leaf.a, leaf.b, leaf.thickness_m, BodyKind::door, d.id);
    bodies.get(e).body->SetEnabled(d.state == DoorState::closed);
    doors.add(e, {d, d.state, 0});
  }

  for (const auto& f : level_.furniture) {
    b2Body* body = create_body(entities.create(), false, f.center, f.angle_rad, BodyKind::furniture, f.id);
    b2CircleShape circle;
    b2PolygonShape box;
    circle.m_radius = static_cast<float>(f.radius_m);
    box.SetAsBox(static_cast<float>(f.size.x() / 2), static_cast<float>(f.size.y() / 2));
    add_fixture(body, f.circle ? static_cast<const b2Shape&>(circle) : box, 0, 0, 0.3f);
  }

  for (const auto& c : level_.carts) {
    const Entity e = entities.create();
    b2Body* body = create_body(e, true, c.center, c.angle_rad, BodyKind::cart, c.id);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(c.size.x() / 2), static_cast<float>(c.size.y() / 2));
    add_fixture(body, box, c.mass_kg, c.size.x() * c.size.y(), 0.4f);
    // Top-down floor friction: a friction joint to the ground, as in Box2D's top-down samples.
    b2FrictionJointDef jd;
    jd.Initialize(ground_, body, body->GetWorldCenter());
    jd.maxForce = static_cast<float>(kCartFloorFriction * c.mass_kg * kGravity_mps2);
    jd.maxTorque = static_cast<float>(kCartFloorFriction * c.mass_kg * kGravity_mps2 * c.size.norm() / 4);
    carts.add(e, {c, physics_->CreateJoint(&jd)});
  }

  Rng sway_rng(seed_, "people.sway");
  Rng sway_axis_rng(seed_, "people.sway_axis");
  constexpr double kSwayAlongWall_m = 1.5;  // a person this near a wall sways along it
  for (const auto& p : level_.people) {
    const Entity e = entities.create();
    b2Body* body = create_body(e, true, p.at, 0.0, BodyKind::person, p.id);
    body->SetFixedRotation(true);
    body->SetSleepingAllowed(false);  // (stepped off the solver with no sleep timer: people.cpp)
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(p.radius_m);
    add_fixture(body, shape, kPersonMass_kg, std::numbers::pi * p.radius_m * p.radius_m, 0.2f);
    WalkerComp w;
    w.def = p;
    w.sway_phase_rad = sway_rng.uniform(0.0, 2.0 * std::numbers::pi);
    w.sway_freq_hz = sway_rng.uniform(0.12, 0.3);
    // Standing by a wall, a person sways along it (as the drawn floor's people did along x,
    // in corridors along x); away from walls, along a seeded axis. Either way the sway turns
    // with the floor when the level is mirrored or turned.
    w.sway_axis_rad = sway_axis_rng.uniform(0.0, std::numbers::pi);
    double nearest = kSwayAlongWall_m;
    for (const auto& wall : level_.walls)
      for (const auto& [a, b] : wall_segments(wall)) {
        const Vec2 ab = b - a;
        const double t = ab.squaredNorm() > 1e-12 ? std::clamp((p.at - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        if (const double d = (a + t * ab - p.at).norm(); d < nearest) {
          nearest = d;
          w.sway_axis_rad = std::atan2(ab.y(), ab.x());
        }
      }
    w.sway_axis = {std::cos(w.sway_axis_rad), std::sin(w.sway_axis_rad)};
    w.pause_until_s = p.start_s;
    walkers.add(e, std::move(w));
  }

  for (const auto& z : level_.zones) zones.add(entities.create(), {z});

  // The robot.
  const RobotDef& R = level_.robot;
  std::unique_ptr<edi::Mind> mind;
  if (def_.with_mind) {
    const auto setup = build_mind_setup(level_, seed_);
    mind = def_.mind_factory ? def_.mind_factory(setup) : default_mind_type().build(setup);
  }
  robot_ = spawn_robot(R.at, R.heading_rad, std::move(mind), "");
  if (level_.task.spec.kind == edi::TaskSpec::Kind::fetch) {
    CupComp cup;
    cup.def = level_.task.coffee;
    cup.temperature_c = cup.def.ambient_c;
    cups.add(robot_, cup);
  }
  scoring_.last_position = R.at;
}

// A robot as the level defines it: body, sonar, drive, odometry and, when given, a mind.
// `streams` tells its random streams apart from the first robot's (which has "").
Entity World::spawn_robot(const Vec2& at, double heading_rad, std::unique_ptr<edi::Mind> mind,
                          const std::string& streams) {
  const RobotDef& R = level_.robot;
  const Entity e = entities.create();
  b2Body* body = create_body(e, true, at, heading_rad, BodyKind::robot, streams.empty() ? "edi" : "edi" + streams);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(R.radius_m);
  add_fixture(body, shape, kRobotMass_kg, std::numbers::pi * R.radius_m * R.radius_m, 0.3f);

  SonarComp sonar{R.sonar, Rng(seed_, "sonar" + streams), 0.0, {}, {}, 6, {}, {}, 0.0, 0.0};
  sonar.rays_per_cone = std::max(3, static_cast<int>(std::ceil(rad_to_deg(R.sonar.cone_rad) / 5.0)) + 1);
  sonars.add(e, std::move(sonar));

  DriveComp drive;
  drive.half_track_m = 0.65 * R.radius_m;
  drive.max_speed_mps = R.max_speed_mps;
  drive.max_turn_rps = R.max_turn_rps;
  drives.add(e, drive);

  OdometryComp odo{R.odometry, Rng(seed_, "odometry" + streams), 0.0, 0.0, 0.0, 0.0, {at.x(), at.y(), heading_rad}, {}};
  odometries.add(e, std::move(odo));

  if (mind) {
    MindComp m;
    m.mind = std::move(mind);
    minds.add(e, std::move(m));
  }
  return e;
}

Entity World::add_robot(const Vec2& at, double heading_rad, std::unique_ptr<edi::Mind> mind) {
  return spawn_robot(at, heading_rad, std::move(mind), "#" + std::to_string(++extra_robots_));
}

void World::step() {
  if (step_sense()) mind_system(*this);
  step_act();
}

namespace {

// A shape's thinnest extent: a circle's diameter, a convex polygon's least width (over its
// edges, the farthest corner from the edge's line).
double thinnest(const b2Fixture& f) {
  if (f.GetType() == b2Shape::e_circle) return 2.0 * f.GetShape()->m_radius;
  if (f.GetType() != b2Shape::e_polygon) return INFINITY;
  const auto* p = static_cast<const b2PolygonShape*>(f.GetShape());
  double least = INFINITY;
  for (int i = 0; i < p->m_count; ++i) {
    double width = 0;
    for (int j = 0; j < p->m_count; ++j)
      width = std::max(width, static_cast<double>(b2Dot(p->m_normals[i], p->m_vertices[i] - p->m_vertices[j])));
    least = std::min(least, width);
  }
  return least;
}

// How far a polygon's (a cart's) corners lie from the body's origin, the farthest: what
// the body's turn moves its surface by.
double corner_reach(const b2Body& b) {
  double reach = 0;
  for (const b2Fixture* f = b.GetFixtureList(); f; f = f->GetNext())
    if (f->GetType() == b2Shape::e_polygon) {
      const auto* p = static_cast<const b2PolygonShape*>(f->GetShape());
      for (int i = 0; i < p->m_count; ++i) reach = std::max(reach, static_cast<double>(p->m_vertices[i].Length()));
    }
  return reach;
}

}  // namespace

// Continuous collision (Box2D's time of impact against static shapes, and for bullets
// against moving ones too) is what keeps a fast body from passing through a thin one in a
// step; it costs a time-of-impact search for every touching pair, every step. A body that
// moves less than a quarter of the thinnest shape it could meet in a step cannot pass
// through it (nor sink past its middle), so continuous collision is on only in the steps
// where some body is faster than that, and a body is a bullet only while it is. Pinned by
// "world: continuous collision is on only while a body could cross the thinnest shape in a
// step" (tests/engine/world_test.cpp).
void World::choose_continuous() {
  if (thinnest_bodies_ != physics_->GetBodyCount()) {  // (built, or a robot added)
    thinnest_m_ = INFINITY;
    for (const b2Body* b = physics_->GetBodyList(); b; b = b->GetNext())
      for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext())
        if (!f->IsSensor()) thinnest_m_ = std::min(thinnest_m_, thinnest(*f));
    thinnest_bodies_ = physics_->GetBodyCount();
  }
  const double safe_mps = 0.25 * thinnest_m_ / kPhysicsDt_s;
  bool any = false;
  for (BodyComp& c : bodies) {  // (the moving ones, without a look at the static)
    if (!moves(c.kind)) continue;
    b2Body* b = c.body;
    if (c.corner_reach_m < 0) c.corner_reach_m = corner_reach(*b);  // (its shapes never change)
    // How fast any point of the body moves: its centre's speed plus its corners' turn.
    const double surface_mps = b->GetLinearVelocity().Length() + std::abs(b->GetAngularVelocity()) * c.corner_reach_m;
    const bool fast = surface_mps > safe_mps;
    b->SetBullet(fast);
    any = any || fast;
  }
  physics_->SetContinuousPhysics(any);
}

bool World::step_sense() {
  door_system(*this);
  people_system(*this);
  choose_continuous();
  physics_->Step(static_cast<float>(kPhysicsDt_s), 8, 3);
  ++steps_;
  sonar_system(*this);
  odometry_system(*this);
  return steps_ % kStepsPerControl == 0;
}

void World::step_act() {
  drive_system(*this);
  cup_system(*this);
  scoring_system(*this);
}

Pose2 World::robot_pose() const {
  const b2Body* b = bodies.get(robot_).body;
  return {b->GetPosition().x, b->GetPosition().y, wrap_angle(b->GetAngle())};
}

Vec2 World::robot_position() const {
  const b2Vec2 p = bodies.get(robot_).body->GetPosition();
  return {p.x, p.y};
}

Vec2 World::robot_velocity() const {
  const b2Vec2 v = bodies.get(robot_).body->GetLinearVelocity();
  return {v.x, v.y};
}

double World::robot_turn_rate() const { return bodies.get(robot_).body->GetAngularVelocity(); }

double World::friction_at(const Vec2& p) const {
  double mu = kFloorFriction;
  for (const auto& z : zones)
    if (z.def.rect.contains(p)) mu = z.def.friction;
  return mu;
}

DoorComp* World::door(const std::string& id) {
  for (auto& d : doors)
    if (d.def.id == id) return &d;
  return nullptr;
}

void body_shapes(const BodyComp& b, std::vector<BodyShape>& out) {
  out.clear();
  const b2Transform& xf = b.body->GetTransform();
  for (const b2Fixture* f = b.body->GetFixtureList(); f; f = f->GetNext()) {
    BodyShape shape;
    if (f->GetType() == b2Shape::e_circle) {
      const auto* c = static_cast<const b2CircleShape*>(f->GetShape());
      const b2Vec2 p = b2Mul(xf, c->m_p);
      shape.circle = true;
      shape.center = {p.x, p.y};
      shape.radius_m = c->m_radius;
    } else if (f->GetType() == b2Shape::e_polygon) {
      const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
      shape.corner_count = std::min<int>(poly->m_count, static_cast<int>(shape.corners.size()));
      for (int i = 0; i < shape.corner_count; ++i) {
        const b2Vec2 p = b2Mul(xf, poly->m_vertices[i]);
        shape.corners[static_cast<std::size_t>(i)] = {p.x, p.y};
      }
    } else {
      continue;
    }
    out.push_back(shape);
  }
}

bool body_solid(const BodyComp& b) { return b.body->IsEnabled(); }

void World::command_robot(const edi::Command& cmd) { drives.get(robot_).command = cmd; }

std::uint64_t World::state_hash() const {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](float f) {
    const auto bits = std::bit_cast<std::uint32_t>(f);
    for (int i = 0; i < 4; ++i) h = (h ^ ((bits >> (8 * i)) & 0xffu)) * 0x100000001b3ULL;
  };
  for (const auto& b : bodies) {
    const b2Body* body = b.body;
    mix(body->GetPosition().x);
    mix(body->GetPosition().y);
    mix(body->GetAngle());
    mix(body->GetLinearVelocity().x);
    mix(body->GetLinearVelocity().y);
    mix(body->GetAngularVelocity());
  }
  return h;
}

}  // namespace edi::engine

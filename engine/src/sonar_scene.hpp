#pragma once
// What the sonar casts against: every solid shape of the world as flat segments and circles
// in a uniform grid, instead of Box2D's tree and its virtual ray casts (issue 26).
//
// - The static layer (walls, furniture, door leaves) is built once; a door's leaf is kept
//   and skipped while its body is disabled (the door open).
// - The dynamic layer (robots, people, carts) is rebuilt from the moving bodies, in Box2D's
//   solver or (a person off it) not, once per world step, the first time a sonar fires in
//   it: positions are those after the step's physics.
//   A few shapes are kept in a flat list that each cast tests whole; many (a swarm) binned.
// - A convex polygon is kept as its edges, each with its outward normal. A ray from outside
//   first meets the polygon on an edge that faces the ray's origin, so the edges facing
//   away are skipped; a ray from inside meets none, as Box2D's b2PolygonShape::RayCast.
//   Circles: the nearer crossing, none from inside, as b2CircleShape::RayCast.
// The cast is in double precision where Box2D's is in float: ranges agree to well under
// the sonar's noise, pinned by "sonar: each cone's rays, cast against the flat segment
// index, read what b2World::RayCast reads" (tests/engine/sonar_test.cpp).

#include "edi/core/geometry.hpp"

#include <cstdint>
#include <vector>

class b2Body;
class b2World;

namespace edi::engine {

/// The nearest surface along one ray: distance and the cosine of the incidence angle (1
/// head-on), or none. (No initializers: a ring's scratch array of them is not zeroed for
/// nothing; cast_cone sets every one it is given.)
struct ConeRayHit {
  bool hit;
  double range_m;
  double cos_incidence;
};

class SonarScene {
public:
  /// The static layer from every static body of `physics`; the grid covers `lo`..`hi`
  /// (shapes beyond it are kept in its border cells) with cells of about `cell_m`.
  SonarScene(const b2World& physics, const Vec2& lo, const Vec2& hi, double cell_m);

  /// Rebuilds the dynamic layer if `step` is not the step it was last built in.
  void refresh(const b2World& physics, std::int64_t step);

  /// Casts `n` rays from `origin` along unit `dirs`, each up to `range_m`, ignoring `self`.
  void cast_cone(const Vec2& origin, const Vec2* dirs, int n, double range_m, const b2Body* self, ConeRayHit* out);

  /// For a ring whose every cone lies in `box` (x0, y0, x1, y1): when the box is a few cells
  /// (a short-range sonar), its shapes are gathered once here and each cone of the ring
  /// tests those alone, until end_ring(); a long-range ring keeps looking up each cone's.
  void begin_ring(const double box[4], const b2Body* self);
  void end_ring() { ring_ = false; }

private:
  struct Segment {
    double ax, ay, ex, ey;  // a and b - a
    double nx, ny;          // outward unit normal
    double len2;
    const b2Body* body;
  };
  struct Circle {
    double cx, cy, r;
    const b2Body* body;
  };
  // Shapes binned into cells: cell c holds items[start[c] .. start[c + 1]), each an index
  // into segments (>= 0) or ~index into circles (< 0).
  struct Layer {
    std::vector<Segment> segments;
    std::vector<Circle> circles;
    std::vector<std::uint32_t> start;
    std::vector<std::int32_t> items;
    std::vector<std::uint32_t> seen_segment, seen_circle;  // the cast that last tested each
    std::vector<std::uint32_t> next_slot;                  // (binning: each cell's next free place)
    bool check_enabled = false;                            // static: door leaves come and go
    bool flat = false;                                     // not binned: every cast tests all
  };
  void add_body(Layer& layer, const b2Body& body);
  void bin(Layer& layer);
  void cells_of(double x0, double y0, double x1, double y1, int& cx0, int& cy0, int& cx1, int& cy1) const;
  void next_stamp();
  template <class Visit>
  void visit(Layer& layer, const double box[4], Visit&& each);
  template <class Visit>
  void visit_solid(const double box[4], const b2Body* self, Visit&& each);
  static void hit_segment(const Segment& s, const Vec2& origin, const Vec2* dirs, int n, const double box[4],
                          ConeRayHit* out);
  static void hit_circle(const Circle& c, const Vec2& origin, const Vec2* dirs, int n, const double box[4],
                         ConeRayHit* out);

  Vec2 lo_;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  Layer static_, dynamic_;
  std::int64_t built_step_ = -1;
  std::size_t built_bodies_ = 0;
  std::uint32_t stamp_ = 0;
  bool ring_ = false;
  std::vector<const Segment*> ring_segments_;
  std::vector<const Circle*> ring_circles_;
};

}  // namespace edi::engine

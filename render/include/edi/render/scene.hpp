#pragma once
// Drawing the office from above: the true world (floor, wet zones, walls, doors,
// furniture, carts, people, Edi), and, where the mind provides them, what it believes
// (occupancy grid, sonar cones and echoes, descriptors, anchored walls). It only reads.

#include "edi/engine/world.hpp"
#include "edi/render/gl_context.hpp"
#include "edi/render/layout.hpp"

#include <array>
#include <vector>

namespace edi::render {

using Rgba = std::array<float, 4>;

/// Maps world meters to pixels (y up in the world, down in the image).
struct View {
  double x0_m = 0, y0_m = 0;  ///< world point at the image's bottom-left corner of the map area
  double px_per_m = 20;
  int width = 800, height = 600;  ///< the whole image
  int map_width = 800;            ///< pixels left of the HUD panel
  [[nodiscard]] Vec2 to_pixel(const Vec2& p) const {
    return {(p.x() - x0_m) * px_per_m, height - (p.y() - y0_m) * px_per_m};
  }
};

/// A view that fits a floor of `size` meters into a `map_width`-wide map area, with a
/// HUD panel of `hud_width` pixels on the right; the image is as tall as the floor needs.
[[nodiscard]] View fit_view(const Vec2& size_m, int map_width = 800, int hud_width = 200);

/// How a frame looks at the office.
enum class Camera {
  floor,      ///< the whole floor
  follow,     ///< Edi, close enough to read the sonar cones, the fuzzy location and the descriptors
  automatic,  ///< floor where the whole floor is drawn large enough (kMinFloorPxPerM), else follow
};

/// A frame `width` x `height` with a HUD panel of `hud_width` on the right: the whole floor
/// fitted into the rest and centred there.
[[nodiscard]] View frame_view(const Vec2& size_m, int width, int height, int hud_width);
/// The camera that follows: `floor`'s frame at `px_per_m`, centred on `center` but kept
/// over the floor where the floor is larger than the view (no empty margin shown).
[[nodiscard]] View follow_view(const View& floor, const Vec2& size_m, const Vec2& center, double px_per_m);
/// The scale the follow camera draws at: 9 m across the frame's height, and never less
/// than the floor view's.
[[nodiscard]] double follow_px_per_m(const View& floor);
/// Below this scale, the whole floor shows Edi too small to read, and `automatic` follows.
inline constexpr double kMinFloorPxPerM = 40.0;
/// What `automatic` resolves to for this floor view.
[[nodiscard]] Camera resolve_camera(Camera camera, const View& floor);

/// What the recorder adds to a frame that the world does not hold.
struct Overlay {
  const std::vector<Vec2>* trail = nullptr;  ///< one point per second so far (not owned)
  bool sonar = true;
  bool mind = true;
  bool robot = true;
  /// A small map of the whole floor over the frame (follow camera), in pixels of the
  /// map area, with Edi and the camera's rectangle on it; empty width: none.
  Box inset;
  View inset_view;  ///< the whole floor fitted into `inset`
};

/// What a frame paints on the CPU over the GL scene, in pixels: the sonar cones (large
/// translucent fills, where llvmpipe's rasterizer costs three times the CPU's span fill)
/// and the trail's dots (a primitive each in GL). The recorder paints it on an encoder
/// thread, off the simulation's.
struct CpuLayer {
  std::vector<std::array<Vec2, 3>>
      cones;  ///< each cone with an echo: transducer, and its two edges at the echo's range
  std::vector<Vec2> dots;
  double dot_radius_px = 1.2;
  /// A region the layer leaves as GL drew it (the inset), and its pixels, put back after.
  Box keep;
  std::vector<std::uint8_t> kept;
  void paint(Image& img) const;
};

class SceneRenderer {
public:
  explicit SceneRenderer(View view);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  [[nodiscard]] const View& view() const { return view_; }
  /// Moves the camera: `v` must have the size the renderer was made with.
  void set_view(const View& v);
  /// The world now, with the mind's state over it.
  [[nodiscard]] Image draw(const engine::World& world, const Overlay& overlay);
  /// The same into `out` (a recycled frame: no allocation, no page faults).
  void draw_into(Image& out, const engine::World& world, const Overlay& overlay);
  /// The GL part only: draw_into is this, then the returned layer painted on `out`.
  [[nodiscard]] CpuLayer draw_gl(Image& out, const engine::World& world, const Overlay& overlay);
  /// A still of a level for authors: the true world at t = 0, with the robot's prior map
  /// drawn dashed where it differs.
  [[nodiscard]] Image draw_level(const engine::World& world, const behaviors::PriorMap& map);

  // Colours, shared with tests.
  static constexpr Rgba kFloor{0.93f, 0.92f, 0.89f, 1}, kWall{0.22f, 0.22f, 0.25f, 1},
      kDoorClosed{0.55f, 0.33f, 0.14f, 1}, kDoorOpen{0.75f, 0.62f, 0.45f, 0.45f}, kFurniture{0.50f, 0.42f, 0.33f, 1},
      kCart{0.36f, 0.47f, 0.58f, 1}, kPerson{0.85f, 0.55f, 0.25f, 1}, kEdi{0.50f, 0.18f, 0.70f, 1},
      kWet{0.55f, 0.75f, 0.95f, 0.55f}, kBackground{0.16f, 0.16f, 0.18f, 1}, kMap{0.10f, 0.45f, 0.85f, 0.9f};

private:
  void begin_frame(Image& target);
  void draw_world(const engine::World& world, const View& v);
  void draw_inset(const engine::World& world, const Overlay& overlay);
  void draw_mind(const engine::World& world, const Overlay& overlay, CpuLayer& layer);
  View view_;
  GlContext gl_;
  std::vector<engine::BodyShape> shapes_;  ///< one body's shapes, reused from body to body
};

}  // namespace edi::render

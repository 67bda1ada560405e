#pragma once
// Drawing the office from above: the true world (floor, wet zones, walls, doors,
// furniture, carts, people, Edi), and, where the mind provides them, what it believes
// (occupancy grid, sonar cones and echoes, descriptors, anchored walls). It only reads.
// What never moves is drawn by GL (OSMesa) once per region; what moves is a Layer of
// shapes painted on the CPU over it.

#include "edi/engine/world.hpp"
#include "edi/render/canvas.hpp"
#include "edi/render/gl_context.hpp"
#include "edi/render/layout.hpp"

#include <array>
#include <memory>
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

/// The band of background round the floor that every view shows: a wall on the floor's
/// edge is drawn whole, with room on its outer side.
inline constexpr double kFloorMargin_m = 0.5;

/// The largest floor, in pixels at a camera's scale, whose static layer is drawn whole, once
/// (64 MB): a larger one is drawn a region at a time round the view.
inline constexpr double kWholeFloorPixels = 4096.0 * 4096.0;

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

/// What changes from frame to frame (doors, carts, people, Edi, the mind's overlays), as a
/// list of shapes in pixels, painted in order on the CPU over the static layer: a frame's
/// few hundred small shapes cost llvmpipe more in setup, clearing and reading back the
/// whole frame than a span fill costs the CPU, and a list can be painted on another thread.
class Layer {
public:
  void polygon(const Vec2* corners, int n, Rgb8 color, double alpha = 1.0);  ///< convex, any winding
  void disc(const Vec2& center, double r, Rgb8 color, double alpha = 1.0);
  /// A line `width` pixels wide (a quad); at most 1.5 pixels, a 1-pixel line.
  void line(const Vec2& a, const Vec2& b, double width, Rgb8 color, double alpha = 1.0);
  /// Paints every shape into `img`, shifted by `offset`, clipped to `clip` (pixels of img).
  void paint(Image& img, const Vec2& offset, const Box& clip) const;
  void clear();
  [[nodiscard]] std::size_t size() const { return items_.size(); }

private:
  struct Item {
    enum class Kind : std::uint8_t { polygon, disc, line } kind;
    Rgb8 color;
    float alpha;
    std::uint32_t first, count;  ///< its points
    float radius;
    float top, bottom;  ///< the rows it spans, to skip it in bands it does not reach
  };
  void add(Item item, const Vec2* points, int n);
  std::vector<Item> items_;
  std::vector<Vec2> points_;
};

/// The world's parts that never move (the floor and the margin round it, wet floors,
/// walls, furniture), drawn by GL once for a region at one scale and reused while the
/// camera stays inside it.
struct StaticLayer {
  View view;  ///< the region: its bottom-left corner, scale, and the image's size
  Image image;
};

/// One frame, taken on the simulation's thread and turned into pixels on any (compose).
struct Frame {
  std::shared_ptr<const StaticLayer> base;
  int dx = 0, dy = 0;  ///< where the map area's top-left pixel lies in base's image
  Layer layer;         ///< in the map area's pixels
  std::shared_ptr<const StaticLayer> inset_base;
  Layer inset_layer;  ///< in the inset's pixels
  Box inset;
  int map_width = 0, height = 0;
};
/// The frame's pixels into `out` (map area only; the panel right of it is left as it is).
/// `out` must be at least map_width x height.
void compose(const Frame& frame, Image& out);
/// The same for rows [y0, y1) only: a band, drawn just before it is encoded.
void compose(const Frame& frame, Image& out, int y0, int y1);

class SceneRenderer {
public:
  explicit SceneRenderer(View view);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  [[nodiscard]] const View& view() const { return view_; }
  /// Moves the camera: `v` must have the size the renderer was made with. frame() moves it
  /// by under a pixel, onto the static layer's pixels.
  void set_view(const View& v);
  /// The world now, with the mind's state over it.
  [[nodiscard]] Image draw(const engine::World& world, const Overlay& overlay);
  /// The same into `out` (a recycled frame: no allocation, no page faults).
  void draw_into(Image& out, const engine::World& world, const Overlay& overlay);
  /// draw_into in its two halves: what the frame holds, taken now (the static layer drawn
  /// again only when the camera has left it), for compose() to paint later on any thread.
  [[nodiscard]] Frame frame(const engine::World& world, const Overlay& overlay);
  /// A still of a level for authors: the true world at t = 0, with the robot's prior map
  /// drawn dashed where it differs.
  [[nodiscard]] Image draw_level(const engine::World& world, const edi::PriorMap& map);

  // Colours, shared with tests.
  static constexpr Rgba kFloor{0.93f, 0.92f, 0.89f, 1}, kWall{0.22f, 0.22f, 0.25f, 1},
      kDoorClosed{0.55f, 0.33f, 0.14f, 1}, kDoorOpen{0.75f, 0.62f, 0.45f, 0.45f}, kFurniture{0.50f, 0.42f, 0.33f, 1},
      kCart{0.36f, 0.47f, 0.58f, 1}, kPerson{0.85f, 0.55f, 0.25f, 1}, kEdi{0.50f, 0.18f, 0.70f, 1},
      kWet{0.55f, 0.75f, 0.95f, 0.55f}, kBackground{0.16f, 0.16f, 0.18f, 1}, kMap{0.10f, 0.45f, 0.85f, 0.9f};

private:
  /// The static layer over `region` (any size: drawn in tiles of the GL frame).
  [[nodiscard]] std::shared_ptr<const StaticLayer> draw_static(const engine::World& world, const View& region);
  void gl_static(const engine::World& world, const View& v);
  void draw_bodies(const engine::World& world, const View& v, Layer& layer);
  void draw_mind(const engine::World& world, const Overlay& overlay, Layer& layer);
  View view_;
  GlContext gl_;
  Image tile_;
  std::shared_ptr<const StaticLayer> base_, inset_base_;
  /// Static layers drawn before, kept for their memory: one no frame holds any more is
  /// drawn over instead of a new one allocated (fresh pages cost a fault each).
  std::vector<std::shared_ptr<StaticLayer>> spare_;
  std::vector<engine::BodyShape> shapes_;  ///< one body's shapes, reused from body to body
};

}  // namespace edi::render

#pragma once
// Fuzzy self-localization (paper §5, Figs. 11-13). The robot's location is a fuzzy set H
// over poses. Each cycle, dead reckoning shifts and widens H; each percept (a wall, a
// door) matched to the features of the approximate map gives a localizer, the fuzzy set
// of poses from which the robot would perceive what it does; H becomes the intersection of
// H and the localizers, normalised. Two representations behind one interface:
//  - GridLocation: x-y cells, each with a height and a fuzzy heading (an interval, its
//    core), plus a bias for unreliability. It holds ambiguity (two places at once, Fig.
//    11d) and total ignorance.
//  - TriangularLocation: the 1996 paper's three triangular fuzzy sets, the projections on
//    X, Y and Θ. Compact, and blind to ambiguity.

#include "edi/behaviors/features.hpp"
#include "edi/core/mind_setup.hpp"
#include "edi/core/perception.hpp"

#include <memory>
#include <string>
#include <vector>

namespace edi::behaviors {

struct LocalizationDef {
  using Kind = LocalizationSpec::Kind;
  Kind kind = Kind::grid;
  double cell_m = 0.2;             ///< grid cell
  double bias = 0.01;              ///< a wall localizer's height where it does not apply: mis-identification
  double door_bias = 0.2;          ///< a door percept is less sure: a gap in echoes may be no door
  double map_uncertainty_m = 0.1;  ///< how far the map's features may be off (widened by the map's declared noise)
  /// A wall percept's heading core, and support beyond it. The reference's 20 and 90 deg
  /// let a line fitted across a corner (13 deg off a wall) pull H along a corridor: Edi's
  /// walls are fitted to side echoes over metres, and are straighter than that.
  double theta_core_rad = 0.175;    ///< 10 deg
  double theta_support_rad = 0.35;  ///< 20 deg
  /// Dead reckoning widens H as odometry errs: by `growth` of the distance travelled, in
  /// steps of a cell (each step, a cell's neighbours rise to `dilation` of it).
  double growth = 0.05;
  double dilation = 0.9;
  double heading_widen_per_rad = 0.05;  ///< heading core widening per radian turned
  double heading_widen_per_m = 0.005;   ///< and per metre travelled
  double min_wall_m = 1.5;              ///< wall percepts shorter than this are not used
  /// The sonar's cone: a percept's echoes run on past each end of what returned them, by
  /// up to half the cone's footprint there (the axis is that far on when the cone's edge
  /// first meets the end). A wall percept counts as long as its echoes less half the
  /// footprint in all. A cart's face 0.5 m wide, 2 m off, seen while driving by, is a
  /// streak of echoes 1.5 m long, which would be taken for a wall. Half, not the whole
  /// footprint (all the geometry allows), which loses real walls. Pinned by "localization:
  /// a wall percept counts as long as its echoes less the cone's footprint".
  double sonar_cone_rad = 0.0;
  bool use_doors = true;  ///< door percepts as localizers (Fig. 13)
};

/// What a location says about the pose: its point estimate and uncertainty.
struct LocationEstimate {
  Pose2 pose;
  double half_x_m = 0, half_y_m = 0, half_theta_rad = 0;  ///< the 0.8-cut's half-extent
  double reliability = 0;  ///< how well percepts agree with H (0: vacuous or contradicted)
  bool vacuous = false;    ///< total ignorance: nothing known
  /// The length of the mean heading vector over the 0.8-cut: 1 when H has one heading, near
  /// 0 when it holds several (the four ways a rectangular room can be seen): then the
  /// point estimate's heading means nothing.
  double heading_resultant = 1.0;
};

/// The approximate map: the map's features as fuzzy poses, widened by their uncertainty.
struct ApproximateMap {
  struct Wall {
    Vec2 a, b;
    double angle_rad = 0;       ///< direction a -> b
    double thickness_m = 0.15;  ///< sonars see a face, half this off the line
  };
  struct Door {
    std::string id;
    Vec2 at;
    double wall_angle_rad = 0;
    double width_m = 0.9;
  };
  std::vector<Wall> walls;
  std::vector<Door> doors;  ///< those the map places
  /// Stretches of wall where a door the map does not place may be: a gap seen there may be
  /// that door, so it places nothing.
  std::vector<std::pair<Vec2, Vec2>> unplaced;
  Vec2 size{0, 0};
  double uncertainty_m = 0.1;
  static ApproximateMap from(const PriorMap& map, double uncertainty_m);
};

class FuzzyLocation {
public:
  virtual ~FuzzyLocation() = default;
  /// The dead-reckoning localizer: shift H by the increment and widen it.
  virtual void predict(const OdometryIncrement& inc) = 0;
  /// Match this cycle's percepts (robot frame) to the map and fuse the localizers.
  virtual void observe(const Percepts& percepts) = 0;
  [[nodiscard]] virtual LocationEstimate estimate() const = 0;
  /// μ_H at a pose, in [0, 1] (normalised: the most possible pose has 1).
  [[nodiscard]] virtual double membership(const Pose2& p) const = 0;
  /// The point of H's core (its 0.8-cut) nearest to `p`: where a pose from elsewhere (dead
  /// reckoning) must move, at the least, to agree with H.
  [[nodiscard]] virtual Vec2 nearest_core(const Vec2& p) const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Separate places H holds possible (above its 0.5-cut): 1 once the location is one place.
  [[nodiscard]] virtual int modes() const = 0;
};

/// A location for the given belief, or nothing for Kind::none.
[[nodiscard]] std::unique_ptr<FuzzyLocation> make_location(const ApproximateMap& map, const Belief& belief,
                                                           const LocalizationDef& def);

class GridLocation final : public FuzzyLocation {
public:
  GridLocation(const ApproximateMap& map, const Belief& belief, const LocalizationDef& def);
  void predict(const OdometryIncrement& inc) override;
  void observe(const Percepts& percepts) override;
  [[nodiscard]] LocationEstimate estimate() const override { return estimate_; }
  [[nodiscard]] double membership(const Pose2& p) const override;
  [[nodiscard]] Vec2 nearest_core(const Vec2& p) const override;
  [[nodiscard]] std::string name() const override { return "grid"; }

  /// A rectangle of cells, inclusive.
  struct Box {
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
    [[nodiscard]] int width() const { return i1 - i0 + 1; }
    [[nodiscard]] int height() const { return j1 - j0 + 1; }
    [[nodiscard]] bool contains(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
  };
  /// Fuses one localizer given by cell heights and implied headings: H = H ∧ L.
  /// Exposed for tests (the shapes of Fig. 11).
  struct Localizer {
    Box box;                   ///< the cells it covers; elsewhere it is `floor`
    std::vector<float> h;      ///< per cell of the box
    std::vector<float> theta;  ///< per cell: the heading the match implies (if h > floor)
    /// per cell: matches about as good imply headings far apart (another wall of the map
    /// explains the percept there as well), so the match says where, not which way
    std::vector<char> ambiguous;
    float floor = 0.0f;
    [[nodiscard]] std::size_t at(int i, int j) const {
      return static_cast<std::size_t>(j - box.j0) * static_cast<std::size_t>(box.width()) +
             static_cast<std::size_t>(i - box.i0);
    }
  };
  /// A localizer over the whole grid (or `box`), at `floor`.
  [[nodiscard]] Localizer blank_localizer(float floor) const;
  [[nodiscard]] Localizer blank_localizer(float floor, const Box& box) const;
  void fuse(const Localizer& l);
  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] double cell_m() const { return def_.cell_m; }
  [[nodiscard]] Vec2 cell_center(int i, int j) const {
    return origin_ + Vec2((i + 0.5) * def_.cell_m, (j + 0.5) * def_.cell_m);
  }
  [[nodiscard]] float height(int i, int j) const { return height_[idx(i, j)]; }
  /// The number of separate groups of cells above the 0.5-cut (2 for Fig. 11d's ambiguity).
  [[nodiscard]] int modes() const override;
  /// How many cells an update works on now (the active box).
  [[nodiscard]] int active_cells() const { return act_.width() * act_.height(); }

private:
  [[nodiscard]] std::size_t idx(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }
  void set_vacuous();
  void dilate(float w);
  void shift(int di, int dj);
  void update_estimate();
  /// Tightens the active box round the cells above the bias (outside it, every cell is at
  /// the bias: the work of each update is in the box, not the whole floor).
  void recompute_box();
  [[nodiscard]] Box full() const { return {0, nx_ - 1, 0, ny_ - 1}; }
  [[nodiscard]] Box grown(const Box& b, int k) const {
    return {std::max(0, b.i0 - k), std::min(nx_ - 1, b.i1 + k), std::max(0, b.j0 - k), std::min(ny_ - 1, b.j1 + k)};
  }
  void wall_localizer(const WallPercept& w, Localizer& l) const;
  void door_localizer(const DoorPercept& d, Localizer& l) const;
  /// The matches of a percept, in two passes: the best per cell, then (while headings are
  /// open) the cells another match about as good leaves ambiguous.
  enum class Pass { best, ambiguity };
  [[nodiscard]] bool headings_open() const;
  /// The point estimate stands for H: H is not vacuous and has one heading. Otherwise
  /// gates and motions that go by the point estimate are not used (from ignorance, with
  /// several headings left, its mean heading points nowhere in particular). Pinned by
  /// "levels: localize_ignorance mirrored and turned is localized as often as drawn".
  [[nodiscard]] bool one_heading() const;
  void wall_matches(const WallPercept& w, Localizer& l, Pass pass) const;
  void door_matches(const DoorPercept& d, Localizer& l, Pass pass) const;
  void match(Localizer& l, std::size_t r, float fit, double theta, Pass pass) const;

  ApproximateMap map_;
  LocalizationDef def_;
  Vec2 origin_{0, 0};
  int nx_ = 0, ny_ = 0;
  std::vector<float> height_, heading_, heading_width_;  ///< height, heading centre, heading core half-width
  /// Where in its cell each cell's pose has got to while headings differ (apply_motion):
  /// the part of its own motion not yet a whole cell, kept rather than rounded away.
  std::vector<float> rx_, ry_;
  Vec2 carry_{0, 0};  ///< sub-cell part of the translation not applied yet
  Pose2 pending_;     ///< motion not applied yet while headings differ cell to cell
  int rejected_ = 0;  ///< cycles in a row whose walls fitted no possible pose
  /// The walls rejected in those cycles, as lines placed through H (direction in [0, pi),
  /// offset): one unmapped thing in view for long (a cart's side) is not H being wrong.
  std::vector<std::pair<double, double>> rejected_lines_;
  bool rejected_now_ = false, fused_now_ = false;
  void apply_motion();
  double travel_m_ = 0;  ///< travelled since the last dilation
  LocationEstimate estimate_;
  Box act_;
};

class TriangularLocation final : public FuzzyLocation {
public:
  /// A triangular fuzzy number: peak, left and right spreads (support = [c - l, c + r]).
  struct Tri {
    double c = 0, l = 0, r = 0;
    [[nodiscard]] double mu(double x) const;
  };
  TriangularLocation(const ApproximateMap& map, const Belief& belief, const LocalizationDef& def);
  void predict(const OdometryIncrement& inc) override;
  void observe(const Percepts& percepts) override;
  [[nodiscard]] LocationEstimate estimate() const override;
  [[nodiscard]] double membership(const Pose2& p) const override;
  [[nodiscard]] Vec2 nearest_core(const Vec2& p) const override;
  [[nodiscard]] std::string name() const override { return "triangular"; }
  [[nodiscard]] int modes() const override { return 1; }  // the projections cannot hold more
  [[nodiscard]] const Tri& x() const { return x_; }
  [[nodiscard]] const Tri& y() const { return y_; }
  [[nodiscard]] const Tri& theta() const { return heading_; }
  /// H ∧ L on one axis, normalised: the intersection's peak, and the overlap of supports.
  /// Returns the height of the intersection (the matching degree).
  static double intersect(Tri& h, const Tri& l);

private:
  ApproximateMap map_;
  LocalizationDef def_;
  Tri x_, y_, heading_;
  double reliability_ = 0;
};

}  // namespace edi::behaviors

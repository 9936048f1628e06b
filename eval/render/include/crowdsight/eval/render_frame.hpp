// Top-down rendering of one episode frame: the world, what the LiDAR sees, the people, the robot and
// the predictor's output. OpenCV stays behind this header: images are plain BGR byte buffers.
// Pixels are deterministic: the same frames and predictions give the same bytes.
#pragma once

#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/types.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario.hpp>
#include <crowdsight/sim/world.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace crowdsight::eval {

/// 8-bit colour, red/green/blue order.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// The colours of the episode view (tests read them to check pixels).
struct Palette {
  Rgb background{238, 240, 243};       ///< outside the map
  Rgb floor{255, 255, 255};            ///< walkable world, not reached by the LiDAR
  Rgb visible{222, 236, 250};          ///< region the LiDAR sees this frame
  Rgb grid{214, 218, 224};             ///< 1 m grid
  Rgb obstacle_seen{74, 85, 104};      ///< static obstacle some ray reaches
  Rgb obstacle_hidden{200, 205, 214};  ///< static obstacle no ray reaches (hatched)
  Rgb obstacle_hatch{128, 137, 152};
  Rgb wall{52, 56, 64};         ///< world boundary
  Rgb lidar_hit{214, 39, 40};   ///< ray end points on obstacles and people
  Rgb person{31, 119, 180};     ///< walking person
  Rgb stationary{44, 160, 44};  ///< standing person (occluder)
  Rgb reacting{148, 103, 189};  ///< ring: the walker is swerving (ground truth)
  Rgb robot{25, 25, 25};
  Rgb text{30, 33, 38};
  Rgb nav_layer{200, 0, 200};    ///< the planner's costmap layer, blended by cost (navigation)
  Rgb nav_path{20, 20, 20};      ///< the robot's path so far
  Rgb nav_rollout{255, 140, 0};  ///< the planner's chosen rollout
  Rgb goal{214, 39, 40};         ///< the robot's goal (a ring with a cross)
};

/// Navigation overlay (issue 12): what the planner saw and chose at one frame. Given to
/// FrameRenderer::render, it is drawn into the map (the layer under the people, the path and rollout over
/// them, the goal) and explained in the panel's legend.
struct NavOverlay {
  std::vector<Eigen::Vector2d> path;        ///< m, robot positions so far
  std::vector<predictor::Pose2> rollout;    ///< the chosen rollout's poses (empty: none chosen)
  std::optional<predictor::Costmap> layer;  ///< the planner's layer (none for lidar_only)
  std::string status;  ///< one line for the panel (the planner, the robot's speed, how the episode ends)
};

struct RenderDef {
  int width = 1920;                 ///< px
  int height = 1080;                ///< px
  double view_half_size_m = 0.0;    ///< m, half side of a square view centred on the robot; 0 = whole world
  int trail_frames = 12;            ///< past positions drawn behind each person (frames)
  bool show_visible_region = true;  ///< fill the polygon of the LiDAR's ray end points
  bool show_rays = false;           ///< draw every ray (slower, busier)
  bool show_hits = true;            ///< dots where rays end on an obstacle or a person
  bool show_costmap = false;        ///< translucent layer: max over predictions of cost x Gaussian
  /// Ellipses and costmap from Prediction::shape (the paper's fused Gaussian patch, ~0.5 m sigma) when
  /// true; from Prediction::cov (what predictor::rasterize uses: where the obstacle is believed to be) when
  /// false.
  bool ellipse_from_shape = false;
  double cost_min =
      predictor::PredictorDef{}.cost_min;  ///< lowest cost of the colour scale (the predictor's cost_min)
  double costmap_resolution_m = 0.04;      ///< m per costmap cell
  bool show_estimates = true;  ///< this frame's raw estimates (needs diagnostics): + kept, x cleared
  bool show_support = true;    ///< thin line from each prediction to the people supporting it
  bool show_labels = true;     ///< cost value next to each prediction, id next to each person
  bool show_panel = true;      ///< side panel with title, counts, legend and colour bar
  std::string title = "crowdsight";
  std::string subtitle;  ///< e.g. scenario and seed; shown under the title
  Palette palette;
};

/// A BGR image, row-major, 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgr;
  Rgb at(int x, int y) const;
  bool operator==(const Image&) const = default;
};

/// Renders frames of one episode. Feed frames in time order: trails remember past positions.
class FrameRenderer {
 public:
  FrameRenderer(const sim::Scenario& scenario, std::vector<sim::Obstacle> obstacles, RenderDef def = {});
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;
  FrameRenderer& operator=(FrameRenderer&&) noexcept;

  /// Draw `frame` with the predictor's output. `diagnostics` may be null (no raw estimates drawn); `nav`
  /// may be null (no navigation overlay, no goal, no navigation entries in the legend).
  Image render(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
               const predictor::FrameDiagnostics* diagnostics = nullptr, const NavOverlay* nav = nullptr);

  /// Update the trails with `frame` without drawing (for skipping ahead cheaply).
  void remember(const sim::Frame& frame);

  /// Pixel (x right, y down) of a world point (m) in the last rendered view.
  std::array<double, 2> to_pixel(double x, double y) const;
  /// Pixels per metre of the last rendered view.
  double pixels_per_metre() const;
  void clear_trails();
  const RenderDef& def() const;
  /// An independent copy (same trails): render() of the copy draws exactly what this one would, so
  /// frames can be drawn in parallel from copies taken in time order.
  FrameRenderer clone() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Encode as PNG and write atomically. Throws std::runtime_error on failure.
void write_png(const std::string& path, const Image& image);
/// Encode as PNG into memory (for the HTML report's data URIs).
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace crowdsight::eval

// Recorded pedestrian datasets: the BIWI "ewap" format (obsmat.txt, H.txt, map.png) and plain CSV
// tracks. load_scenario() resolves a scenario's `dataset:` through load_dataset(), so every verb
// (validate, run, batch, replay) sees the recorded people and the map; the PNG map is decoded with
// libpng (read_png_gray).
//
// ewap conventions (verified on seq_eth, see eval/README.md "Replaying real pedestrians"):
//   obsmat.txt  rows `frame id pos_x pos_z pos_y v_x v_z v_y` (metres, m/s; z unused), t = frame / fps
//   H.txt       3x3, image -> world: [x, y, w]^T = H [row, col, 1]^T, then divide by w
//   map.png     8-bit gray, value > threshold = obstacle
#pragma once

#include <crowdsight/sim/scenario.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crowdsight::sim {

/// Image <-> world homography in the ewap convention (image point = (row, col)).
class Homography {
 public:
  Homography();
  /// `image_to_world` maps [row, col, 1] to homogeneous world coordinates. Throws std::invalid_argument
  /// if it is singular.
  explicit Homography(const Eigen::Matrix3d& image_to_world);

  Vec2 to_world(double row, double col) const;  ///< m
  Vec2 to_image(const Vec2& world) const;       ///< (row, col), pixels
  const Eigen::Matrix3d& matrix() const { return h_; }

 private:
  Eigen::Matrix3d h_, inv_;
};

/// Read a 3x3 whitespace-separated matrix. Throws InputError naming file:line.
Homography read_homography(const std::string& path);

/// Read an ewap obsmat.txt: one sample per row, grouped per id, sorted by time (t = frame / frame_rate).
/// Velocities come from the file. Throws InputError naming file:line for malformed rows.
std::vector<RecordedTrack> read_ewap_obsmat(const std::string& path, double frame_rate = 15.0);

/// How fast a recording's frame numbers run, judged from its velocity columns.
struct FrameRateFit {
  double rate = 0.0;  ///< Hz, least-squares frames per second (0: nothing to fit)
  double median_ratio =
      0;  ///< median over samples of (displacement speed at `rate`) / (velocity-column speed)
  std::int64_t pairs = 0;  ///< samples used: inside a track, velocity-column speed >= 0.2 m/s
};

/// Fit the frame rate of tracks whose sample times are frame numbers (read_ewap_obsmat(path, 1.0)).
/// ewap velocities are central differences, so for every inner sample i of a track
/// a = |v_i| (frame_i+1 - frame_i-1) (metres the velocity column predicts per frame/s) and
/// b = |p_i+1 - p_i-1| (metres moved); b = a / rate in the least-squares sense gives
/// rate = sum(a^2) / sum(a b). Exactly 15 on seq_eth.
FrameRateFit fit_frame_rate(const std::vector<RecordedTrack>& tracks_in_frames);

/// Displacement and velocity columns may disagree by this fraction at the chosen frame rate (10 %).
inline constexpr double kFrameRateTolerance = 0.10;

/// Read a CSV of tracks with a header naming the columns `t,id,x,y` and optionally `vx,vy` (any order;
/// extra columns are ignored; `time` is accepted for `t`, so `crowdsight run`'s tracks.csv reads). Missing
/// velocities are filled by fill_velocities(). Throws InputError.
std::vector<RecordedTrack> read_tracks_csv(const std::string& path);

/// Velocities by finite differences: central inside a track, one-sided at its ends, zero for a
/// single-sample track.
void fill_velocities(RecordedTrack& track);

/// Position and velocity of a track at time t, linearly interpolated between samples (velocity
/// interpolated too). Returns false before the first or after the last sample.
bool sample_track(const RecordedTrack& track, double t, Vec2& position, Vec2& velocity);

/// An 8-bit gray image, row-major (pixel (row, col) at pixels[row * cols + col]).
struct GrayImage {
  int rows = 0;
  int cols = 0;
  std::vector<std::uint8_t> pixels;
};

/// Largest map accepted: pixels per side and in all.
inline constexpr std::uint32_t kMaxMapSide = 20000;
inline constexpr std::uint64_t kMaxMapPixels = 50'000'000;

/// Decode a PNG held in memory with libpng (any bit depth, palette, interlacing; colour -> max
/// channel, alpha ignored). `name` is used in messages. Throws InputError.
GrayImage decode_png_gray(const std::uint8_t* data, std::size_t size, const std::string& name);

/// decode_png_gray of a file. Throws InputError naming the file.
GrayImage read_png_gray(const std::string& path);

/// How an obstacle image becomes static geometry.
struct MapImportDef {
  int threshold = 127;  ///< pixels with value > threshold are obstacles
  int block_px = 2;     ///< occupancy is taken per block of block_px x block_px pixels (any pixel set)
};

/// An axis-aligned rectangle of image pixels: rows [row, row + rows), cols [col, col + cols).
struct PixelRect {
  int row = 0, col = 0, rows = 0, cols = 0;
};

/// Occupied blocks merged into rectangles: horizontal runs per block row, extended downwards while
/// the next block row has the identical run. Every occupied pixel is covered; no free block is.
std::vector<PixelRect> merge_occupied(const GrayImage& image, const MapImportDef& def = {});

/// Connected components (8-neighbourhood) of the occupied blocks: a label per block (row-major,
/// -1 = free), numbered in scan order; `count` receives their number.
std::vector<int> label_components(const GrayImage& image, const MapImportDef& def, int& count);

/// Each merged rectangle mapped through H to a convex quadrilateral (polygon ObstacleDef, CCW), with
/// ObstacleDef::group = its connected component: one map object is one obstacle for scoring, in convex
/// parts for Box2D. Parts of a component are consecutive, components in scan order.
/// Pixel centres sit at integer (row, col), so a rectangle spans [row - 0.5, row + rows - 0.5].
std::vector<ObstacleDef> obstacles_from_image(const GrayImage& image, const Homography& h,
                                              const MapImportDef& def = {});

/// Grey-level statistics of a map image.
struct MapLevels {
  int levels = 0;             ///< distinct values
  int low = 0, high = 0;      ///< the two commonest values
  double other_fraction = 0;  ///< fraction of pixels at any other value (anti-aliasing, or a photograph)
};
MapLevels map_levels(const GrayImage& image);

/// A map without an explicit threshold must be two-level: at most this fraction of its pixels off the
/// two commonest values (seq_eth: 23 anti-aliased pixels of 307,200).
inline constexpr double kMapOtherLevelsMax = 0.01;

/// The map image an ewap dataset uses: DatasetDef::map, else path/map.png; "" for csv or map: none.
std::string dataset_map_path(const DatasetDef& def);

/// Load the scenario's dataset: recorded tracks (shifted so DatasetDef::start is t = 0, with the
/// person radius), obstacles from `map` (may be null: no map) appended to scenario.obstacles, the
/// bounds (auto_bounds) and the duration (whole_recording). Re-validates the scenario (e.g. a robot
/// pose inside the map's walls) and throws InputError listing the problems. Sets dataset.resolved.
void load_dataset(Scenario& scenario, const GrayImage* map);

/// load_dataset with the ewap map decoded by read_png_gray: map.png when present (an explicit
/// DatasetDef::map must exist). load_scenario() calls this.
void load_dataset(Scenario& scenario);

}  // namespace crowdsight::sim

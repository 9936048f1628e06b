// Stage 7 — costmap: rasterise predictions into a grid in nav2's cost convention and write it as a ROS
// map_server pair (PGM + YAML).
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace crowdsight::predictor {

/// nav2 cost values (nav2_costmap_2d/cost_values.hpp).
inline constexpr std::uint8_t kCostFree = 0;
inline constexpr std::uint8_t kCostInscribed = 253;
inline constexpr std::uint8_t kCostLethal = 254;
inline constexpr std::uint8_t kCostUnknown = 255;

struct CostmapDef {
  double resolution = 0.05;   ///< m per cell
  int width = 200;            ///< cells along x
  int height = 200;           ///< cells along y
  double origin_x = -5.0;     ///< m, world x of the lower-left corner of cell (0, 0)
  double origin_y = -5.0;     ///< m, world y of the lower-left corner of cell (0, 0)
  double cutoff_sigma = 3.0;  ///< Mahalanobis radius beyond which a prediction adds nothing
  /// m, radius of the predicted entity's footprint (a person's 0.2 m; 0 = the pre-v2 point Gaussian). The
  /// Gaussian of the mean's uncertainty is evaluated at the footprint disc's nearest point to the cell
  /// centre: full cost inside the disc, the uncertainty's fall-off outside it (issue 11).
  double footprint_radius_m = 0.2;
  /// m, isotropic standard deviation added to every prediction's covariance when rasterising (issue 11): the
  /// position error of a people-as-sensors estimate beyond the filter's own uncertainty (`cov`, 4–5 cm after
  /// fusion). 0.1 m = the mean error of correct predictions on paper.yaml (agent 0.118 m, obstacle 0.074 m,
  /// README); 0 = the filter covariance alone (pre-v2). Measured in predictor/README.md's choices table.
  double error_sigma_m = 0.1;
  /// Support confidence (issue 11): each prediction's value is multiplied by the probability that it is right
  /// given its support, support_confidence(): 1 - single_support_wrong / n_eff, n_eff = max(people,
  /// sqrt(frames)) — the measured wrong share of first confirmations falls as 1/people and about as
  /// 1/sqrt(frames) (predictor/README.md). false = every prediction at its full cost (pre-v2).
  bool support_confidence = true;
  /// Share of obstacles supported by one person in one frame that are wrong (0..1): the law's one constant,
  /// measured on first confirmations (paper.yaml, seeds 0-79: 24-25 %, predictor/README.md).
  double single_support_wrong = 0.25;
  /// Rasterise unconfirmed obstacles too (Prediction::confirmed false: not yet corroborated, not output as
  /// predictions), at their support confidence; false = skip them (the costmap shows confirmed ones only).
  bool include_unconfirmed = true;
  /// Draw each prediction where its witnesses put it (issue 11, "fusion loses recall"): the rasteriser adds
  /// Prediction::spread (the mean outer product of the fused estimates' offsets from the mean) to the
  /// covariance. The filter covariance shrinks as estimates arrive (4-5 cm) while correct estimates of one
  /// entity lie 0.3-0.5 m apart (predictor/README.md), so a fused obstacle was drawn smaller than the
  /// evidence for it. Measured from the obstacle's own estimates: no constant. false = cov + error sigma
  /// only.
  bool draw_spread = true;
  double lethal_value =
      0.95;  ///< value (Gaussian peak-normalised mass x cost) at or above which a cell is lethal
  std::uint8_t fill = kCostFree;  ///< cost of cells no prediction touches (kCostUnknown for "no information")

  /// A rolling window: moves the origin so that world point (x, y) (m) lies at the grid's centre (call it
  /// every frame with the robot's position before rasterising).
  void centre_on(double x, double y) {
    origin_x = x - 0.5 * width * resolution;
    origin_y = y - 0.5 * height * resolution;
  }
};

/// Probability that prediction p is right given its support (CostmapDef::support_confidence):
/// clamp(1 - single_support_wrong / n_eff, 0, 1), n_eff = max(people, sqrt(frames)), people =
/// max(1, |supporting_tracks|), frames = max(1, support_frames). 1 when support_confidence is off.
double support_confidence(const Prediction& p, const CostmapDef& def);

/// Row-major grid, row 0 = lowest y (ROS OccupancyGrid order).
struct Costmap {
  CostmapDef def;
  std::vector<std::uint8_t> cells;
  /// Cost of cell (col, row); no bounds check (cell_of() gives valid indices).
  std::uint8_t at(int col, int row) const { return cells[static_cast<std::size_t>(row) * def.width + col]; }
  /// The cell holding world point (x, y) (m; a cell holds [origin + k * resolution, origin + (k + 1) *
  /// resolution)): false, and col / row untouched, for a point off the grid.
  bool cell_of(double x, double y, int& col, int& row) const {
    const double c = std::floor((x - def.origin_x) / def.resolution);
    const double r = std::floor((y - def.origin_y) / def.resolution);
    if (!(c >= 0 && c < def.width && r >= 0 && r < def.height)) return false;  // NaN is off the grid too
    col = static_cast<int>(c);
    row = static_cast<int>(r);
    return true;
  }
  /// Cost at world point (x, y) (m); `off_grid` for a point outside the grid.
  std::uint8_t cost_at(double x, double y, std::uint8_t off_grid = kCostUnknown) const {
    int col = 0, row = 0;
    return cell_of(x, y, col, row) ? at(col, row) : off_grid;
  }
};

/// Maps a value v in [0, 1] to a nav2 cost: v >= lethal_value -> 254; otherwise round(v * 252) clamped to
/// [0, 252] (253 "inscribed" is reserved for robot-footprint inflation, which is not the predictor's job).
std::uint8_t value_to_cost(double v, double lethal_value);

/// value(cell centre q) = max over predictions of cost * support_confidence * exp(-0.5 * d^T S^-1 d),
/// S = cov + error_sigma_m^2 I (+ Prediction::spread with draw_spread; unconfirmed predictions skipped unless
/// include_unconfirmed),
/// d = (q - mean) shrunk
/// towards the mean by the footprint: d = (q - mean) * max(0, 1 - footprint_radius_m / |q - mean|) (the
/// vector from the footprint disc's nearest point to q; 0 inside the disc). For an isotropic cov this is the
/// max of the Gaussian over the disc (the disc "convolved" with the uncertainty by a max). Cells keep `fill`
/// where no prediction reaches (Mahalanobis distance of the shrunk d > cutoff_sigma). Predictions with a
/// non-positive-definite or non-finite covariance are skipped. Throws std::invalid_argument for a def with
/// non-positive size or resolution.
Costmap rasterize(std::span<const Prediction> predictions, const CostmapDef& def);
/// The same into `out`, reusing its storage (for callers that rasterize every frame).
void rasterize_into(std::span<const Prediction> predictions, const CostmapDef& def, Costmap& out);

/// ROS OccupancyGrid value (0..100, -1 unknown) of a nav2 cost byte, chosen so that nav2's static layer
/// (costmap_2d, trinary_costmap: false, lethal_cost_threshold 100) maps it back to about the same cost:
/// 255 (unknown) -> -1, 254 (lethal) -> 100, c <= 253 -> min(99, round(c * 100 / 253)).
std::int8_t cost_to_occupancy(std::uint8_t cost);

/// How write_map_server encodes occupancy as PGM grey levels (map_server's YAML fields).
struct MapServerEncoding {
  const char* mode;        ///< "scale" (graded 0..100) or "trinary" (free / occupied / unknown)
  double free_thresh;      ///< map_server: occ < free_thresh -> 0
  double occupied_thresh;  ///< map_server: occ > occupied_thresh -> 100
};
/// Maps without unknown cells: scale mode, graded. A PGM has no alpha, and in scale mode only alpha says
/// "unknown", so maps with unknown cells (CostmapDef::fill = kCostUnknown) use trinary mode: occupancy
/// >= 50 -> occupied, < 50 -> free, -1 -> unknown (grey 205, as map_saver writes).
inline constexpr MapServerEncoding kMapServerScale{"scale", 0.001, 0.999};
inline constexpr MapServerEncoding kMapServerTrinary{"trinary", 0.196, 0.65};

/// PGM grey level of an occupancy (0..100, -1) under an encoding, negate: 0 (dark = occupied):
/// the level that map_server reads back as `occupancy` (scale) or as its class (trinary).
std::uint8_t occupancy_to_pixel(int occupancy, const MapServerEncoding& enc);

/// Writes <base>.pgm (binary P5, top row = highest y, grey = occupancy_to_pixel(cost_to_occupancy(cost)),
/// so high cost is dark) and <base>.yaml (image, mode, resolution, origin, negate: 0, occupied_thresh,
/// free_thresh) for ROS map_server (nav2_map_server's map_io rules: occ = (255 - p) / 255, then the
/// thresholds; scale: rint((occ - free) / (occupied - free) * 100)). Each file is written to a temporary
/// name in the same directory and renamed into place. Throws std::runtime_error.
void write_map_server(const Costmap& map, const std::string& base);

}  // namespace crowdsight::predictor

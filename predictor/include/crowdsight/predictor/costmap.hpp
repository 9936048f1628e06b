// Stage 7 — costmap: rasterise predictions into a grid in nav2's cost convention and write it as a ROS
// map_server pair (PGM + YAML).
#pragma once

#include <crowdsight/predictor/types.hpp>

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
  double lethal_value =
      0.95;  ///< value (Gaussian peak-normalised mass x cost) at or above which a cell is lethal
  std::uint8_t fill = kCostFree;  ///< cost of cells no prediction touches (kCostUnknown for "no information")
};

/// Row-major grid, row 0 = lowest y (ROS OccupancyGrid order).
struct Costmap {
  CostmapDef def;
  std::vector<std::uint8_t> cells;
  std::uint8_t at(int col, int row) const { return cells[static_cast<std::size_t>(row) * def.width + col]; }
};

/// Maps a value v in [0, 1] to a nav2 cost: v >= lethal_value -> 254; otherwise round(v * 252) clamped to
/// [0, 252] (253 "inscribed" is reserved for robot-footprint inflation, which is not the predictor's job).
std::uint8_t value_to_cost(double v, double lethal_value);

/// value(cell centre) = max over predictions of cost * exp(-0.5 * d^T cov^-1 d); cells keep `fill` where no
/// prediction reaches (Mahalanobis distance > cutoff_sigma). Predictions with a non-positive-definite or
/// non-finite covariance are skipped. Throws std::invalid_argument for a def with non-positive size or
/// resolution.
Costmap rasterize(std::span<const Prediction> predictions, const CostmapDef& def);
/// The same into `out`, reusing its storage (for callers that rasterize every frame).
void rasterize_into(std::span<const Prediction> predictions, const CostmapDef& def, Costmap& out);

/// Writes <base>.pgm (binary P5, top row = highest y, pixel = nav2 cost byte) and <base>.yaml (image,
/// resolution, origin, negate: 0, occupied_thresh, free_thresh, mode: raw) for ROS map_server. Each file is
/// written to a temporary name in the same directory and renamed into place. Throws std::runtime_error.
void write_map_server(const Costmap& map, const std::string& base);

}  // namespace crowdsight::predictor

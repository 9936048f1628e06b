// The LiDAR-only baseline: a memory grid of what the robot's own LiDAR has seen occupied, cleared
// by later rays passing through. See eval/README.md section 6.
#pragma once

#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/types.hpp>
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace crowdsight::eval {

struct LidarMemoryDef {
  double cell = 0.2;         ///< m, grid cell size
  double free_margin = 0.1;  ///< m, a ray clears cells up to this distance before its endpoint
  double forget_s = 5.0;     ///< s, occupancy score: freshness 1 - age / forget_s (README section 10)
};

class LidarMemoryBaseline {
 public:
  LidarMemoryBaseline(const sim::Bounds& bounds, double range_max, const LidarMemoryDef& def = {});
  /// Integrate one scan and return the remembered occupied cells within range_max of the robot. `hits`
  /// (ground truth, per ray, or empty) only labels which person a cell's last endpoint hit: a returned
  /// cell's `supporting_tracks` is that person (empty otherwise), for the scorer's Self and own-evidence
  /// rules (eval/README.md sections 3, 4, 10); it changes nothing the memory marks or scores.
  const std::vector<predictor::Prediction>& update(double time, const predictor::Pose2& robot,
                                                   const predictor::Scan& scan,
                                                   std::span<const sim::RayHit> hits = {});

  /// Occupancy score of every cell of `window` (row-major, nav2 byte): round(254 (1 - a / forget_s))
  /// for a remembered occupied cell last hit `a` seconds before `time`, else 0. With `exclude_person`
  /// >= 0, the cells whose last endpoint hit that person score 0 (section 10, own evidence). With
  /// `past_only`, so do the cells the scan of `time` itself hit (a = 0): what the memory adds about hidden
  /// space is what it saw before (section 10); a planner's layer (past_only = false) keeps them.
  void scores(const predictor::CostmapDef& window, double time, std::vector<std::uint8_t>& out,
              int exclude_person = -1, bool past_only = false) const;
  const LidarMemoryDef& def() const { return def_; }

 private:
  int cell_index(double x, double y) const;  ///< -1 outside the grid
  LidarMemoryDef def_;
  double range_max_;
  double x0_, y0_;
  int nx_, ny_;
  std::vector<std::uint64_t> id_;          ///< 0 = free, else the id given when the cell became occupied
  std::vector<double> since_;              ///< s, time the cell became occupied
  std::vector<double> last_hit_;           ///< s, last time a ray endpoint fell in the cell
  std::vector<std::int32_t> last_person_;  ///< person the last endpoint hit (ground truth), -1 = none
  std::vector<double> cos_, sin_;          ///< per-ray direction cache
  double cached_angle_ = 0.0, cached_inc_ = 0.0;
  std::uint64_t next_id_ = 1;
  std::vector<predictor::Prediction> out_;
};

}  // namespace crowdsight::eval

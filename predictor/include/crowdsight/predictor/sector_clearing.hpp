// Stage 4 — sensor-based clearing: per-sector mean ranges, the circular 3-sector dynamic threshold, and the
// keep rule d >= Threshold[sector(theta)] and d < MAXRAY.
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <vector>

namespace crowdsight::predictor {

/// Why a scan cannot be used for clearing.
enum class ScanStatus { Ok, Empty, BadGeometry, WrongSize };

/// Geometry checks: non-empty, finite angle_min, finite angle_increment != 0, |increment| * rays <= 2 pi
/// (+1e-6), finite range_max > 0, and ranges.size() == expected_rays when expected_rays > 0.
ScanStatus check_scan(const Scan& scan, int expected_rays = 0);

/// Sector index (0..sectors-1) of a robot-frame bearing: sector i covers [i, i+1) * 2 pi / sectors after
/// wrapping the bearing to [0, 2 pi).
int sector_of(double bearing, int sectors);

/// Per-sector data of one scan.
struct SectorThresholds {
  double range_max = 0.0;         ///< m, MAXRAY
  std::vector<double> ray;        ///< m, Ray[i] = mean range of the rays in sector i
  std::vector<double> threshold;  ///< m, (Ray[i-1] + Ray[i] + Ray[i+1]) / 3, circular
  std::vector<int> ray_count;     ///< rays that fell into sector i
};

/// Computes Ray[] and Threshold[] for a scan that passed check_scan. Ranges that are NaN or negative are
/// ignored; +inf and values above range_max count as range_max ("no hit"). A sector with no usable ray
/// gets Ray = 0 (no evidence of free space: nothing is cleared because of it).
void compute_sector_thresholds(const Scan& scan, int sectors, SectorThresholds& out);

/// Keep rule for a world-frame point: d = |p - robot|, bearing = atan2(p - robot) - robot.yaw.
bool clearing_keeps(const SectorThresholds& st, const Pose2& robot, const Eigen::Vector2d& p);

}  // namespace crowdsight::predictor

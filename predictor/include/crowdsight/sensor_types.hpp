// What a robot's sensors report: its pose, one planar LiDAR sweep and the tracked people. The
// simulator produces these and the predictor consumes them; neither knows the other. Header-only
// (target crowdsight::sensor_types, Eigen only), installed with the predictor.
// World frame: x right, y up, metres; angles in radians, counter-clockwise from +x; times in seconds.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace crowdsight {

/// Planar pose of the robot (world frame). The predictor casts the scan's rays from (x, y): pass the
/// LiDAR's pose, not the base's, when the LiDAR is mounted off the robot's origin.
struct Pose2 {
  double x = 0.0;    ///< m, the LiDAR's position (origin of the scan's rays)
  double y = 0.0;    ///< m
  double yaw = 0.0;  ///< rad, heading of the LiDAR's zero angle
};

/// One person reported by the tracker at this frame. Only visible people are reported.
struct Track {
  int id = -1;                                         ///< stable across frames while tracked
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, world frame
};

/// One planar LiDAR sweep. Ray i has bearing angle_min + i*angle_increment in the robot frame.
/// A ray that hit nothing reports range_max (or more, or +inf: read as range_max). A driver that reports
/// "nothing within range" as 0 must map it to +inf first: 0 is read as no measurement (is_return), and the
/// predictor cannot clear space it has no measurement of.
struct Scan {
  double angle_min = 0.0;        ///< rad, robot frame
  double angle_increment = 0.0;  ///< rad
  double range_min = 0.0;        ///< m, rays below it (and 0, negative or NaN rays) are not returns
  /// m. Set it to your LiDAR's: longer rays are read as range_max, and clearing drops every estimate at or
  /// beyond range_max from the robot, so the 3 m default (the simulator's LiDAR) limits the predictor to 3 m.
  double range_max = 3.0;
  std::vector<float> ranges;  ///< m

  /// Ray i is a measurement: not NaN, > 0 and >= range_min. A 0 or a value below range_min (a driver's
  /// error or no-echo code) says nothing: it is not a wall at the sensor.
  bool is_return(std::size_t i) const {
    const float r = ranges[i];
    return r > 0.0f && r >= range_min;  // false for NaN
  }
};

}  // namespace crowdsight

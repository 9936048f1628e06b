// What a robot's sensors report: its pose, one planar LiDAR sweep and the tracked people. The
// simulator produces these and the predictor consumes them; neither knows the other. Header-only
// (target crowdsight::sensor_types, Eigen only), installed with the predictor.
// World frame: x right, y up, metres; angles in radians, counter-clockwise from +x; times in seconds.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace crowdsight {

/// Planar pose of the robot (world frame).
struct Pose2 {
  double x = 0.0;    ///< m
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
/// A ray that hit nothing reports range_max (or more, or +inf: read as range_max).
struct Scan {
  double angle_min = 0.0;        ///< rad, robot frame
  double angle_increment = 0.0;  ///< rad
  double range_min = 0.0;        ///< m, rays below it (and 0, negative or NaN rays) are not returns
  double range_max = 3.0;        ///< m
  std::vector<float> ranges;     ///< m

  /// Ray i is a measurement: not NaN, > 0 and >= range_min. Drivers report 0 or values below range_min
  /// for "no return"; such a ray says nothing, it does not see a wall at the sensor.
  bool is_return(std::size_t i) const {
    const float r = ranges[i];
    return r > 0.0f && r >= range_min;  // false for NaN
  }
};

}  // namespace crowdsight

// The shadow test: is a point hidden from one LiDAR scan? See eval/README.md section 3.
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>

namespace crowdsight::eval {

/// Index of the ray (nearest by bearing) that looks through `p` from `robot`, or -1 when no ray of
/// the scan looks there (a scan narrower than 360°, or an empty scan).
int ray_through(const predictor::Pose2& robot, const predictor::Scan& scan, const Eigen::Vector2d& p);

/// True when `p` is beyond range, outside the scan's field of view, or strictly beyond the return of
/// the ray through it. A ray reporting range_max hit nothing: it sees up to range_max.
bool point_hidden(const predictor::Pose2& robot, const predictor::Scan& scan, const Eigen::Vector2d& p);

}  // namespace crowdsight::eval

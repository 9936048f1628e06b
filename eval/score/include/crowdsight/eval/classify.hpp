// Scoring one prediction against the ground truth of one frame: error, class, distance band.
// See eval/README.md section 3.
#pragma once

#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/types.hpp>

#include <array>
#include <string_view>

namespace crowdsight::eval {

/// Protocol v2 classes (eval/README.md section 3). Self: on a supporting person, in view or not.
enum class PredClass : std::uint8_t { Agent = 0, Obstacle = 1, Incorrect = 2, Unseen = 3, Self = 4 };
inline constexpr int kClassCount = 5;
inline constexpr std::array<std::string_view, kClassCount> kClassNames{"agent", "obstacle", "incorrect",
                                                                       "unseen", "self"};
/// The two readings of Unseen: strict (the nearest entity is hidden) and location (the mean is).
enum class Reading : std::uint8_t { Strict = 0, Location = 1 };
inline constexpr std::array<std::string_view, 2> kReadingNames{"strict", "location"};
/// The reading of the paper comparison (README section 3: "Headline reading").
inline constexpr Reading kHeadlineReading = Reading::Location;

/// Number of in-range bands (max_range / band_width); band index == band_count() means beyond range.
int band_count(const EvalDef& def);
/// Band index of a distance from the robot: floor(d / width) for d < max_range, the last band for
/// d == max_range, band_count(def) ("beyond") for d > max_range.
int band_of(double distance, const EvalDef& def);
/// "0.0-0.5" ... or ">3.0".
std::string band_label(int band, const EvalDef& def);

struct Score {
  PredClass cls = PredClass::Incorrect;           ///< strict reading
  PredClass cls_location = PredClass::Incorrect;  ///< location reading
  bool shadow = false;                            ///< the mean is hidden from the frame's scan
  double error = 0.0;                             ///< m, to the nearest entity's surface
  double distance = 0.0;                          ///< m, from the robot
  int band = 0;
  EntityRef entity;  ///< nearest entity
  PredClass in(Reading r) const { return r == Reading::Strict ? cls : cls_location; }
};

/// Classify a prediction at `frame` (rules in README section 3).
Score score_prediction(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles,
                       const predictor::Prediction& prediction, const EvalDef& def);

}  // namespace crowdsight::eval

// The `navigation` object of summary.json as a JSON value (navigation.cpp builds it, summary.cpp places
// it). Private to eval/score: nlohmann-json stays out of the public headers.
#pragma once

#include <crowdsight/eval/navigation.hpp>

#include <nlohmann/json.hpp>

namespace crowdsight::eval {

/// {variant -> {episodes, metric means, ci95}, paired_predictor_minus_lidar_only,
/// paired_oracle_minus_lidar_only} (eval/README.md, Navigation).
nlohmann::ordered_json navigation_object(const NavResults& r);

}  // namespace crowdsight::eval

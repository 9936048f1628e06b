// Stage 6 — decay, memory and cost of fused obstacles.
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/types.hpp>

namespace crowdsight::predictor {

/// Cost of an obstacle expected to be occupied at absolute time `timestamp`, seen at `now` (ours; the
/// paper only says cost is inversely related to the timestamp and saturates at 1 and 0.1):
///   tau = timestamp - now >= 0 (occupied in the future): 1 - (1 - cost_min) * min(tau / cost_horizon_s, 1)
///   tau < 0 (occupancy time passed, age = -tau):         1 - (1 - cost_min) * min(age / cost_decay_s, 1)
/// With enable_decay = false the cost is fixed at 1. Always in [cost_min, 1].
double occupancy_cost(double timestamp, double now, const PredictorDef& def);

/// True if the prediction's last support is more than retention_s before now (never, if !enable_decay or
/// retain_until_cleared).
bool is_expired(const Prediction& p, double now, const PredictorDef& def);

}  // namespace crowdsight::predictor

#include <crowdsight/predictor/cost.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::predictor {

double occupancy_cost(double timestamp, double now, const PredictorDef& def) {
  if (!def.enable_decay) return 1.0;
  const double tau = timestamp - now;
  const double span = tau >= 0.0 ? def.cost_horizon_s : def.cost_decay_s;
  const double frac = span > 0.0 ? std::min(std::fabs(tau) / span, 1.0) : (tau == 0.0 ? 0.0 : 1.0);
  const double cost = 1.0 - (1.0 - def.cost_min) * frac;
  return std::clamp(cost, def.cost_min, 1.0);
}

bool is_expired(const Prediction& p, double now, const PredictorDef& def) {
  return def.enable_decay && !def.retain_until_cleared &&
         longer_than(now - p.last_support, def.retention_s, def.clock_tolerance_s);
}

}  // namespace crowdsight::predictor

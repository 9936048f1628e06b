// PredictorDef's valid ranges (one list for check() and the scenario loader) and its check.
#include <crowdsight/predictor/predictor_def.hpp>

#include <cstdio>

namespace crowdsight::predictor {

namespace {

using D = PredictorDef;

// Ranges: what the pipeline is defined for (a positive window, at least 3 sectors, c1 > 1 so that the
// timestamp scale stays positive, ...), with upper bounds that only catch typos.
const RealField kReal[] = {
    {"window_s", &D::window_s, 0.0, 60.0, true},
    {"trigger_mean_turn_rad", &D::trigger_mean_turn_rad, 0.0, 3.2},
    {"trigger_max_turn_rad", &D::trigger_max_turn_rad, 0.0, 3.2},
    {"reference_step_s", &D::reference_step_s, 0.0, 10.0},
    {"min_speed_mps", &D::min_speed_mps, 0.0, 20.0},
    {"max_sample_gap_s", &D::max_sample_gap_s, 0.0, 60.0, true},
    {"clock_tolerance_s", &D::clock_tolerance_s, 0.0, 1.0},
    {"obstacle_clearance_m", &D::obstacle_clearance_m, 0.0, 10.0, true},
    {"epsilon", &D::epsilon, 0.0, 1.0, true},
    {"max_reaction_range_m", &D::max_reaction_range_m, 0.0, 100.0},
    {"shape_floor_m2", &D::shape_floor_m2, 0.0, 10.0, true},
    {"gate_radius_m", &D::gate_radius_m, 0.0, 100.0, true},
    {"gate_probability", &D::gate_probability, 0.0, 0.999999, true},
    {"c1", &D::c1, 1.0, 100.0, true},
    {"c2", &D::c2, 0.0, 100.0},
    {"process_noise", &D::process_noise, 0.0, 100.0},
    {"measurement_time_var_s2", &D::measurement_time_var_s2, 0.0, 1e4, true},
    {"measurement_shape_var", &D::measurement_shape_var, 0.0, 1e4, true},
    {"retention_s", &D::retention_s, 0.0, 1e6},
    {"cost_horizon_s", &D::cost_horizon_s, 0.0, 1e6, true},
    {"cost_min", &D::cost_min, 0.0, 1.0},
    {"cost_decay_s", &D::cost_decay_s, 0.0, 1e6, true},
    {"explain_person_radius_m", &D::explain_person_radius_m, 0.0, 10.0},
    {"explain_margin_m", &D::explain_margin_m, -10.0, 10.0},
    {"footprint_radius_m", &D::footprint_radius_m, 0.0, 10.0},
    {"cause_range_m", &D::cause_range_m, 0.0, 100.0},
    {"cause_lateral_m", &D::cause_lateral_m, 0.0, 100.0},
    {"recovery_tolerance_rad", &D::recovery_tolerance_rad, 0.0, 3.2},
    {"reaction_time_s", &D::reaction_time_s, 0.0, 100.0},
};
const IntField kInt[] = {
    {"sector_count", &D::sector_count, 3, 3600},
    {"scan_rays", &D::scan_rays, 0, 100000},
    {"max_predictions", &D::max_predictions, 1, 10000000},
    {"confirm_min_people", &D::confirm_min_people, 0, 1000},
    {"confirm_min_frames", &D::confirm_min_frames, 0, 100000},
};

using VS = VelocitySource;
const std::pair<const char*, VS> kVelocitySource[] = {{"current", VS::Current},
                                                      {"previous", VS::Previous},
                                                      {"window_mean", VS::WindowMean},
                                                      {"window_start", VS::WindowStart}};
const std::pair<const char*, TurnSource> kTurnSource[] = {{"step", TurnSource::Step},
                                                          {"window", TurnSource::Window}};
const std::pair<const char*, ShapeOrientation> kShapeOrientation[] = {{"paper", ShapeOrientation::Paper},
                                                                      {"motion", ShapeOrientation::Motion}};
const std::pair<const char*, SideEstimates> kSideEstimates[] = {{"both", SideEstimates::Both},
                                                                {"turned_away", SideEstimates::TurnedAway},
                                                                {"turn_centre", SideEstimates::TurnCentre}};
const std::pair<const char*, RecentlySeen> kRecentlySeen[] = {
    {"fuse", RecentlySeen::Fuse}, {"alone", RecentlySeen::Alone}, {"drop", RecentlySeen::Drop}};

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::span<const RealField> real_fields() {
  return kReal;
}
std::span<const IntField> int_fields() {
  return kInt;
}
EnumNames<VelocitySource> velocity_source_names() {
  return kVelocitySource;
}
EnumNames<TurnSource> turn_source_names() {
  return kTurnSource;
}
EnumNames<ShapeOrientation> shape_orientation_names() {
  return kShapeOrientation;
}
EnumNames<SideEstimates> side_estimates_names() {
  return kSideEstimates;
}
EnumNames<RecentlySeen> recently_seen_names() {
  return kRecentlySeen;
}

std::vector<DefProblem> check(const PredictorDef& d) {
  std::vector<DefProblem> out;
  for (const RealField& f : real_fields()) {
    const double v = d.*f.member;
    if ((f.strict_lo ? !(v > f.lo) : !(v >= f.lo)) || !(v <= f.hi))
      out.push_back({f.key, "value " + g(v) + " is out of range " + (f.strict_lo ? "(" : "[") + g(f.lo) +
                                ", " + g(f.hi) + "]"});
  }
  for (const IntField& f : int_fields()) {
    const int v = d.*f.member;
    if (v < f.lo || v > f.hi)
      out.push_back({f.key, "value " + std::to_string(v) + " is out of range [" + std::to_string(f.lo) +
                                ", " + std::to_string(f.hi) + "]"});
  }
  const auto enum_in = [&out]<class E>(const char* key, E v, EnumNames<E> names) {
    for (const auto& n : names)
      if (n.second == v) return;
    out.push_back({key, "value " + std::to_string(static_cast<int>(v)) + " is not one of its names"});
  };
  enum_in("velocity_source", d.velocity_source, velocity_source_names());
  enum_in("front_turn_source", d.front_turn_source, turn_source_names());
  enum_in("shape_orientation", d.shape_orientation, shape_orientation_names());
  enum_in("side_estimates", d.side_estimates, side_estimates_names());
  enum_in("recently_seen", d.recently_seen, recently_seen_names());
  if (d.trigger_max_turn_rad < d.trigger_mean_turn_rad)
    out.push_back(
        {"trigger_max_turn_rad", "must be >= trigger_mean_turn_rad (" + g(d.trigger_mean_turn_rad) + ")"});
  return out;
}

}  // namespace crowdsight::predictor

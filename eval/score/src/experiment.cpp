// The `predictor:` and `eval:` sections of an experiment file, parsed through the scenario loader.
#include <crowdsight/eval/experiment.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace crowdsight::eval {

namespace {

constexpr double kMaxEvalRange = 1000.0;  ///< m
constexpr int kMaxEvalBands = 200;
constexpr long long kMaxEvalCells = 4000000;  ///< cells of the per-frame occupancy grid

void read_predictor(sim::SectionReader& m, predictor::PredictorDef& d) {
  // `preset: paper | v2` first (issue 11); keys given beside it override the preset.
  m.get_choice("preset", d, {{"paper", predictor::PredictorDef::paper()}, {"v2", predictor::PredictorDef{}}});
  m.get("explain_visible", d.explain_visible);
  m.get("side_over_window", d.side_over_window);
  m.get("explain_visible_cause", d.explain_visible_cause);
  m.get("explain_robot_cause", d.explain_robot_cause);
  m.get("explain_own_shadow", d.explain_own_shadow);
  m.get("explain_supporter_overlap", d.explain_supporter_overlap);
  m.get("gate_mahalanobis", d.gate_mahalanobis);
  m.get("single_support_window_retention", d.single_support_window_retention);
  m.get("persistent_clearing_mean_ray", d.persistent_clearing_mean_ray);
  m.get("fresh_occupancy_time", d.fresh_occupancy_time);
  m.get("output_recent_support", d.output_recent_support);
  m.get("retain_until_cleared", d.retain_until_cleared);
  m.get("ignore_recovery", d.ignore_recovery);
  m.get("persistent_clearing", d.persistent_clearing);
  m.get_choice("side_estimates", d.side_estimates, predictor::side_estimates_names());
  m.get_choice("recently_seen", d.recently_seen, predictor::recently_seen_names());
  m.get_choice("shape_orientation", d.shape_orientation, predictor::shape_orientation_names());
  m.get("enable_front", d.enable_front);
  m.get("enable_side", d.enable_side);
  m.get("enable_clearing", d.enable_clearing);
  m.get("enable_fusion", d.enable_fusion);
  m.get("enable_decay", d.enable_decay);
  m.get_choice("velocity_source", d.velocity_source, predictor::velocity_source_names());
  m.get("moving_window_start", d.moving_window_start);
  m.get("trigger_span_steps", d.trigger_span_steps);
  m.get_choice("front_turn_source", d.front_turn_source, predictor::turn_source_names());
  // The numeric fields with their ranges, and the cross-field rules, from the predictor's own list
  // (predictor_def.hpp): one place says what a PredictorDef may hold.
  for (const auto& f : predictor::real_fields()) m.get_in(f.key, d.*f.member, f.lo, f.hi, f.strict_lo);
  for (const auto& f : predictor::int_fields()) m.get_in(f.key, d.*f.member, f.lo, f.hi);
  for (const auto& p : predictor::check(d)) m.error(p.field, p.message);
}

/// `eval:` (scenarios/README.md). `range_given` tells whether range_m was set (else lidar.range_max).
void read_eval(sim::SectionReader& m, EvalDef& d, bool& range_given) {
  range_given = m.get_in("range_m", d.max_range, 0.0, kMaxEvalRange, true);
  m.get_in("band_width_m", d.band_width, 0.0, kMaxEvalRange, true);
  m.get_in("correct_radius_m", d.correct_radius, 0.0, 100.0, true);
  m.get("include_boundary", d.include_boundary);
  m.get_in("cell_m", d.cell, 0.01, 10.0);
}

/// `costmap:` (scenarios/README.md): how predictions are drawn into the costmap (predictor/costmap.hpp); the
/// window and resolution are the caller's (the evaluator's grid, the navigation layer).
void read_costmap(sim::SectionReader& m, predictor::CostmapDef& d) {
  m.get_in("footprint_radius_m", d.footprint_radius_m, 0.0, 10.0);
  m.get_in("error_sigma_m", d.error_sigma_m, 0.0, 10.0);
  m.get_in("cutoff_sigma", d.cutoff_sigma, 0.0, 100.0, true);
  m.get_in("lethal_value", d.lethal_value, 0.0, 1.0, true);
  m.get("support_confidence", d.support_confidence);
  m.get_in("single_support_wrong", d.single_support_wrong, 0.0, 1.0);
  m.get("include_unconfirmed", d.include_unconfirmed);
  m.get("draw_spread", d.draw_spread);
}

/// Checks that need the scenario: the range default and the sizes it implies.
void finish_eval(Experiment& x, bool range_given, int line_band, int line_cell,
                 std::vector<sim::Diagnostic>& ds) {
  EvalDef& d = x.eval;
  if (!range_given) d.max_range = x.scenario.lidar.range_max;
  const std::string& file = x.scenario.path.empty() ? std::string("<scenario>") : x.scenario.path;
  const double bands = std::ceil(d.max_range / d.band_width - 1e-9);
  if (bands > kMaxEvalBands)
    ds.push_back({file, line_band, "eval.band_width_m",
                  "range_m / band_width_m gives " + std::to_string(static_cast<long long>(bands)) +
                      " distance bands; at most " + std::to_string(kMaxEvalBands) + " are allowed"});
  const double side = 2.0 * d.max_range / d.cell;
  if (side * side > static_cast<double>(kMaxEvalCells))
    ds.push_back({file, line_cell, "eval.cell_m",
                  "a " + std::to_string(static_cast<long long>(std::ceil(side))) + " x " +
                      std::to_string(static_cast<long long>(std::ceil(side))) +
                      " grid per frame is too fine (at most " + std::to_string(kMaxEvalCells) +
                      " cells); use a larger cell_m or a smaller range_m"});
}

struct Lines {
  bool range_given = false;
  int band = 0, cell = 0;
};

sim::SectionParsers sections(Experiment& out, Lines& lines) {
  sim::SectionParsers p;
  p.push_back({"predictor", [&out](sim::SectionReader& r) { read_predictor(r, out.predictor); }});
  p.push_back({"costmap", [&out](sim::SectionReader& r) { read_costmap(r, out.costmap); }});
  p.push_back({"eval", [&out, &lines](sim::SectionReader& r) {
                 read_eval(r, out.eval, lines.range_given);
                 lines.band = r.line("band_width_m");
                 lines.cell = r.line("cell_m");
               }});
  return p;
}

std::vector<sim::Diagnostic> finish(std::vector<sim::Diagnostic> ds, Experiment& x, const Lines& lines) {
  if (ds.empty()) finish_eval(x, lines.range_given, lines.band, lines.cell, ds);
  return ds;
}

}  // namespace

std::vector<sim::Diagnostic> check_experiment_text(const std::string& yaml_text, const std::string& file,
                                                   Experiment* out) {
  Experiment x;
  Lines lines;
  auto ds = finish(sim::check_scenario_text(yaml_text, file, &x.scenario, sections(x, lines)), x, lines);
  if (ds.empty() && out) *out = std::move(x);
  return ds;
}

std::vector<sim::Diagnostic> check_experiment_file(const std::string& path, Experiment* out,
                                                   const sim::Overrides& overrides) {
  Experiment x;
  Lines lines;
  auto ds = sim::check_scenario_file(path, &x.scenario, sections(x, lines), overrides);
  if (ds.empty()) {  // the eval: section's cross-key checks, blamed on a --set like the loader's
    ds = finish(std::move(ds), x, lines);
    sim::blame_overrides(ds, overrides);
  }
  if (ds.empty() && out) *out = std::move(x);
  return ds;
}

Experiment parse_experiment(const std::string& yaml_text, const std::string& file, bool load_data) {
  Experiment x;
  Lines lines;
  auto ds =
      finish(sim::check_scenario_text(yaml_text, file, &x.scenario, sections(x, lines), load_data), x, lines);
  if (!ds.empty()) throw sim::InputError(std::move(ds));
  return x;
}

Experiment load_experiment(const std::string& path, const sim::Overrides& overrides) {
  Experiment x;
  auto ds = check_experiment_file(path, &x, overrides);
  if (!ds.empty()) throw sim::InputError(std::move(ds));
  return x;
}

predictor::PredictorDef load_predictor_params(const std::string& path, std::string* note,
                                              predictor::CostmapDef* costmap) {
  predictor::PredictorDef d;
  sim::SectionParsers p;
  p.push_back({"predictor", [&d](sim::SectionReader& r) { read_predictor(r, d); }, true});
  if (costmap)
    p.push_back({"costmap", [costmap](sim::SectionReader& r) { read_costmap(r, *costmap); }, false});
  std::vector<std::string> defaulted;
  bool scenario = false;
  auto ds = sim::read_sections_file(path, p, &defaulted, &scenario);  // a scenario without it: the defaults
  if (!ds.empty()) throw sim::InputError(std::move(ds));
  if (scenario) {
    // A scenario: the whole file is checked as `crowdsight validate` would (its dataset: is not loaded;
    // only the predictor: section is used), so a typo elsewhere in it is not silently ignored.
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    (void)parse_experiment(text.str(), path, /*load_data=*/false);
  }
  if (note && !defaulted.empty())
    *note = path + ": a scenario without a predictor: section; using the default predictor parameters";
  return d;
}

}  // namespace crowdsight::eval

// An experiment file: a scenario (sim), the predictor's parameters and the evaluation settings,
// read from one YAML file by the one scenario loader (sim/scenario_loader.hpp). The simulator
// parses its own sections; the `predictor:` and `eval:` sections are parsed here, the only place
// that knows all three structs.
#pragma once

#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <string>
#include <vector>

namespace crowdsight::eval {

struct Experiment {
  sim::Scenario scenario;             ///< every section the simulator reads
  predictor::PredictorDef predictor;  ///< the `predictor:` section (defaults when absent)
  predictor::CostmapDef
      costmap;   ///< the `costmap:` section: how predictions are drawn (defaults when absent)
  EvalDef eval;  ///< the `eval:` section (defaults when absent; range_m defaults to lidar.range_max)
};

/// Parse and validate an experiment file. Throws sim::InputError listing every problem found.
/// `overrides` (`--set`, sim/scenario_loader.hpp) are applied to the file before it is read.
Experiment load_experiment(const std::string& path, const sim::Overrides& overrides = {});
/// Parse and validate YAML text; `file` is used in messages. Throws sim::InputError. With `load_data`
/// false a `dataset:` is left unresolved: adjust it, then call sim::load_dataset (sim/dataset.hpp).
Experiment parse_experiment(const std::string& yaml_text, const std::string& file, bool load_data = true);
/// Like load_experiment but returns every problem instead of throwing (`crowdsight validate`).
std::vector<sim::Diagnostic> check_experiment_file(const std::string& path, Experiment* out = nullptr,
                                                   const sim::Overrides& overrides = {});
std::vector<sim::Diagnostic> check_experiment_text(const std::string& yaml_text, const std::string& file,
                                                   Experiment* out = nullptr);

/// Read only the `predictor:` section of a YAML file (an experiment, or a parameter file holding just
/// that section), with the same checks as in an experiment. Throws sim::InputError. A scenario (it has
/// world: or dataset:) is checked whole, as an experiment (without loading its dataset:), so a typo
/// anywhere in it is an error; without a predictor: section it gives the defaults, and `*note` (if
/// given) says so. With `costmap`, the file's `costmap:` section (optional, also in a parameter file) is
/// read into it too; without, a parameter file may not hold one.
predictor::PredictorDef load_predictor_params(const std::string& path, std::string* note = nullptr,
                                              predictor::CostmapDef* costmap = nullptr);

}  // namespace crowdsight::eval

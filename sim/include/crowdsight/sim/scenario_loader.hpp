// The one place scenarios are read from YAML. Unknown keys, wrong types, non-finite numbers and
// impossible geometry are reported as `file:line: key: message`, all of them in one pass.
#pragma once

#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <string>
#include <vector>

namespace crowdsight::sim {

/// Parse and validate `path`. Throws InputError listing every problem found.
Scenario load_scenario(const std::string& path);

/// Parse and validate YAML text; `file` is used in messages. Throws InputError. With `load_data`
/// false a `dataset:` is left unresolved: adjust it, then call load_dataset (dataset.hpp).
Scenario parse_scenario(const std::string& yaml_text, const std::string& file, bool load_data = true);

/// Like load_scenario but returns every problem instead of throwing (for `crowdsight validate`).
/// `out` receives the scenario when the returned list is empty.
std::vector<Diagnostic> check_scenario_file(const std::string& path, Scenario* out = nullptr);

/// Read only the `predictor:` mapping of a YAML file (a scenario or a parameter file holding just
/// that section), with the same checks as in a scenario. Throws InputError.
predictor::PredictorDef load_predictor_params(const std::string& path);

/// Semantic checks on an already-built scenario (also used for scenarios built in code).
std::vector<Diagnostic> validate_scenario(const Scenario& scenario);

}  // namespace crowdsight::sim

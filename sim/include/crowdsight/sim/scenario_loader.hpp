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

/// Parse and validate YAML text; `file` is used in messages. Throws InputError.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file);

/// Like load_scenario but returns every problem instead of throwing (for `crowdsight validate`).
/// `out` receives the scenario when the returned list is empty.
std::vector<Diagnostic> check_scenario_file(const std::string& path, Scenario* out = nullptr);

/// Read only the `predictor:` mapping of a YAML file (a scenario or a parameter file holding just
/// that section), with the same checks as in a scenario. Throws InputError. A scenario (it has world:
/// or dataset:) without a predictor: section gives the defaults, and `*note` (if given) says so.
predictor::PredictorDef load_predictor_params(const std::string& path, std::string* note = nullptr);

/// Semantic checks on an already-built scenario (also used for scenarios built in code).
std::vector<Diagnostic> validate_scenario(const Scenario& scenario);

}  // namespace crowdsight::sim

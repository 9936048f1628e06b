// The options every measurement tool of tools/diag shares (SCENARIO, --seeds, --first-seed, --set) and the
// one way they load the scenario: bad input exits 2 with the option, or the file, line and key, named.
#pragma once

#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

namespace crowdsight::diag {

struct ScenarioOptions {
  std::string path;                     ///< the scenario YAML
  int seeds = 80;                       ///< number of seeds
  std::uint64_t first_seed = 0;         ///< first seed
  std::vector<std::string> sets;        ///< KEY=VALUE overrides, as in crowdsight batch
  CLI::Option* seeds_option = nullptr;  ///< --seeds, for a tool that requires it
};

inline void add_scenario_options(CLI::App& app, ScenarioOptions& o,
                                 const std::string& scenario_help = "scenario YAML",
                                 const std::string& seeds_help = "number of seeds") {
  app.add_option("SCENARIO", o.path, scenario_help)->required()->check(CLI::ExistingFile);
  o.seeds_option = app.add_option("--seeds", o.seeds, seeds_help)->check(CLI::Range(1, 100000));
  app.add_option("--first-seed", o.first_seed, "first seed");
  app.add_option("--set", o.sets, "KEY=VALUE override, as in crowdsight batch");
}

/// Parses the command line: nothing to go on, else the exit code (0 after --help, 2 for a bad option).
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

/// The scenario with its --set overrides, or nothing (the message printed) for bad input.
inline std::optional<eval::Experiment> load(const ScenarioOptions& o) {
  try {
    sim::Overrides overrides;
    for (const auto& t : o.sets) overrides.push_back(sim::parse_override(t));
    return eval::load_experiment(o.path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return std::nullopt;
  }
}

}  // namespace crowdsight::diag

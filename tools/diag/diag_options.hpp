// The options every measurement tool of tools/diag shares (SCENARIO, --seeds, --first-seed, --set) and the
// one way they load the scenario (bad input exits 2 with the option, or the file, line and key, named) and
// pick the batch's own variants.
#pragma once

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace crowdsight::diag {

struct ScenarioOptions {
  std::string path;                     ///< the scenario YAML
  int seeds = 80;                       ///< number of seeds
  std::uint64_t first_seed = 0;         ///< first seed
  std::vector<std::string> sets;        ///< KEY=VALUE overrides, as in crowdsight batch
  CLI::Option* seeds_option = nullptr;  ///< --seeds, for a tool that requires it

  /// The k-th seed of the run (0 <= k < seeds).
  std::uint64_t seed(int k) const { return first_seed + static_cast<std::uint64_t>(k); }
  /// "seeds S-E", for the tools' report headings.
  std::string seed_range() const {
    return "seeds " + std::to_string(first_seed) + "-" + std::to_string(seed(seeds - 1));
  }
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

/// Parses the command line and loads the scenario: the experiment, or the exit code to return (0 after
/// --help, 2 for a bad option or bad input, the message printed).
inline std::variant<int, eval::Experiment> start(CLI::App& app, int argc, char** argv,
                                                 const ScenarioOptions& o) {
  if (const auto rc = parse(app, argc, argv)) return *rc;
  std::optional<eval::Experiment> ex = load(o);
  if (!ex) return 2;
  return std::move(*ex);
}

/// The batch's own variants (eval::make_variants of the experiment, no ablations) named in `names`, in that
/// order; nothing (the message printed, naming `tool`) when the batch does not define them in that order.
inline std::optional<std::vector<eval::Variant>> batch_variants(const eval::Experiment& ex,
                                                                const std::vector<std::string>& names,
                                                                const char* tool) {
  std::vector<eval::Variant> variants = eval::make_variants(ex.predictor, false, ex.costmap);
  std::erase_if(variants, [&](const eval::Variant& v) {
    return std::find(names.begin(), names.end(), v.name) == names.end();
  });
  bool same = variants.size() == names.size();
  for (std::size_t i = 0; same && i < names.size(); ++i) same = variants[i].name == names[i];
  if (!same) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::fprintf(stderr, "%s: the batch's variants are not %s\n", tool, list.c_str());
    return std::nullopt;
  }
  return variants;
}

}  // namespace crowdsight::diag

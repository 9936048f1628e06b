// crowdsight validate FILE...: report every problem in each scenario, exit 2 if any.
#include "commands.hpp"

#include <crowdsight/eval/experiment.hpp>

#include <iostream>
#include <memory>

namespace crowdsight::cli {

void add_validate(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd =
      app.add_subcommand("validate", "Check scenario files; print every problem as file:line: key: message");
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_option("FILE", *files, "Scenario YAML file(s)")->required();
  cmd->add_option("--set", *sets,
                  "KEY=VALUE: check as if written in every file (walker.model=orca); repeatable");
  cmd->callback([files, sets] {
    sim::Overrides overrides;
    for (const auto& t : *sets) overrides.push_back(sim::parse_override(t));
    std::size_t problems = 0;
    for (const auto& f : *files) {
      eval::Experiment x;  // the simulator's sections, predictor: and eval:
      const auto ds = eval::check_experiment_file(f, &x, overrides);
      const sim::Scenario& s = x.scenario;
      for (const auto& d : ds) std::cerr << d.str() << "\n";
      problems += ds.size();
      if (ds.empty()) {
        std::cout << f << ": ok (" << s.obstacles.size() << " authored obstacles, " << s.people.size()
                  << " authored people, " << s.duration << " s)\n";
        if (const auto w = sim::identical_seeds_warning(s); !w.empty())
          std::cerr << f << ": warning: " << w << "\n";
      }
    }
    if (problems) {
      std::cerr << problems << " problem" << (problems == 1 ? "" : "s") << " found\n";
      throw CLI::RuntimeError(kBadInput);
    }
  });
}

}  // namespace crowdsight::cli

// crowdsight validate FILE...: report every problem in each scenario, exit 2 if any.
#include "commands.hpp"

#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/sim/episode.hpp>

#include <cmath>
#include <cstdio>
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
      if (ds.empty() && s.dataset.format == sim::DatasetFormat::None) {
        // Build the world of the scenario's own seed: what only placement finds (500 random obstacles in
        // a small room) is reported here rather than by the first run. Other seeds may still fail.
        try {
          sim::Episode episode(s, s.seed);
          if (s.robot.has_goal) {
            const double route =
                eval::route_for(s, episode.world().obstacles()).distance(sim::Vec2(s.robot.x, s.robot.y));
            if (!std::isfinite(route))
              std::cerr << f << ":" << s.robot.goal_line
                        << ": robot.goal: warning: the static obstacles of seed " << s.seed
                        << " leave no path from the robot's start to its goal (walled off?)\n";
            else if (s.duration < route / s.robot.v_max) {
              char msg[256];
              std::snprintf(
                  msg, sizeof msg,
                  "%g s is less than the %.1f s the robot needs for its %.1f m route (seed %llu) at "
                  "v_max: every episode ends in a timeout",
                  s.duration, route / s.robot.v_max, route, static_cast<unsigned long long>(s.seed));
              std::cerr << f << ": duration: warning: " << msg << "\n";
            }
          }
        } catch (const sim::InputError& e) {
          for (auto d : e.diagnostics()) {
            d.message += " (building seed " + std::to_string(s.seed) + "; other seeds draw other layouts)";
            std::cerr << d.str() << "\n";
            ++problems;
          }
          continue;
        }
      }
      if (ds.empty()) {
        std::cout << f << ": ok (" << s.obstacles.size() << " authored obstacles, " << s.people.size()
                  << " authored people, " << s.duration << " s)\n";
        if (const auto w = sim::identical_seeds_warning(s); !w.empty())
          std::cerr << f << ": warning: " << w << "\n";
        if (const auto w = sim::no_walkers_warning(s); !w.empty())
          std::cerr << f << ": warning: " << w << "\n";
        if (const auto w = sim::fixed_robot_warning(s); !w.empty())
          std::cerr << f << (s.robot.line > 0 ? ":" + std::to_string(s.robot.line) : "") << ": warning: " << w
                    << "\n";
      }
    }
    if (problems) {
      std::cerr << eval::counted(problems, "problem", "problems") << " found\n";
      throw CLI::RuntimeError(kBadInput);
    }
  });
}

}  // namespace crowdsight::cli

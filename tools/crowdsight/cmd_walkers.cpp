// crowdsight walkers DATASET SCENARIO... [--models M,...] [--seeds N] --out DIR: simulated walkers
// against recorded people — speed, turning angle per 0.4 s, nearest-neighbour distance and obstacle
// distance at swerve onset; KS and Wasserstein-1 per pair (eval/README.md).
#include "commands.hpp"

#include <crowdsight/eval/motion_plots.hpp>
#include <crowdsight/eval/motion_report.hpp>

#include <iostream>
#include <memory>

namespace crowdsight::cli {

void add_walkers(CLI::App& app, int argc, char** argv) {
  auto o = std::make_shared<eval::WalkerCheckOptions>();
  for (int i = 0; i < argc; ++i) o->command_line += (i ? " " : "") + std::string(argv[i]);
  auto* cmd = app.add_subcommand("walkers",
                                 "Compare simulated walkers with recorded people (speed, turning, "
                                 "neighbour and obstacle distances; KS and Wasserstein-1)");
  cmd->add_option("DATASET", o->dataset, "Recorded people: ewap directory or tracks CSV")->required();
  cmd->add_option("SCENARIO", o->scenarios, "Scenario YAML files to simulate")->required();
  cmd->add_option("--models", o->models, "Walker models to run each scenario with (default: the scenario's)")
      ->delimiter(',')
      ->check(CLI::IsMember({"reactive", "social_force", "orca"}));
  cmd->add_option("--seeds", o->seeds, "Seeds per scenario and model")->check(positive_integer());
  cmd->add_option("--first-seed", o->first_seed, "First seed")->check(non_negative_integer());
  cmd->add_option("--jobs,-j", o->jobs, "Threads (0 = all cores; results do not depend on it)");
  cmd->add_option("--out,-o", o->out_dir, "Output directory")->required();
  cmd->callback([o] {
    const eval::WalkerCheckResult r = eval::run_walker_check(*o);
    const std::string md = eval::write_walker_check(r, *o);
    eval::write_walker_plots(o->out_dir, r, md);
    std::cout << md;
    std::cerr << "crowdsight walkers: " << o->out_dir << "/{table.md,summary.json,report.html,plots/}\n";
  });
}

}  // namespace crowdsight::cli

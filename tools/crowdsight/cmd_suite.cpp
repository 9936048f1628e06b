// crowdsight suite FILE... --seeds N --out DIR: one batch per scenario (DIR/<name>/, each resumable
// like batch), then DIR/comparison.md + comparison.json across them (eval/suite.hpp).
#include "commands.hpp"

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/eval/suite.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

namespace crowdsight::cli {

void add_suite(CLI::App& app, int argc, char** argv) {
  struct Options {
    std::vector<std::string> files;
    std::int64_t seeds = 80;
    std::int64_t first_seed = 0;
    int jobs = 0;
    bool no_ablations = false, no_progress = false;
    std::string out = "out/suite";
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "suite", "Batch several scenarios and compare every variant and baseline across them (comparison.md)");
  cmd->add_option("FILE", o->files, "Scenario YAML files")->required();
  cmd->add_option("--seeds", o->seeds, "Number of seeds per scenario")->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "First seed")->capture_default_str();
  cmd->add_option("--jobs,-j", o->jobs, "Parallel seeds (0 = all cores)")->capture_default_str();
  cmd->add_flag("--no-ablations", o->no_ablations, "Only the full predictor and the baselines");
  cmd->add_option("--out,-o", o->out, "Output directory: one folder per scenario + comparison.md")
      ->capture_default_str();
  cmd->add_flag("--no-progress", o->no_progress, "Do not print progress lines");
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  cmd->callback([o, command] {
    if (o->seeds < 1) throw sim::InputError(sim::Diagnostic{"--seeds", 0, "", "must be >= 1"});
    if (o->first_seed < 0) throw sim::InputError(sim::Diagnostic{"--first-seed", 0, "", "must be >= 0"});
    std::vector<std::string> dirs;
    std::set<std::string> names;
    for (std::size_t i = 0; i < o->files.size(); ++i) {
      const auto& f = o->files[i];
      if (!std::filesystem::is_regular_file(f))
        throw sim::InputError(sim::Diagnostic{f, 0, "", "no such scenario file"});
      std::string name = std::filesystem::path(f).stem().string();
      if (!names.insert(name).second)
        throw sim::InputError(sim::Diagnostic{f, 0, "", "two scenarios named '" + name + "' in one suite"});
      std::cerr << "[suite] " << (i + 1) << "/" << o->files.size() << " " << f << "\n";
      eval::BatchOptions b;
      b.scenario_path = f;
      b.seeds = o->seeds;
      b.first_seed = static_cast<std::uint64_t>(o->first_seed);
      b.jobs = o->jobs;
      b.ablations = !o->no_ablations;
      b.progress = !o->no_progress;
      b.out_dir = (std::filesystem::path(o->out) / name).string();
      b.command_line = command;
      const auto done = eval::run_batch(b, std::cerr);
      eval::ReportDef report;
      report.scenario_path = f;
      eval::write_report(done.out_dir, report);
      dirs.push_back(done.out_dir);
    }
    eval::write_suite_comparison(dirs, o->out);
    std::cerr << "[suite] comparison " << (std::filesystem::path(o->out) / "comparison.md").string() << "\n";
  });
}

}  // namespace crowdsight::cli

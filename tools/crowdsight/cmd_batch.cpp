// crowdsight batch FILE --seeds N: every predictor variant over N seeds, table + CSVs in --out.
#include "commands.hpp"

#include <crowdsight/sim/atomic_file.hpp>

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <iostream>
#include <memory>

namespace crowdsight::cli {

namespace {
std::string joined_command(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}
}  // namespace

void add_batch(CLI::App& app, int argc, char** argv) {
  auto o = std::make_shared<eval::BatchOptions>();
  auto shard = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  // Plain flags (CLI11 prints "!--no-x" and "--x{false}" names as "--x{false}" in --help).
  struct Flags {
    bool ablations = false, no_ablations = false, no_progress = false;
  };
  auto flags = std::make_shared<Flags>();
  auto* cmd =
      app.add_subcommand("batch", "Evaluate the predictor (and its ablations) over many seeds of a scenario");
  cmd->add_option("FILE", o->scenario_path, "Scenario YAML file")->required();
  cmd->add_option("--seeds", o->seeds, "Number of seeds")->capture_default_str()->check(positive_integer());
  cmd->add_option("--first-seed", o->first_seed, "First seed")
      ->capture_default_str()
      ->check(non_negative_integer());
  cmd->add_option("--jobs,-j", o->jobs, "Parallel seeds (0 = all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--shard", *shard, "k/N: run only the seeds first+i with i mod N == k (0 <= k < N)");
  auto* with = cmd->add_flag("--ablations", flags->ablations,
                             "Also run no_clearing/no_fusion/no_decay/front_only/side_only (the default)");
  cmd->add_flag("--no-ablations", flags->no_ablations,
                "Skip the ablations (no_clearing, no_fusion, ...); the baselines, the paper pipeline and the "
                "oracles still run")
      ->excludes(with);
  cmd->add_option("--out,-o", o->out_dir, "Output directory (default out/<scenario name>)");
  cmd->add_flag("--no-progress", flags->no_progress, "Do not print the progress line");
  cmd->add_option(
      "--set", *sets,
      "KEY=VALUE: set a scenario value as if written in the file (walker.model=orca); repeatable");
  const std::string command = joined_command(argc, argv);
  cmd->callback([o, shard, sets, flags, command] {
    sim::set_interrupt_note("finished seeds are kept: rerun the same command to resume");
    for (const auto& t : *sets) o->overrides.push_back(sim::parse_override(t));
    o->ablations = !flags->no_ablations;
    o->progress = !flags->no_progress;
    if (!shard->empty()) {
      const auto slash = shard->find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no /");
        std::size_t a = 0, b = 0;
        o->shard_k = std::stoi(shard->substr(0, slash), &a);
        o->shard_n = std::stoi(shard->substr(slash + 1), &b);
        if (a != slash || b != shard->size() - slash - 1) throw std::invalid_argument("junk");
      } catch (const std::exception&) {
        throw sim::InputError(sim::Diagnostic{"--shard", 0, "", "expected k/N, got '" + *shard + "'"});
      }
    }
    if (!o->out_dir.empty()) check_out_dir(o->out_dir);
    o->command_line = command;
    const auto done = eval::run_batch(*o, std::cerr);
    eval::ReportDef report;  // plots + report.html (eval/render_report.hpp)
    report.scenario_path = o->scenario_path;
    report.overrides = o->overrides;
    std::cerr << "[batch] report " << eval::write_report(done.out_dir, report) << "\n";
  });
}

}  // namespace crowdsight::cli

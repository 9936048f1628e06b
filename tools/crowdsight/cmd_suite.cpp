// crowdsight suite FILE... --seeds N --out DIR: one batch per scenario (DIR/<name>/, each resumable
// like batch), then DIR/comparison.md + comparison.json across them (eval/suite.hpp).
// --walker-models a,b: every scenario once per walker model (DIR/<name>/<model>/, walker.model set
// like --set); --set KEY=VALUE applies to every scenario (sim/scenario_loader.hpp).
#include "commands.hpp"

#include <crowdsight/sim/atomic_file.hpp>

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/eval/suite.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <algorithm>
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
    std::vector<std::string> sets;
    std::string walker_models;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "suite", "Batch several scenarios and compare every variant and baseline across them (comparison.md)");
  cmd->add_option("FILE", o->files, "Scenario YAML files")->required();
  cmd->add_option("--seeds", o->seeds, "Number of seeds per scenario")
      ->capture_default_str()
      ->check(positive_integer());
  cmd->add_option("--first-seed", o->first_seed, "First seed")
      ->capture_default_str()
      ->check(non_negative_integer());
  cmd->add_option("--jobs,-j", o->jobs, "Parallel seeds (0 = all cores)")->capture_default_str();
  cmd->add_flag("--no-ablations", o->no_ablations,
                "Skip the ablations (no_clearing, no_fusion, ...); the baselines, the paper pipeline and the "
                "oracles still run");
  cmd->add_option("--out,-o", o->out, "Output directory: one folder per scenario + comparison.md")
      ->capture_default_str();
  cmd->add_flag("--no-progress", o->no_progress, "Do not print progress lines");
  cmd->add_option("--set", o->sets, "KEY=VALUE: set a scenario value in every file (walker.route=astar)");
  cmd->add_option("--walker-models", o->walker_models,
                  "Comma-separated walker models (reactive,social_force,orca): run every scenario with each "
                  "(walker.model), output DIR/<scenario>/<model>/, compared per model in comparison.md");
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  cmd->callback([o, command] {
    sim::set_interrupt_note("finished seeds are kept: rerun the same command to resume");
    if (o->seeds < 1) throw sim::InputError(sim::Diagnostic{"--seeds", 0, "", "must be >= 1"});
    if (o->first_seed < 0) throw sim::InputError(sim::Diagnostic{"--first-seed", 0, "", "must be >= 0"});
    check_out_dir(o->out);  // a file given as --out: bad input before any batch runs
    sim::Overrides sets;
    for (const auto& t : o->sets) sets.push_back(sim::parse_override(t));
    std::vector<std::string> models;  // "" = the file's own walker model
    if (o->walker_models.empty()) models.push_back("");
    for (std::size_t a = 0; !o->walker_models.empty();) {
      const auto b = o->walker_models.find(',', a);
      std::string m = o->walker_models.substr(a, b == std::string::npos ? b : b - a);
      m.erase(0, m.find_first_not_of(' '));  // "reactive, orca": names without the spaces
      m.erase(m.find_last_not_of(' ') + 1);
      if (m.empty() || std::find(models.begin(), models.end(), m) != models.end())
        throw sim::InputError(sim::Diagnostic{"--walker-models", 0, "",
                                              (m.empty() ? "empty name in '" : "a model twice in '") +
                                                  o->walker_models +
                                                  "' (expected e.g. reactive,social_force,orca)"});
      models.push_back(m);
      if (b == std::string::npos) break;
      a = b + 1;
    }
    auto overrides_for = [&](const std::string& model) {
      sim::Overrides ov = sets;
      if (!model.empty()) ov.push_back({"walker.model", model, "--walker-models " + model});
      return ov;
    };
    std::set<std::string> names;
    std::vector<sim::Diagnostic> problems;  // every file and model checked before any batch runs
    for (const auto& f : o->files) {
      if (!std::filesystem::is_regular_file(f)) {
        problems.push_back({f, 0, "", "no such scenario file"});
        continue;
      }
      const std::string name = std::filesystem::path(f).stem().string();
      if (!names.insert(name).second)
        problems.push_back({f, 0, "", "two scenarios named '" + name + "' in one suite"});
      for (const auto& m : models)
        for (auto& d : eval::check_experiment_file(f, nullptr, overrides_for(m)))
          if (std::find_if(problems.begin(), problems.end(),
                           [&](const sim::Diagnostic& p) { return p.str() == d.str(); }) == problems.end())
            problems.push_back(std::move(d));
    }
    if (!problems.empty()) throw sim::InputError(std::move(problems));
    std::vector<eval::SuiteEntry> entries;
    const std::size_t total = o->files.size() * models.size();
    for (std::size_t i = 0; i < total; ++i) {
      const auto& f = o->files[i / models.size()];
      const auto& model = models[i % models.size()];
      const std::string name = std::filesystem::path(f).stem().string();
      std::cerr << "[suite] " << (i + 1) << "/" << total << " " << f
                << (model.empty() ? std::string() : " walker.model=" + model) << "\n";
      eval::BatchOptions b;
      b.scenario_path = f;
      b.overrides = overrides_for(model);
      b.seeds = o->seeds;
      b.first_seed = static_cast<std::uint64_t>(o->first_seed);
      b.jobs = o->jobs;
      b.ablations = !o->no_ablations;
      b.progress = !o->no_progress;
      b.out_dir = (model.empty() ? std::filesystem::path(o->out) / name
                                 : std::filesystem::path(o->out) / name / model)
                      .string();
      b.command_line = command;
      const auto done = eval::run_batch(b, std::cerr);
      eval::ReportDef report;
      report.scenario_path = f;
      report.overrides = b.overrides;
      eval::write_report(done.out_dir, report);
      entries.push_back({done.out_dir, model});
    }
    eval::write_suite_comparison(entries, o->out);
    std::cerr << "[suite] comparison " << (std::filesystem::path(o->out) / "comparison.md").string() << "\n";
  });
}

}  // namespace crowdsight::cli

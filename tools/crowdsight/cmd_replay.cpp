// crowdsight replay DATASET --robot X,Y[,YAW_DEG] [--robot ...] --out DIR
// DATASET: an ewap directory (obsmat.txt, H.txt, map.png), a tracks CSV (t,id,x,y[,vx,vy]) or a
// scenario YAML with a dataset: section (its lidar/tracker/predictor settings apply). Recorded people
// move as kinematic discs, the virtual robot's LiDAR and tracker work as in simulation, and every
// predictor variant is scored with the batch protocol: same summary.json / table.md / CSVs as batch,
// with "seed" = robot pose index. Without --robot: --poses N (default 3) chosen from the data
// (eval::choose_poses), or a scenario YAML's own pose.
#include "commands.hpp"

#include <crowdsight/eval/replay.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace crowdsight::cli {

namespace {
struct ReplayCli {
  std::string dataset, out;
  std::vector<std::string> robots;
  bool no_ablations = false;
  int jobs = 0;
  double duration = 0.0;
  double frame_rate = 0.0;
  int poses = 0;
  std::string command_line;
};

eval::ReplayPose parse_pose(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    char* end = nullptr;
    const double d = std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0' || !std::isfinite(d))
      throw sim::InputError(sim::Diagnostic{"--robot", 0, s, "expected X,Y or X,Y,YAW_DEG"});
    v.push_back(d);
  }
  if (v.size() != 2 && v.size() != 3)
    throw sim::InputError(sim::Diagnostic{"--robot", 0, s, "expected X,Y or X,Y,YAW_DEG"});
  // The yaw is taken modulo 360 degrees (poses.csv then holds it in [-180, 180]).
  return {v[0], v[1], v.size() == 3 ? std::remainder(v[2], 360.0) * std::numbers::pi / 180.0 : 0.0};
}
}  // namespace

void add_replay(CLI::App& app, int argc, char** argv) {
  auto o = std::make_shared<ReplayCli>();
  for (int i = 0; i < argc; ++i) o->command_line += (i ? " " : "") + std::string(argv[i]);
  auto* cmd = app.add_subcommand("replay",
                                 "Replay recorded pedestrians (ewap dir, tracks CSV or scenario YAML) "
                                 "through a virtual robot and score the predictor");
  cmd->add_option("DATASET", o->dataset, "ewap directory, tracks CSV, or scenario YAML with dataset:")
      ->required();
  cmd->add_option("--robot", o->robots, "Robot pose X,Y[,YAW_DEG] (repeatable)");
  cmd->add_option("--poses", o->poses,
                  "Choose N robot poses from the data (default without --robot: 3, or a YAML's own pose)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--out,-o", o->out, "Output directory")->required();
  cmd->add_option("--duration", o->duration, "Seconds of the recording to play (default: all)")
      ->check(positive_number());
  cmd->add_option(
         "--frame-rate", o->frame_rate,
         "ewap frames per second (default: dataset.frame_rate, else fitted from the velocity columns)")
      ->check(positive_number());
  cmd->add_option("--jobs,-j", o->jobs, "Parallel poses (0 = all cores)");
  cmd->add_flag("--no-ablations", o->no_ablations,
                "Skip the ablations (no_clearing, no_fusion, ...); the baselines, the paper pipeline and the "
                "oracles still run");
  cmd->callback([o] {
    check_out_dir(o->out);
    namespace fs = std::filesystem;
    std::error_code ec;
    std::string text, file;
    const fs::path p(o->dataset);
    const bool yaml = p.extension() == ".yaml" || p.extension() == ".yml";
    if (yaml) {
      std::ifstream in(p);
      if (!in) throw sim::InputError(sim::Diagnostic{o->dataset, 0, "", "cannot open the scenario"});
      std::stringstream ss;
      ss << in.rdbuf();
      text = ss.str();
      file = o->dataset;
    } else {
      if (!fs::exists(p, ec)) throw sim::InputError(sim::Diagnostic{o->dataset, 0, "", "no such dataset"});
      const bool dir = fs::is_directory(p, ec);
      // A scenario in memory: the dataset with the default LiDAR/tracker/predictor settings. Messages
      // name what the user gave (the generated text has no file and its lines mean nothing to them).
      text = "name: replay_" + p.filename().string() + "\ndataset: {format: " + (dir ? "ewap" : "csv") +
             ", path: \"" + fs::absolute(p).lexically_normal().string() + "\"}\n";
      file = o->dataset;
    }
    if (o->duration > 0) text += "\nduration: " + std::to_string(o->duration) + "\n";
    if (o->frame_rate > 0) text += "\n# --frame-rate " + std::to_string(o->frame_rate) + "\n";  // hashed
    eval::ReplayOptions ro;
    ro.scenario_text = text;
    ro.ablations = !o->no_ablations;
    ro.jobs = o->jobs;
    ro.out_dir = o->out;
    ro.command_line = o->command_line;
    for (const auto& r : o->robots) ro.poses.push_back(parse_pose(r));
    if (o->poses > 0 && !o->robots.empty())
      throw sim::InputError(sim::Diagnostic{"--poses", 0, "", "give --robot poses or --poses N, not both"});
    ro.auto_poses = o->poses > 0 ? o->poses : (o->robots.empty() && !yaml ? 3 : 0);
    // Messages about the scenario replay builds (parsing it, the poses in it) name what the user gave, with
    // no line of the generated text; the recording's own messages keep their file:line (the same path as
    // the one given, when that is absolute), so it is loaded outside.
    auto name_the_dataset = [&](const sim::InputError& e) {
      auto ds = e.diagnostics();
      for (auto& d : ds)
        if (d.file == file) d.line = 0;
      return sim::InputError(std::move(ds));
    };
    try {
      ro.experiment = eval::parse_experiment(text, file, /*load_data=*/false);
    } catch (const sim::InputError& e) {
      if (yaml) throw;
      throw name_the_dataset(e);
    }
    if (o->frame_rate > 0 && ro.experiment.scenario.dataset.format != sim::DatasetFormat::Ewap)
      throw sim::InputError(sim::Diagnostic{
          "--frame-rate", 0, "", "is for ewap recordings (frame numbers); a tracks CSV has times"});
    if (o->frame_rate > 0) ro.experiment.scenario.dataset.frame_rate = o->frame_rate;
    sim::load_dataset(ro.experiment.scenario);
    try {
      eval::run_replay(ro, std::cout);
    } catch (const sim::InputError& e) {
      if (yaml) throw;
      throw name_the_dataset(e);
    }
  });
}

}  // namespace crowdsight::cli

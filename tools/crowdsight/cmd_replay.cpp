// crowdsight replay DATASET --robot X,Y[,YAW_DEG] [--robot ...] --out DIR
// DATASET: an ewap directory (obsmat.txt, H.txt, map.png), a tracks CSV (t,id,x,y[,vx,vy]) or a
// scenario YAML with a dataset: section (its lidar/tracker/predictor settings apply). Recorded people
// move as kinematic discs, the virtual robot's LiDAR and tracker work as in simulation, and every
// predictor variant is scored with the batch protocol: same summary.json / table.md / CSVs as batch,
// with "seed" = robot pose index. Without --robot: the scenario's pose, or for seq_eth the defaults
// of eval/README.md ("Replaying real pedestrians").
#include "commands.hpp"

#include <crowdsight/eval/replay.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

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
  return {v[0], v[1], v.size() == 3 ? v[2] * std::numbers::pi / 180.0 : 0.0};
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
  cmd->add_option("--out,-o", o->out, "Output directory")->required();
  cmd->add_option("--duration", o->duration, "Seconds of the recording to play (default: all)");
  cmd->add_option("--jobs,-j", o->jobs, "Parallel poses (0 = all cores)");
  cmd->add_flag("--no-ablations", o->no_ablations, "Only the full predictor and the LiDAR-only baseline");
  cmd->callback([o] {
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
      // A scenario in memory: the dataset with the default LiDAR/tracker/predictor settings.
      text = "name: replay_" + p.filename().string() + "\ndataset: {format: " + (dir ? "ewap" : "csv") +
             ", path: \"" + fs::absolute(p).lexically_normal().string() + "\"}\n";
      file = (fs::absolute(p).parent_path() / ("replay_" + p.filename().string() + ".yaml")).string();
    }
    if (o->duration > 0) text += "\nduration: " + std::to_string(o->duration) + "\n";
    eval::ReplayOptions ro;
    ro.scenario_text = text;
    ro.ablations = !o->no_ablations;
    ro.jobs = o->jobs;
    ro.out_dir = o->out;
    ro.command_line = o->command_line;
    for (const auto& r : o->robots) ro.poses.push_back(parse_pose(r));
    ro.experiment = eval::parse_experiment(text, file);
    fs::path norm = fs::absolute(p).lexically_normal();
    if (norm.filename().empty()) norm = norm.parent_path();
    const std::string name = norm.filename().string();
    if (o->robots.empty() && !yaml && fs::exists(p / "obsmat.txt", ec) &&
        (name == "eth" || name == "seq_eth"))
      ro.poses = eval::default_eth_poses();
    eval::run_replay(ro, std::cout);
  });
}

}  // namespace crowdsight::cli

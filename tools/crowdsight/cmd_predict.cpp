// crowdsight predict --tracks TRACKS.csv --scans SCANS.csv [--params P.yaml] [--costmap-rate HZ] --out DIR
// Run the predictor over a real robot's logs (schemas in eval/score/include/crowdsight/eval/offline_logs.hpp):
//   DIR/predictions.csv            one row per prediction per frame
//   DIR/costmaps/costmap_<frame>   .pgm + .yaml (ROS map_server, nav2 cost bytes), at --costmap-rate
//   DIR/costmaps.csv               frame,time,file
#include "commands.hpp"

#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/offline_logs.hpp>

#include <iostream>
#include <memory>

namespace crowdsight::cli {

namespace {
struct PredictOptions {
  std::string tracks, scans, params, out;
  double range_max = 0.0;
  eval::OfflineRunDef run;
};
}  // namespace

void add_predict(CLI::App& app) {
  auto opt = std::make_shared<PredictOptions>();
  auto* cmd = app.add_subcommand("predict",
                                 "Run the predictor on recorded tracks + LiDAR scans (CSV); write "
                                 "predictions.csv and ROS map_server costmaps");
  cmd->add_option("--tracks", opt->tracks, "Tracks CSV: t,id,x,y[,vx,vy] (world frame)")->required();
  cmd->add_option("--scans", opt->scans,
                  "Scans CSV: t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,... [range_max]")
      ->required();
  cmd->add_option("--params", opt->params, "YAML file with a predictor: section (a scenario works too)");
  cmd->add_option("--costmap-rate", opt->run.costmap_rate_hz, "Costmaps per second (0 = none)")
      ->default_val(1.0)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--costmap-size", opt->run.costmap_size_m, "Side of the robot-centred costmap (m)")
      ->default_val(10.0)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--costmap-resolution", opt->run.costmap.resolution, "Costmap cell size (m)")
      ->default_val(0.05)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--range-max", opt->range_max,
                  "LiDAR range (m); default: the scans' range_max column, else the largest range in the file")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", opt->out, "Output directory")->required();
  cmd->callback([opt] {
    const predictor::PredictorDef def =
        opt->params.empty() ? predictor::PredictorDef{} : eval::load_predictor_params(opt->params);
    const auto frames = eval::read_offline_logs(opt->tracks, opt->scans, opt->range_max);
    const auto sum = eval::run_offline(frames, def, opt->run, opt->out);
    std::cout << opt->out << ": " << sum.frames << " frames, " << sum.prediction_rows << " prediction rows, "
              << sum.costmaps << " costmaps, predictor " << sum.seconds << " s\n";
  });
}

}  // namespace crowdsight::cli

// crowdsight predict --tracks TRACKS.csv --scans SCANS.csv [--params P.yaml] [--costmap-rate HZ] --out DIR
// Run the predictor over a real robot's logs (schemas in
// eval/score/include/crowdsight/eval/offline_logs.hpp):
//   DIR/predictions.csv            one row per prediction per frame
//   DIR/costmaps/costmap_<frame>   .pgm + .yaml (ROS map_server, occupancy 0-100 / -1, see
//                                  predictor/costmap.hpp) + .png (coloured preview), at --costmap-rate
//   DIR/costmaps.csv               frame,time,file
#include "commands.hpp"

#include <crowdsight/eval/costmap_preview.hpp>
#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/offline_logs.hpp>

#include <crowdsight/sim/atomic_file.hpp>

#include <filesystem>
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
  cmd->add_option("--params", opt->params,
                  "YAML file with a predictor: section (and optionally costmap:), or a scenario (without "
                  "predictor: the defaults)");
  cmd->add_option("--costmap-rate", opt->run.costmap_rate_hz, "Costmaps per second (0 = none)")
      ->default_val(1.0)
      ->check(non_negative_number());
  cmd->add_option("--costmap-size", opt->run.costmap_size_m, "Side of the robot-centred costmap (m)")
      ->default_val(10.0)
      ->check(positive_number());
  cmd->add_option("--costmap-resolution", opt->run.costmap.resolution, "Costmap cell size (m)")
      ->default_val(0.05)
      ->check(positive_number());
  cmd->add_option("--range-max", opt->range_max,
                  "LiDAR range (m); default: the scans' range_max column, else the largest range in the file")
      ->check(non_negative_number());
  cmd->add_option("--out,-o", opt->out, "Output directory")->required();
  cmd->callback([opt] {
    check_out_dir(opt->out);
    if (opt->run.costmap_rate_hz > 0) eval::check_costmap_limits(opt->run);
    std::string note;
    predictor::PredictorDef def;
    if (!opt->params.empty()) {  // the costmap: section's drawing rules; size and resolution are the options'
      predictor::CostmapDef drawing = opt->run.costmap;
      def = eval::load_predictor_params(opt->params, &note, &drawing);
      drawing.resolution = opt->run.costmap.resolution;
      opt->run.costmap = drawing;
    }
    if (!note.empty()) std::cerr << "crowdsight predict: " << note << "\n";
    std::vector<sim::Diagnostic> warnings;
    const auto frames = eval::read_offline_logs(opt->tracks, opt->scans, opt->range_max, &warnings);
    for (const auto& w : warnings) std::cerr << "crowdsight predict: warning: " << w.str() << "\n";
    prepare_out_dir(opt->out);  // only now: bad input leaves no directory behind
    // Ctrl-C stops at the next frame and publishes nothing: --out stays as it was (run_offline stages).
    static std::string interrupt_note;  // set_interrupt_note keeps the pointer
    interrupt_note = "nothing was written: " + opt->out + " is as it was before this run";
    sim::set_interrupt_note(interrupt_note.c_str());
    sim::defer_interrupts(true);
    const auto sum = eval::run_offline(
        frames, def, opt->run, opt->out,
        [](const predictor::Costmap& map, const std::string& base) {
          eval::write_costmap_preview(map, base + ".png");
        },
        [] { return sim::interrupt_requested() != 0; });
    sim::defer_interrupts(false);
    if (sum.interrupted) sim::finish_interrupted();
    std::cout << opt->out << ": " << sum.frames << " frames, " << sum.prediction_rows << " prediction rows, "
              << sum.costmaps << " costmaps; predictor " << sum.predictor_seconds << " s, total "
              << sum.seconds << " s\n";
    std::cerr << "crowdsight predict: stages: " << sum.frames_with_tracks << " of " << sum.frames
              << " frames with tracks, " << sum.triggers << " triggers (" << sum.stages.recovery_turns
              << " recovery turns, " << sum.stages.visible_causes << " with a visible cause), "
              << sum.estimates_made << " estimates made, " << sum.stages.sector_cleared << " cleared"
              << (sum.scans_rejected > 0
                      ? " (" + std::to_string(sum.estimates_dropped_bad_scan) + " of them dropped with the " +
                            eval::counted(sum.scans_rejected, "unusable scan", "unusable scans") + ")"
                      : std::string())
              << ", " << sum.stages.explained_visible << " in visible space, " << sum.stages.own_shadow
              << " in their own person's shadow, " << sum.stages.recently_seen
              << " where a scan of the last window saw (" << sum.stages.fused_alone << " more fused alone), "
              << sum.estimates_kept << " kept; obstacles: " << sum.stages.expired << " expired, "
              << sum.stages.persistent_cleared << " cleared by a later scan, " << sum.stages.supporter_overlap
              << " under one of their own supporters, " << sum.stages.unconfirmed
              << " obstacle-frames unconfirmed, " << sum.stages.stale << " held without recent support\n";
    if (sum.prediction_rows == 0) {
      std::string why;
      if (sum.frames_rejected == sum.frames)
        why = "every frame was rejected (times must increase, robot poses must be finite)";
      else if (sum.frames_with_tracks == 0)
        why = "no scan had a track: check that the tracks' t lies within the scans' times";
      else if (sum.triggers == 0)
        why = "no tracked person turned sharply enough to trigger an estimate (predictor.trigger_*)";
      else if (sum.estimates_made == 0 &&
               sum.stages.recovery_turns + sum.stages.visible_causes == sum.triggers)
        why =
            "every trigger was a recovery turn or had a visible cause (predictor.ignore_recovery, "
            "explain_visible_cause, explain_robot_cause)";
      else if (sum.estimates_made == 0)
        why = "triggers fired but produced no estimate (predictor.max_reaction_range_m, reaction_time_s)";
      else if (sum.estimates_dropped_bad_scan == sum.estimates_made)
        why =
            "every scan was unusable for clearing (ray count vs angle_increment/fov?), so every estimate "
            "was dropped";
      else if (sum.estimates_kept == 0 && sum.stages.sector_cleared == sum.estimates_made)
        why = "clearing removed every estimate: each lay where the LiDAR saw free space";
      else if (sum.estimates_kept == 0)
        why =
            "no estimate reached fusion: clearing, visible space (predictor.explain_visible) and the own "
            "person's shadow (predictor.explain_own_shadow) removed them all";
      else if (sum.stages.unconfirmed > 0)
        why =
            "no fused obstacle was corroborated (predictor.confirm_min_people / confirm_min_frames) before "
            "it expired or a later scan cleared it";
      else
        why =
            "the kept estimates were removed by fusion gating, decay or a later scan before the end of each "
            "frame";
      std::cerr << "crowdsight predict: no predictions: " << why << "\n";
    }
  });
}

}  // namespace crowdsight::cli

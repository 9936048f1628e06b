// Offline robot logs: people tracks and LiDAR scans recorded on a real robot, fed to the predictor
// frame by frame (`crowdsight predict`). Schemas (CSV, one header line, `#` lines ignored):
//
//   tracks.csv  t,id,x,y[,vx,vy]   world frame, metres, m/s; any column order, extra columns ignored
//               (`time` is accepted for `t`). Without vx,vy velocities are finite differences per id.
//   scans.csv   t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,...   (radians, metres)
//               ranges r<i> in ray order; an empty field, inf, a value <= 0 or >= range_max is "no
//               return" and becomes range_max; nan or -inf is an invalid reading (ROS REP 117: erroneous,
//               or too close to measure), passed on as NaN, which the predictor leaves out of its
//               sector's mean and its ray tests. Optional column range_max (per scan).
//               |angle_increment| x rays must not exceed 2 pi (radians!).
//
// Frames are the scans: a scan at time t gets, for every track id, its last sample in
// (t_previous_scan, t] (+1e-6 s tolerance). Samples after the last scan are unused.
#pragma once

#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/types.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct OfflineFrame {
  std::int64_t index = 0;  ///< scan number, from 0, in time order
  double time = 0.0;       ///< s
  predictor::Pose2 robot;
  predictor::Scan scan;
  std::vector<predictor::Track> tracks;  ///< sorted by id
};

/// Read the two CSVs into frames. `range_max` <= 0: per-scan column, else the largest finite range
/// in the file. Throws sim::InputError naming file:line. Scans out of time order are sorted by t, with a
/// warning naming the first one (in `warnings`, when given); two at the same time are an error.
std::vector<OfflineFrame> read_offline_logs(const std::string& tracks_csv, const std::string& scans_csv,
                                            double range_max = 0.0,
                                            std::vector<sim::Diagnostic>* warnings = nullptr);

struct OfflineRunDef {
  double costmap_rate_hz = 1.0;   ///< Hz, costmaps written at most this often (0 = none)
  double costmap_size_m = 10.0;   ///< m, side of the square costmap centred on the robot
  predictor::CostmapDef costmap;  ///< resolution, cutoff, lethal value (size/origin set per frame)
};

/// Largest costmap written (cells, 5000 x 5000 = 25 M, 25 MB per PGM): bigger is refused as bad input
/// instead of an allocation failure.
inline constexpr std::int64_t kMaxCostmapCells = 25'000'000;

/// Throws sim::InputError (keys --costmap-resolution / --costmap-size) when the costmap is not finite,
/// not positive, or larger than kMaxCostmapCells.
void check_costmap_limits(const OfflineRunDef& run);

struct OfflineRunSummary {
  std::int64_t frames = 0;
  std::int64_t prediction_rows = 0;
  std::int64_t costmaps = 0;
  // Counts per stage, summed over frames (predictor::FrameDiagnostics), to say why nothing came out.
  std::int64_t frames_with_tracks = 0;  ///< frames with at least one track
  std::int64_t frames_rejected = 0;     ///< frames ignored by the predictor (time not increasing, NaN pose)
  std::int64_t triggers = 0;            ///< track-frames whose turning-angle trigger fired
  std::int64_t estimates_made = 0;      ///< estimates produced (before clearing)
  std::int64_t estimates_kept = 0;      ///< estimates that survived clearing (then fused)
  std::int64_t scans_rejected = 0;      ///< scans unusable for clearing (wrong size, bad geometry)
  std::int64_t estimates_dropped_bad_scan = 0;  ///< of the cleared estimates, dropped with a rejected scan
  predictor::StageCounts stages;   ///< what each v2 stage removed (FrameDiagnostics::stages, summed);
                                   ///< stages.unconfirmed counts obstacle-frames held but not output
  double seconds = 0.0;            ///< s, wall time of the whole loop (predictor, costmaps, files)
  double predictor_seconds = 0.0;  ///< s, of which in Predictor::update
  bool interrupted = false;        ///< `stop` said so before the last frame: nothing was written
};

/// predictions.csv header (one row per prediction per frame):
/// frame,time,robot_x,robot_y,id,x,y,cov_xx,cov_xy,cov_yy,timestamp,cost,kind,fused_count,first_seen,last_support,supporting_tracks
/// (supporting_tracks: ids joined by ';'). Costmaps: DIR/costmaps/costmap_<frame>.{pgm,yaml} (ROS
/// map_server, nav2 cost bytes) and DIR/costmaps.csv `frame,time,file`.
extern const char* const kOfflinePredictionsHeader;

/// One predictions.csv row per prediction (no trailing newline handling needed: each ends in '\n').
std::string format_prediction_rows(const OfflineFrame& frame,
                                   const std::vector<predictor::Prediction>& preds);

/// Called with each costmap written and its path without extension (the CLI adds a PNG preview from
/// eval/render; scoring links no OpenCV).
using CostmapHook = std::function<void(const predictor::Costmap& map, const std::string& base)>;

/// Remove what run_offline writes besides predictions.csv: DIR/costmaps.csv and DIR/costmaps/costmap_*.{pgm,
/// yaml,png} (other files are left alone).
void remove_costmaps(const std::string& out_dir);

/// Run the predictor over the frames and write DIR/predictions.csv and the costmaps. The costmaps draw
/// Predictor::candidates() with `run.costmap` (so CostmapDef::include_unconfirmed decides whether
/// unconfirmed obstacles appear, as in the benchmark). Everything is staged (the costmaps in
/// DIR/.costmaps.partial.<pid>/, the CSVs as temporaries) and published together after the last frame:
/// then an earlier run's costmaps are removed (remove_costmaps) and this run's moved in. `stop`, asked
/// before every frame, ends the run early with nothing published and DIR as it was (`interrupted`); a
/// staging directory an earlier, killed run left behind is removed.
OfflineRunSummary run_offline(const std::vector<OfflineFrame>& frames, const predictor::PredictorDef& def,
                              const OfflineRunDef& run, const std::string& out_dir,
                              const CostmapHook& on_costmap = {}, const std::function<bool()>& stop = {});

}  // namespace crowdsight::eval

#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/offline_logs.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/sector_clearing.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/csv.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace crowdsight::eval {

const char* const kOfflinePredictionsHeader =
    "frame,time,robot_x,robot_y,id,x,y,cov_xx,cov_xy,cov_yy,timestamp,cost,kind,fused_count,first_seen,"
    "last_support,supporting_tracks";

namespace {

using sim::split_csv;
using sim::split_csv_header;
using sim::trim;

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

struct RawScan {
  double t = 0.0;
  predictor::Pose2 robot;
  double angle_min = 0.0, angle_increment = 0.0, range_max = 0.0;
  std::vector<double> ranges;  ///< +inf = no return, NaN = invalid (ignored by the predictor)
  int line = 0;
};

std::vector<RawScan> read_scans(const std::string& path, double& file_max,
                                std::vector<sim::Diagnostic>* warnings) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw sim::InputError(sim::Diagnostic{path, 0, "",
                                          "no such file (scans CSV t,robot_x,robot_y,robot_yaw,"
                                          "angle_min,angle_increment,r0,r1,...)"});
  std::ifstream in(path);
  std::string line;
  int lineno = 0;
  std::map<std::string, std::size_t> col;
  std::vector<std::size_t> ray_cols;
  std::size_t header_fields = 0;
  int header_line = 0;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    names = split_csv_header(t);
    header_fields = names.size();
    header_line = lineno;
    std::vector<std::pair<long, std::size_t>> rays;
    col = sim::header_columns(names, path, lineno);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto& n = names[i];
      if (n.size() > 1 && n[0] == 'r' && n.find_first_not_of("0123456789", 1) == std::string::npos)
        rays.emplace_back(std::stol(n.substr(1)), i);
    }
    std::sort(rays.begin(), rays.end());
    for (std::size_t k = 0; k < rays.size(); ++k) {
      if (rays[k].first != static_cast<long>(k))
        throw sim::InputError(sim::Diagnostic{path, lineno, "r" + std::to_string(k),
                                              "ray columns must be r0, r1, ... without gaps"});
      ray_cols.push_back(rays[k].second);
    }
    break;
  }
  if (!col.count("t") && col.count("time")) col["t"] = col["time"];
  for (const char* need : {"t", "robot_x", "robot_y", "robot_yaw", "angle_min", "angle_increment"})
    if (!col.count(need))
      throw sim::InputError(sim::Diagnostic{path, lineno, "",
                                            std::string("header lacks column '") + need +
                                                "' (expected t,robot_x,robot_y,robot_yaw,angle_min,"
                                                "angle_increment,r0,r1,...; " +
                                                sim::header_found(names) + ")"});
  if (ray_cols.empty())
    throw sim::InputError(sim::Diagnostic{path, lineno, "", "header has no ray columns r0, r1, ..."});
  const bool has_max = col.count("range_max") > 0;
  std::vector<RawScan> out;
  file_max = 0.0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = split_csv(t);
    if (f.size() != header_fields) {  // e.g. a 350-ray scan among 360-ray ones: refuse, don't pad
      const long rays_here = static_cast<long>(f.size()) - static_cast<long>(header_fields - ray_cols.size());
      throw sim::InputError(sim::Diagnostic{
          path, lineno, "",
          "row has " + std::to_string(f.size()) + " fields (" + std::to_string(std::max(0L, rays_here)) +
              " ranges) but the header on line " + std::to_string(header_line) + " has " +
              std::to_string(header_fields) + " (" + std::to_string(ray_cols.size()) + " ranges r0..r" +
              std::to_string(ray_cols.size() - 1) +
              "); every scan must have the header's ray count (write an empty field for no return)"});
    }
    auto num = [&](const char* name) {
      const std::size_t c = col[name];
      double v = 0;
      if (c >= f.size() || !to_double(f[c], v) || !std::isfinite(v))
        throw sim::InputError(
            sim::Diagnostic{path, lineno, name,
                            "expected a finite number, got '" + (c < f.size() ? f[c] : std::string()) + "'"});
      return v;
    };
    RawScan s;
    s.line = lineno;
    s.t = num("t");
    s.robot = {num("robot_x"), num("robot_y"), num("robot_yaw")};
    s.angle_min = num("angle_min");
    s.angle_increment = num("angle_increment");
    if (has_max) {
      s.range_max = num("range_max");
      if (!(s.range_max > 0))
        throw sim::InputError(sim::Diagnostic{path, lineno, "range_max", "must be > 0"});
    }
    for (std::size_t k = 0; k < ray_cols.size(); ++k) {
      const std::size_t c = ray_cols[k];
      double v = std::numeric_limits<double>::infinity();  // an empty field: no return
      if (c < f.size() && !f[c].empty()) {
        if (!to_double(f[c], v))
          throw sim::InputError(
              sim::Diagnostic{path, lineno, "r" + std::to_string(k), "not a number: '" + f[c] + "'"});
        if (std::isnan(v) || v == -std::numeric_limits<double>::infinity())
          v = std::nan("");  // ROS REP 117: NaN is an invalid reading, -inf one too close to measure
        else if (v <= 0)
          v = std::numeric_limits<double>::infinity();  // many drivers write 0 for "no echo"
      }
      if (std::isfinite(v)) file_max = std::max(file_max, v);
      s.ranges.push_back(v);
    }
    out.push_back(std::move(s));
  }
  // Out of time order (concatenated logs, a multi-threaded writer): sorted by t, and said so.
  std::size_t late = 0, first_late = 0;
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i].t < out[i - 1].t && late++ == 0) first_late = i;
  if (late > 0 && warnings != nullptr) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%.9g s is earlier than line %d's %.9g s; %s out of time order, sorted by t",
                  out[first_late].t, out[first_late - 1].line, out[first_late - 1].t,
                  counted(late, "scan", "scans").c_str());
    warnings->push_back(sim::Diagnostic{path, out[first_late].line, "t", buf});
  }
  std::stable_sort(out.begin(), out.end(), [](const RawScan& a, const RawScan& b) { return a.t < b.t; });
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i].t == out[i - 1].t)
      throw sim::InputError(sim::Diagnostic{
          path, out[i].line, "t",
          "two scans at the same time (the other is on line " + std::to_string(out[i - 1].line) + ")"});
  if (out.empty()) throw sim::InputError(sim::Diagnostic{path, 0, "", "no scans in the file"});
  return out;
}

std::string g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// Times keep microseconds whatever their magnitude: a robot's clock is often Unix time (1.7e9 s), which
/// %.9g would round to 1.7e+09.
std::string time_text(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

}  // namespace

std::vector<OfflineFrame> read_offline_logs(const std::string& tracks_csv, const std::string& scans_csv,
                                            double range_max, std::vector<sim::Diagnostic>* warnings) {
  double file_max = 0.0;
  const auto raw = read_scans(scans_csv, file_max, warnings);
  const auto tracks = sim::read_tracks_csv(tracks_csv);
  if (tracks.empty())
    throw sim::InputError(sim::Diagnostic{tracks_csv, 0, "", "no track samples in the file"});
  std::vector<OfflineFrame> frames(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    auto& f = frames[i];
    f.index = static_cast<std::int64_t>(i);
    f.time = raw[i].t;
    f.robot = raw[i].robot;
    f.scan.angle_min = raw[i].angle_min;
    f.scan.angle_increment = raw[i].angle_increment;
    double rmax = range_max > 0 ? range_max : (raw[i].range_max > 0 ? raw[i].range_max : file_max);
    if (!(rmax > 0)) rmax = 1.0;
    f.scan.range_max = rmax;
    f.scan.ranges.reserve(raw[i].ranges.size());
    for (double v : raw[i].ranges)  // invalid stays NaN: the predictor leaves it out of its sector's mean
      f.scan.ranges.push_back(std::isnan(v) ? std::numeric_limits<float>::quiet_NaN()
                                            : static_cast<float>(v < rmax ? v : rmax));
    // The predictor would reject the scan (predictor::check_scan), and with it every estimate of the frame:
    // almost always a unit mistake (degrees per ray), so refuse the file.
    if (predictor::check_scan(f.scan) == predictor::ScanStatus::BadGeometry) {
      const double inc = f.scan.angle_increment;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "%zu rays x %g rad span %.4g rad, more than a full turn (2 pi): angle_increment is in "
                    "radians per ray",
                    f.scan.ranges.size(), inc, std::fabs(inc) * static_cast<double>(f.scan.ranges.size()));
      throw sim::InputError(sim::Diagnostic{scans_csv, raw[i].line, "angle_increment",
                                            inc == 0.0 ? std::string("must not be 0") : buf});
    }
  }
  constexpr double kTol = 1e-6;
  for (const auto& tr : tracks) {  // tracks are in id order, so each frame's tracks end up sorted by id
    std::size_t k = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const double lo = i == 0 ? -1e300 : frames[i - 1].time + kTol, hi = frames[i].time + kTol;
      while (k < tr.samples.size() && tr.samples[k].t < lo) ++k;
      std::size_t last = tr.samples.size();
      while (k < tr.samples.size() && tr.samples[k].t < hi) last = k++;
      if (last == tr.samples.size()) continue;
      predictor::Track t;
      t.id = tr.id;
      t.position = tr.samples[last].position;
      t.velocity = tr.samples[last].velocity;
      frames[i].tracks.push_back(t);
    }
  }
  return frames;
}

std::string format_prediction_rows(const OfflineFrame& frame,
                                   const std::vector<predictor::Prediction>& preds) {
  std::string out;
  for (const auto& p : preds) {
    std::string sup;
    for (int id : p.supporting_tracks) sup += (sup.empty() ? "" : ";") + std::to_string(id);
    out += std::to_string(frame.index) + ',' + time_text(frame.time) + ',' + g(frame.robot.x) + ',' +
           g(frame.robot.y) + ',' + std::to_string(p.id) + ',' + g(p.mean.x()) + ',' + g(p.mean.y()) + ',' +
           g(p.cov(0, 0)) + ',' + g(p.cov(0, 1)) + ',' + g(p.cov(1, 1)) + ',' + time_text(p.timestamp) + ',' +
           g(p.cost) + ',' + (p.kind == predictor::EstimateKind::Front ? "front" : "side") + ',' +
           std::to_string(p.fused_count) + ',' + time_text(p.first_seen) + ',' + time_text(p.last_support) +
           ',' + sup + '\n';
  }
  return out;
}

void check_costmap_limits(const OfflineRunDef& run) {
  const double res = run.costmap.resolution, size = run.costmap_size_m;
  if (!(res > 0) || !std::isfinite(res))
    throw sim::InputError(
        sim::Diagnostic{"--costmap-resolution", 0, "", "must be a positive number of metres"});
  if (!(size > 0) || !std::isfinite(size))
    throw sim::InputError(sim::Diagnostic{"--costmap-size", 0, "", "must be a positive number of metres"});
  const double side = std::round(size / res);
  if (side * side > static_cast<double>(kMaxCostmapCells)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%g m at %g m per cell is %.0f x %.0f = %.3g cells, more than the limit of %lld (%d x %d); "
                  "use a coarser --costmap-resolution or a smaller --costmap-size",
                  size, res, side, side, side * side, static_cast<long long>(kMaxCostmapCells), 5000, 5000);
    throw sim::InputError(sim::Diagnostic{"--costmap-resolution", 0, "", buf});
  }
}

void remove_costmaps(const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove(fs::path(out_dir) / "costmaps.csv", ec);
  const fs::path dir = fs::path(out_dir) / "costmaps";
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if (name.rfind("costmap_", 0) == 0 && (ext == ".pgm" || ext == ".yaml" || ext == ".png"))
      old.push_back(e.path());
  }
  for (const auto& p : old) fs::remove(p, ec);
}

namespace {

constexpr const char* kStagingPrefix = ".costmaps.partial.";

/// The costmaps' staging directory: removed with what it holds unless its files were moved out.
struct StagingDir {
  std::filesystem::path path;
  ~StagingDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

OfflineRunSummary run_offline(const std::vector<OfflineFrame>& frames, const predictor::PredictorDef& def,
                              const OfflineRunDef& run, const std::string& out_dir,
                              const CostmapHook& on_costmap, const std::function<bool()>& stop) {
  namespace fs = std::filesystem;
  if (run.costmap_rate_hz > 0) check_costmap_limits(run);
  fs::create_directories(out_dir);
  const bool maps = run.costmap_rate_hz > 0;
  {  // what a killed run staged (SIGKILL leaves it)
    std::error_code ec;
    std::vector<fs::path> stale;
    for (const auto& e : fs::directory_iterator(out_dir, ec))
      if (e.path().filename().string().rfind(kStagingPrefix, 0) == 0) stale.push_back(e.path());
    for (const auto& p : stale) fs::remove_all(p, ec);
  }
  StagingDir staging;
  if (maps) {
    staging.path = fs::path(out_dir) / (kStagingPrefix + std::to_string(::getpid()));
    fs::create_directories(staging.path);
  }
  OfflineRunSummary sum;
  predictor::Predictor pred(def);
  sim::AtomicFile csv((fs::path(out_dir) / "predictions.csv").string());
  csv.stream() << kOfflinePredictionsHeader << '\n';
  std::string index = "frame,time,file\n";
  double next_map = -1e300;
  const auto t0 = std::chrono::steady_clock::now();
  double predictor_seconds = 0.0;
  for (const auto& f : frames) {
    if (stop && stop()) {
      sum.interrupted = true;
      return sum;  // the temporaries and the staging directory go with their owners
    }
    const auto u0 = std::chrono::steady_clock::now();
    const auto& p = pred.update(f.time, f.robot, f.tracks, f.scan);
    predictor_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - u0).count();
    const auto& dg = pred.diagnostics();
    sum.frames_with_tracks += f.tracks.empty() ? 0 : 1;
    sum.triggers += dg.triggered_tracks;
    sum.estimates_made += static_cast<std::int64_t>(dg.raw.size());
    sum.estimates_kept += static_cast<std::int64_t>(dg.kept.size());
    if (dg.scan_rejected) {
      ++sum.scans_rejected;
      sum.estimates_dropped_bad_scan += static_cast<std::int64_t>(dg.raw.size() - dg.kept.size());
    }
    sum.frames_rejected += dg.frame_rejected ? 1 : 0;
    sum.stages += dg.stages;
    const std::string rows = format_prediction_rows(f, p);
    csv.stream() << rows;
    sum.prediction_rows += static_cast<std::int64_t>(p.size());
    ++sum.frames;
    if (maps && f.time + 1e-9 >= next_map) {
      next_map = (next_map < -1e299 ? f.time : next_map) + 1.0 / run.costmap_rate_hz;
      if (next_map <= f.time) next_map = f.time + 1.0 / run.costmap_rate_hz;  // a gap in the log
      predictor::CostmapDef cd = run.costmap;
      cd.width = cd.height = std::max(1, static_cast<int>(std::lround(run.costmap_size_m / cd.resolution)));
      cd.origin_x = f.robot.x - 0.5 * cd.width * cd.resolution;
      cd.origin_y = f.robot.y - 0.5 * cd.height * cd.resolution;
      char name[64];
      std::snprintf(name, sizeof name, "costmap_%06lld", static_cast<long long>(f.index));
      // candidates(): the map a planner gets is the one the benchmark scores (CostmapDef::include_unconfirmed
      // draws the obstacles still waiting for corroboration at their confidence; rasterize skips them
      // otherwise).
      const auto map = predictor::rasterize(pred.candidates(), cd);
      const std::string base = (staging.path / name).string();
      predictor::write_map_server(map, base);
      if (on_costmap) on_costmap(map, base);
      index += std::to_string(f.index) + ',' + time_text(f.time) + ",costmaps/" + name + ".yaml\n";
      ++sum.costmaps;
    }
  }
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.predictor_seconds = predictor_seconds;
  // Publish: the earlier run's costmaps out, this run's in, then the two CSVs.
  remove_costmaps(out_dir);
  if (maps) {
    const fs::path dest = fs::path(out_dir) / "costmaps";
    fs::create_directories(dest);
    std::vector<fs::path> staged;
    for (const auto& e : fs::directory_iterator(staging.path)) staged.push_back(e.path());
    for (const auto& p : staged) fs::rename(p, dest / p.filename());
  }
  csv.commit();
  if (maps) sim::write_file_atomic((fs::path(out_dir) / "costmaps.csv").string(), index);
  return sum;
}

}  // namespace crowdsight::eval

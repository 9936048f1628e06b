// `crowdsight predict` on logs: CSV schemas, frame grouping, and the CLI's predictions.csv equal to
// running the predictor library directly on the same frames.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/offline_logs.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "cli_util.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace crowdsight;

namespace {

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tmp(const std::string& name) {
  return crowdsight::test::temp_dir("offline_test_" + name);
}

}  // namespace

TEST(OfflineLogs, GroupsTracksByScanAndFillsRanges) {
  const auto dir = tmp("group");
  std::ofstream(dir / "tracks.csv")
      << "t,id,x,y\n0.05,4,0,0\n0.10,4,0.1,0\n0.15,4,0.2,0\n0.18,2,5,5\n0.35,4,0.5,0\n";
  std::ofstream(dir / "scans.csv")
      << "# a comment\ntime,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,r2\n"
         "0.2,1,2,0.5,-1,1,1.5,inf,\n0.1,1,2,0.5,-1,1,2.5,0,4\n";
  const auto frames = eval::read_offline_logs((dir / "tracks.csv").string(), (dir / "scans.csv").string());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_DOUBLE_EQ(frames[0].time, 0.1);  // sorted by time
  EXPECT_EQ(frames[0].index, 0);
  EXPECT_DOUBLE_EQ(frames[0].robot.yaw, 0.5);
  EXPECT_DOUBLE_EQ(frames[0].scan.range_max, 4.0);  // largest finite range in the file
  ASSERT_EQ(frames[1].scan.ranges.size(), 3u);
  EXPECT_FLOAT_EQ(frames[1].scan.ranges[0], 1.5f);
  EXPECT_FLOAT_EQ(frames[1].scan.ranges[1], 4.0f);  // inf -> range_max
  EXPECT_FLOAT_EQ(frames[1].scan.ranges[2], 4.0f);  // empty -> range_max
  EXPECT_FLOAT_EQ(frames[0].scan.ranges[1], 4.0f);  // 0 -> no return
  // Scan 0.1 gets id 4's sample at 0.10 (the last in (-inf, 0.1]); scan 0.2 gets 2@0.18 and 4@0.15.
  ASSERT_EQ(frames[0].tracks.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[0].tracks[0].position.x(), 0.1);
  EXPECT_NEAR(frames[0].tracks[0].velocity.x(), 2.0, 1e-9);  // central difference (0.2 - 0) / 0.1
  ASSERT_EQ(frames[1].tracks.size(), 2u);
  EXPECT_EQ(frames[1].tracks[0].id, 2);
  EXPECT_EQ(frames[1].tracks[1].id, 4);
  EXPECT_DOUBLE_EQ(frames[1].tracks[1].position.x(), 0.2);
  const auto fixed =
      eval::read_offline_logs((dir / "tracks.csv").string(), (dir / "scans.csv").string(), 3.0);
  EXPECT_FLOAT_EQ(fixed[0].scan.ranges[2], 3.0f);  // 4 >= range_max -> no return

  std::ofstream(dir / "bad.csv")
      << "t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0\n0,0,0,x,0,0,1\n";
  try {
    eval::read_offline_logs((dir / "tracks.csv").string(), (dir / "bad.csv").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2: robot_yaw: expected a finite number"), std::string::npos)
        << e.what();
  }
}

TEST(OfflineLogs, PredictCliMatchesTheLibrary) {
  const auto dir = tmp("cli");
  eval::Experiment x = eval::load_experiment(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  sim::Scenario& sc = x.scenario;
  sc.duration = 20.0;
  sim::Episode ep(sc, 3);
  sim::Frame f;
  std::ofstream tracks(dir / "tracks.csv"), scans(dir / "scans.csv");
  tracks << "t,id,x,y,vx,vy\n";
  scans << "t,robot_x,robot_y,robot_yaw,angle_min,angle_increment";
  for (int i = 0; i < sc.lidar.rays; ++i) scans << ",r" << i;
  scans << ",range_max\n";
  predictor::Predictor direct(x.predictor);
  std::string expected = std::string(eval::kOfflinePredictionsHeader) + "\n";
  std::size_t rows = 0;
  while (ep.next(f)) {
    for (const auto& t : f.tracks)
      tracks << g17(f.time) << ',' << t.id << ',' << g17(t.position.x()) << ',' << g17(t.position.y()) << ','
             << g17(t.velocity.x()) << ',' << g17(t.velocity.y()) << '\n';
    const auto& s = f.lidar.scan;
    scans << g17(f.time) << ',' << g17(f.robot.x) << ',' << g17(f.robot.y) << ',' << g17(f.robot.yaw) << ','
          << g17(s.angle_min) << ',' << g17(s.angle_increment);
    for (float r : s.ranges) scans << ',' << g17(r);
    scans << ',' << g17(s.range_max) << '\n';
    eval::OfflineFrame of;
    of.index = f.index;
    of.time = f.time;
    of.robot = f.robot;
    of.scan = s;
    of.tracks = f.tracks;
    const auto& p = direct.update(f.time, f.robot, f.tracks, s);
    rows += p.size();
    expected += eval::format_prediction_rows(of, p);
  }
  tracks.close();
  scans.close();
  ASSERT_GT(rows, 0u) << "the paper scenario should produce predictions in 20 s";
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " predict --tracks " + (dir / "tracks.csv").string() +
                          " --scans " + (dir / "scans.csv").string() + " --costmap-rate 2 --out " +
                          (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir / "log.txt");
  EXPECT_EQ(read(dir / "out" / "predictions.csv"), expected);
  // 20 s at 2 Hz: frames 0, 5, 10, ... -> 40 costmaps, each a PGM + YAML pair.
  const std::string index = read(dir / "out" / "costmaps.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 41);
  EXPECT_TRUE(fs::exists(dir / "out" / "costmaps" / "costmap_000005.pgm"));
  EXPECT_TRUE(fs::exists(dir / "out" / "costmaps" / "costmap_000005.yaml"));
  const std::string pgm = read(dir / "out" / "costmaps" / "costmap_000005.pgm");
  EXPECT_EQ(pgm.substr(0, 2), "P5");

  // Bad input exits 2 and names the file.
  std::ofstream(dir / "p.yaml") << "predictor: {window: 1}\n";
  const std::string bad = std::string(CROWDSIGHT_CLI) + " predict --tracks " + (dir / "tracks.csv").string() +
                          " --scans " + (dir / "scans.csv").string() + " --params " +
                          (dir / "p.yaml").string() + " --out " + (dir / "out2").string() + " > " +
                          (dir / "log2.txt").string() + " 2>&1";
  const int rc = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(read(dir / "log2.txt").find("p.yaml:1: predictor.window: unknown key"), std::string::npos)
      << read(dir / "log2.txt");
}

namespace {

eval::OfflineFrame offline(const sim::Frame& f) {
  eval::OfflineFrame of;
  of.index = f.index;
  of.time = f.time;
  of.robot = f.robot;
  of.scan = f.lidar.scan;
  of.tracks = f.tracks;
  return of;
}

eval::Experiment paper_experiment() {
  return eval::load_experiment(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
}

/// Seed 3 of paper.yaml for `duration` seconds, as robot logs.
std::vector<eval::OfflineFrame> paper_frames(eval::Experiment x, double duration) {
  x.scenario.duration = duration;
  sim::Episode ep(x.scenario, 3);
  sim::Frame f;
  std::vector<eval::OfflineFrame> frames;
  while (ep.next(f)) frames.push_back(offline(f));
  return frames;
}

std::string error_of(const fs::path& tracks, const fs::path& scans) {
  try {
    eval::read_offline_logs(tracks.string(), scans.string());
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(OfflineLogs, InvalidReadingsStayNaNAndNoReturnIsRangeMax) {
  const auto dir = tmp("rays");
  std::ofstream(dir / "tracks.csv") << "t,id,x,y\n0.1,1,0,0\n";
  std::ofstream(dir / "scans.csv")
      << "t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,r2,r3,r4,r5,r6\n"
         "0.1,0,0,0,0,0.1,nan,-inf,0,inf,,2.5,9\n";
  const auto frames =
      eval::read_offline_logs((dir / "tracks.csv").string(), (dir / "scans.csv").string(), 3.0);
  ASSERT_EQ(frames.at(0).scan.ranges.size(), 7u);
  const auto& r = frames[0].scan.ranges;
  EXPECT_TRUE(std::isnan(r[0]));  // nan: an invalid reading (REP 117), left out by the predictor
  EXPECT_TRUE(std::isnan(r[1]));  // -inf: too close to measure
  EXPECT_FLOAT_EQ(r[2], 3.0f);    // 0: no echo
  EXPECT_FLOAT_EQ(r[3], 3.0f);    // inf: no return
  EXPECT_FLOAT_EQ(r[4], 3.0f);    // empty: no return
  EXPECT_FLOAT_EQ(r[5], 2.5f);
  EXPECT_FLOAT_EQ(r[6], 3.0f);  // beyond range_max
}

TEST(OfflineLogs, MistakesInTheLogsNameTheLineAndKey) {
  const auto dir = tmp("mistakes");
  const std::string scan_header = "t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,r2,r3\n";
  std::ofstream(dir / "scans.csv") << scan_header << "0.1,0,0,0,0,0.1,1,1,1,1\n";
  std::ofstream(dir / "tracks.csv") << "t,id,x,y\n0.1,7,0,0\n0.2,7,0.1,0\n0.1,8,1,1\n0.2,7,0.2,0\n";
  // A duplicate (id, t) names the second sample's line, and the first one's.
  EXPECT_NE(error_of(dir / "tracks.csv", dir / "scans.csv")
                .find("tracks.csv:5: t: id 7 has a second sample at t = 0.2 (the first is on line 3)"),
            std::string::npos)
      << error_of(dir / "tracks.csv", dir / "scans.csv");
  std::ofstream(dir / "tracks.csv") << "t,id,x,y\n0.1,7,0,0\n";
  std::ofstream(dir / "scans.csv") << scan_header << "0.1,0,0,0,0,2,1,1,1,1\n";
  // Degrees for radians: 4 rays x 2 rad is more than a turn; every scan would be rejected.
  EXPECT_NE(
      error_of(dir / "tracks.csv", dir / "scans.csv").find("scans.csv:2: angle_increment: 4 rays x 2 rad"),
      std::string::npos)
      << error_of(dir / "tracks.csv", dir / "scans.csv");
  std::ofstream(dir / "scans.csv") << scan_header << "0.1,0,0,0,0,0.1,1,1,1,1\n";
  std::ofstream(dir / "empty.csv") << "t,id,x,y\n";
  EXPECT_NE(error_of(dir / "empty.csv", dir / "scans.csv").find("empty.csv: no track samples in the file"),
            std::string::npos);
  std::ofstream(dir / "semi.csv") << "t;id;x;y\n0.1;7;0;0\n";
  EXPECT_NE(error_of(dir / "semi.csv", dir / "scans.csv").find("fields must be separated by commas"),
            std::string::npos);
  // Scans out of time order are sorted, with a warning naming the first late one; a repeated time is an
  // error naming both lines.
  std::ofstream(dir / "late.csv") << scan_header << "0.1,0,0,0,0,0.1,1,1,1,1\n0.3,0,0,0,0,0.1,1,1,1,1\n"
                                  << "0.2,0,0,0,0,0.1,1,1,1,1\n0.05,0,0,0,0,0.1,1,1,1,1\n";
  std::vector<sim::Diagnostic> warnings;
  const auto sorted =
      eval::read_offline_logs((dir / "tracks.csv").string(), (dir / "late.csv").string(), 0.0, &warnings);
  ASSERT_EQ(sorted.size(), 4u);
  EXPECT_DOUBLE_EQ(sorted[0].time, 0.05);
  EXPECT_DOUBLE_EQ(sorted[3].time, 0.3);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].str().find("late.csv:4: t: 0.2 s is earlier than line 3's 0.3 s; 2 scans out of time "
                                   "order, sorted by t"),
            std::string::npos)
      << warnings[0].str();
  std::ofstream(dir / "twice.csv") << scan_header << "0.1,0,0,0,0,0.1,1,1,1,1\n0.3,0,0,0,0,0.1,1,1,1,1\n"
                                   << "0.1,0,0,0,0,0.1,1,1,1,1\n";
  EXPECT_NE(error_of(dir / "tracks.csv", dir / "twice.csv")
                .find("twice.csv:4: t: two scans at the same time (the other is on line 2)"),
            std::string::npos)
      << error_of(dir / "tracks.csv", dir / "twice.csv");
  // A column named twice is named (it read as "give both vx and vy, or neither" for t,id,x,y,x,vy).
  std::ofstream(dir / "twice_x.csv") << "t,id,x,y,x,vy\n0.1,7,0,0,0,0\n";
  EXPECT_NE(error_of(dir / "twice_x.csv", dir / "scans.csv")
                .find("twice_x.csv:1: x: column 'x' appears twice in the header (fields 3 and 5)"),
            std::string::npos)
      << error_of(dir / "twice_x.csv", dir / "scans.csv");
  std::ofstream(dir / "twice_r.csv") << "t,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r0\n";
  EXPECT_NE(
      error_of(dir / "tracks.csv", dir / "twice_r.csv").find("twice_r.csv:1: r0: column 'r0' appears twice"),
      std::string::npos)
      << error_of(dir / "tracks.csv", dir / "twice_r.csv");
  // A spreadsheet's UTF-8 byte-order mark before the header is not part of the first column's name.
  std::ofstream(dir / "bom.csv") << "\xEF\xBB\xBFt,id,x,y\n0.1,7,0,0\n";
  EXPECT_EQ(error_of(dir / "bom.csv", dir / "scans.csv"), "(accepted)");
}

TEST(OfflineLogs, TimesKeepMicrosecondsOnAUnixClock) {
  eval::OfflineFrame f;
  f.index = 3;
  f.time = 1700000000.123456;
  predictor::Prediction p;
  p.timestamp = 1700000001.5;
  p.first_seen = 1700000000.0;
  p.last_support = 1700000000.123456;
  const std::string row = eval::format_prediction_rows(f, {p});
  EXPECT_EQ(row.rfind("3,1700000000.123456,", 0), 0u) << row;
  EXPECT_NE(row.find(",1700000001.500000,"), std::string::npos) << row;
  EXPECT_NE(row.find(",1700000000.000000,1700000000.123456,"), std::string::npos) << row;
}

TEST(OfflineLogs, CostmapsAreTheBenchmarksAndARerunReplacesThem) {
  const auto dir = tmp("maps");
  const eval::Experiment x = paper_experiment();
  const auto frames = paper_frames(x, 20.0);
  const auto files = [](const fs::path& d) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(d / "costmaps")) names.insert(e.path().filename().string());
    return names;
  };
  eval::OfflineRunDef run;
  run.costmap_rate_hz = 10.0;  // every frame
  run.costmap_size_m = 8.0;
  run.costmap.resolution = 0.1;
  const auto all = eval::run_offline(frames, x.predictor, run, (dir / "a").string());
  ASSERT_GT(all.stages.unconfirmed, 0) << "this episode should hold unconfirmed obstacles";
  run.costmap.include_unconfirmed = false;
  eval::run_offline(frames, x.predictor, run, (dir / "b").string());
  // The maps draw candidates(): unconfirmed obstacles appear with include_unconfirmed, not without it.
  int differ = 0;
  for (const auto& name : files(dir / "a"))
    if (name.ends_with(".pgm") && read(dir / "a" / "costmaps" / name) != read(dir / "b" / "costmaps" / name))
      ++differ;
  EXPECT_GT(differ, 0);
  // A rerun at a lower rate into the same directory leaves only its own maps.
  run.costmap_rate_hz = 1.0;
  const auto fewer = eval::run_offline(frames, x.predictor, run, (dir / "a").string());
  EXPECT_EQ(files(dir / "a").size(), 2u * static_cast<std::size_t>(fewer.costmaps));  // .pgm + .yaml each
  run.costmap_rate_hz = 0.0;
  eval::run_offline(frames, x.predictor, run, (dir / "a").string());
  EXPECT_TRUE(files(dir / "a").empty());
  EXPECT_FALSE(fs::exists(dir / "a" / "costmaps.csv"));
}

TEST(OfflineLogs, AStoppedRunPublishesNothingAndLeavesTheEarlierRun) {
  const auto dir = tmp("stopped");
  const eval::Experiment x = paper_experiment();
  const auto frames = paper_frames(x, 10.0);
  const auto tree = [](const fs::path& d) {  // every file under d with its bytes
    std::map<std::string, std::string> t;
    for (const auto& e : fs::recursive_directory_iterator(d))
      if (e.is_regular_file())
        t[fs::relative(e.path(), d).string()] = read(e.path());
      else
        t[fs::relative(e.path(), d).string() + "/"] = "";
    return t;
  };
  eval::OfflineRunDef run;
  run.costmap_rate_hz = 2.0;
  run.costmap_size_m = 6.0;
  run.costmap.resolution = 0.1;
  const auto first = eval::run_offline(frames, x.predictor, run, dir.string());
  ASSERT_FALSE(first.interrupted);
  ASSERT_GT(first.costmaps, 2);
  const auto before = tree(dir);
  // A rerun at another rate stopped after 30 frames (its maps were being drawn): the earlier run is intact
  // and nothing of the stopped run is left, staging directory and temporaries included.
  run.costmap_rate_hz = 10.0;
  int asked = 0;
  const auto stopped =
      eval::run_offline(frames, x.predictor, run, dir.string(), {}, [&] { return ++asked > 30; });
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.frames, 30);
  EXPECT_EQ(tree(dir), before);
  // A staging directory a killed run left is removed by the next run, which publishes only its own maps.
  fs::create_directories(dir / ".costmaps.partial.999999");
  std::ofstream(dir / ".costmaps.partial.999999" / "costmap_000001.pgm") << "stale";
  const auto rerun = eval::run_offline(frames, x.predictor, run, dir.string());
  EXPECT_FALSE(rerun.interrupted);
  const auto after = tree(dir);
  std::size_t maps = 0;
  for (const auto& [name, bytes] : after) {
    EXPECT_EQ(name.find(".partial."), std::string::npos) << name;
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
    maps += name.starts_with("costmaps/costmap_") ? 1 : 0;
  }
  EXPECT_EQ(maps, 2u * static_cast<std::size_t>(rerun.costmaps));  // .pgm + .yaml each
  EXPECT_GT(rerun.costmaps, first.costmaps);
}

TEST(OfflineLogs, ParamsFileMayCarryTheCostmapDrawing) {
  const auto dir = tmp("params");
  std::ofstream(dir / "p.yaml") << "predictor: {retention_s: 2}\ncostmap: {include_unconfirmed: false}\n";
  predictor::CostmapDef drawing;
  const auto def = eval::load_predictor_params((dir / "p.yaml").string(), nullptr, &drawing);
  EXPECT_DOUBLE_EQ(def.retention_s, 2.0);
  EXPECT_FALSE(drawing.include_unconfirmed);
  // Without a CostmapDef to fill, a parameter file holds only predictor: (as before).
  EXPECT_THROW(eval::load_predictor_params((dir / "p.yaml").string()), sim::InputError);
}

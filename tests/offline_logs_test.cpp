// `crowdsight predict` on logs: CSV schemas, frame grouping, and the CLI's predictions.csv equal to
// running the predictor library directly on the same frames.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/offline_logs.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <filesystem>
#include <fstream>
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
  const fs::path d =
      fs::temp_directory_path() / ("crowdsight_offline_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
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

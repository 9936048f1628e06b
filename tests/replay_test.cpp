// Replaying recorded people: kinematic discs on their tracks, the map as static bodies, the robot's
// LiDAR/tracker as in simulation, and `crowdsight replay` end to end (synthetic data; ETH if present).
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "dataset_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace crowdsight;
using sim::Vec2;
using test::read;

namespace {

/// World x = 0.05 col - 5, y = 5 - 0.05 row; a wall at x in [3, 3.2], y in [-1, 1]. Eight people walk
/// along +x at y = 0 towards it, one every 2 s, and swerve up around it (a curve from x = 1.6).
fs::path make_dataset() {
  const fs::path dir = test::new_ewap_dir("crowdsight_replay_test_ewap", 5);
  cv::Mat map(200, 200, CV_8UC1, cv::Scalar(0));
  map(cv::Rect(160, 80, 4, 40)).setTo(255);  // cols 160..163, rows 80..119
  test::write_map(dir, map);
  std::ofstream ob(dir / "obsmat.txt");
  auto y_of = [](double x) {
    return x < 1.6 ? 0.0 : std::min(1.6, 0.9 * (x - 1.6) + 0.5 * (x - 1.6) * (x - 1.6));
  };
  for (int person = 0; person < 8; ++person)
    for (int k = 0; k <= 14; ++k) {
      const double t = 2.0 * person + 0.4 * k;  // 15 fps: frame = 15 t
      const double x = 0.2 + 0.5 * k;
      // ewap velocities are central differences over +-0.4 s
      const double vx = 0.5 / 0.4, vy = (y_of(x + 0.5) - y_of(x - 0.5)) / 0.8;
      test::obsmat_row(ob, std::lround(15 * t), person + 1, x, y_of(x), vx, vy);
    }
  ob.close();
  std::ofstream(dir / "replay.yaml") << "dataset: {format: ewap, path: ., map_block_px: 1}\n"
                                        "robot: {pose: [0.5, -2.0, 90]}\n";
  return dir;
}

}  // namespace

TEST(Replay, RecordedPeopleFollowTheirTracksAndTheMapIsStatic) {
  const auto dir = make_dataset();
  const eval::Experiment x = eval::load_experiment((dir / "replay.yaml").string());
  const sim::Scenario& s = x.scenario;
  ASSERT_EQ(s.recorded.size(), 8u);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_NEAR(s.duration, 2.0 * 7 + 0.4 * 14, 1e-9);
  sim::Episode ep(s, 0);
  ASSERT_EQ(ep.world().people().size(), 8u);
  // The paper preset: it predicts around the (visible) wall; v2 explains those away by the scan.
  predictor::Predictor pred(predictor::PredictorDef::paper());
  sim::Frame f;
  int frames = 0, tracked = 0, wall_seen = 0, near_wall = 0, labelled = 0;
  while (ep.next(f)) {
    ++frames;
    for (std::size_t i = 0; i < f.people.size(); ++i) {
      Vec2 pos, vel;
      const bool in = sim::sample_track(s.recorded[i], f.time, pos, vel);
      ASSERT_EQ(f.people[i].present, in) << "person " << i << " t " << f.time;
      if (in) {
        EXPECT_NEAR((f.people[i].position - pos).norm(), 0.0, 1e-9);
      } else {
        EXPECT_EQ(f.person_hits[i], 0);  // absent people are never hit
      }
      labelled += f.people[i].reacting && f.people[i].reacting_to_obstacle == 0;
    }
    tracked += static_cast<int>(f.tracks.size());
    wall_seen += f.obstacle_seen[0];
    for (const auto& p : pred.update(f.time, f.robot, f.tracks, f.lidar.scan)) {
      const Vec2 c(3.1, std::clamp(p.mean.y(), -1.0, 1.0));
      near_wall += std::fabs(p.mean.x() - 3.1) < 0.9 && (p.mean - c).norm() < 0.9;
    }
  }
  EXPECT_EQ(frames, static_cast<int>(std::ceil(s.duration / 0.1 - 1e-9)));
  EXPECT_GT(tracked, 100);
  EXPECT_GT(wall_seen, 0);
  EXPECT_GT(labelled, 0) << "swerving next to the wall should be labelled as reacting to it";
  EXPECT_GT(near_wall, 0) << "people swerving around the wall should produce predictions near it";
}

TEST(Replay, CliWritesBatchOutputsPerPose) {
  const auto dir = make_dataset();
  const fs::path out = dir / "out";
  ASSERT_EQ(test::run("replay " + dir.string() + " --robot 0.5,-2,90 --robot 1,2.5 --no-ablations --out " +
                          out.string(),
                      dir / "log.txt"),
            0)
      << read(dir / "log.txt");
  for (const char* f : {"summary.json", "table.md", "ablations.md", "predictions.csv", "scatter.csv",
                        "cost_bins.csv", "poses.csv", "poses/pose_0/table.md", "poses/pose_1/summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string poses = read(out / "poses.csv");
  EXPECT_EQ(std::count(poses.begin(), poses.end(), '\n'), 3) << poses;
  EXPECT_NE(poses.find("1,1.000,2.500,0.0,"), std::string::npos) << poses;
  // A pose inside the wall is bad input.
  EXPECT_EQ(test::run("replay " + dir.string() + " --robot 3.1,0 --out " + (dir / "bad").string(),
                      dir / "log2.txt"),
            2)
      << read(dir / "log2.txt");
  EXPECT_NE(read(dir / "log2.txt").find("--robot 0 (3.1, 0): "), std::string::npos) << read(dir / "log2.txt");
  // So is a pose from which the LiDAR (3 m) reaches nothing recorded: no person, and the map's nearest
  // obstacle more than 3 m away.
  EXPECT_EQ(
      test::run("replay " + dir.string() + " --robot 12,0 --out " + (dir / "far").string(), dir / "log3.txt"),
      2)
      << read(dir / "log3.txt");
  EXPECT_NE(read(dir / "log3.txt")
                .find("--robot: pose 0 at (12, 0): no recorded person comes within the LiDAR's 3 m"),
            std::string::npos)
      << read(dir / "log3.txt");
  EXPECT_FALSE(fs::exists(dir / "far"));
  // A rerun into the same directory with one pose leaves no pose_1 of the first run behind, and a yaw is
  // taken modulo 360 degrees.
  ASSERT_EQ(test::run("replay " + dir.string() + " --robot 0.5,-2,450 --no-ablations --out " + out.string(),
                      dir / "log4.txt"),
            0)
      << read(dir / "log4.txt");
  EXPECT_TRUE(fs::exists(out / "poses" / "pose_0"));
  EXPECT_FALSE(fs::exists(out / "poses" / "pose_1"));
  EXPECT_NE(read(out / "poses.csv").find("0,0.500,-2.000,90.0,"), std::string::npos)
      << read(out / "poses.csv");
}

// A plain t,id,x,y recording given by its absolute path: its own errors keep file:line; a --robot pose no
// recorded person comes within LiDAR range of is refused even inside the recording's bounding box; one a
// person walks through is replayed with a warning; a duration past the recording's end is cut to it.
TEST(Replay, GivenPosesAndDurationAreCheckedAgainstTheRecording) {
  const fs::path dir = test::temp_dir("replay_csv_checks");
  {  // two people, 0..20 s at 10 Hz: one along y = 0 from x = 0 to 10, one along x = 0 from y = 0 to 10
    std::ofstream csv(dir / "people.csv");
    csv << "t,id,x,y\n";
    for (int k = 0; k <= 200; ++k)
      csv << 0.1 * k << ",1," << 0.05 * k << ",0\n" << 0.1 * k << ",2,0," << 0.05 * k << "\n";
  }
  std::ofstream(dir / "nan.csv") << "t,id,x,y\n0,1,0,0\n0.1,1,nan,0\n";
  const std::string csv = (dir / "people.csv").string();
  EXPECT_EQ(
      test::run("replay " + (dir / "nan.csv").string() + " --out " + (dir / "o0").string(), dir / "l0.txt"),
      2);
  EXPECT_NE(read(dir / "l0.txt").find((dir / "nan.csv").string() + ":3: x: not a finite number"),
            std::string::npos)
      << read(dir / "l0.txt");
  // (8, 8) lies inside the box [0, 10]² but 8 m from both paths.
  EXPECT_EQ(test::run("replay " + csv + " --robot 8,8 --out " + (dir / "o1").string(), dir / "l1.txt"), 2);
  EXPECT_NE(read(dir / "l1.txt")
                .find("pose 0 at (8, 8): no recorded person comes within the LiDAR's 3 m (the "
                      "nearest passes 8 m from the robot's centre)"),
            std::string::npos)
      << read(dir / "l1.txt");
  EXPECT_FALSE(fs::exists(dir / "o1"));
  // (5, 0.1): person 1 passes 0.1 m from the robot's centre at t = 10 s.
  ASSERT_EQ(test::run("replay " + csv + " --robot 5,0.1,90 --no-ablations --duration 100 --out " +
                          (dir / "o2").string(),
                      dir / "l2.txt"),
            0)
      << read(dir / "l2.txt");
  const std::string log = read(dir / "l2.txt");
  EXPECT_NE(
      log.find("warning: pose 0 at (5, 0.1): recorded person 1 walks through the robot (0.10 m from its "
               "centre at t = 10.0 s)"),
      std::string::npos)
      << log;
  EXPECT_NE(log.find("warning: duration 100 s runs past the recording's end at 20 s: replaying 20 s"),
            std::string::npos)
      << log;
  EXPECT_NE(read(dir / "o2" / "table.md").find("seed 0 (1 seed, 200 frames)"), std::string::npos)
      << read(dir / "o2" / "table.md");
}

TEST(Replay, EthIntegration) {
  const fs::path eth = fs::path(CROWDSIGHT_SHARED_DIR) / "data" / "real" / "eth";
  if (!fs::exists(eth / "obsmat.txt"))
    GTEST_SKIP() << "ETH walking-pedestrians data not found at " << eth.string() << " (see SOURCE.md there)";
  const fs::path base = test::temp_dir("replay_test_eth"), out = base / "out", log = base / "log.txt";
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " replay " + eth.string() + " --duration 60 --out " +
                          out.string() + " > " + log.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(log);
  const std::string poses = read(out / "poses.csv");
  EXPECT_EQ(std::count(poses.begin(), poses.end(), '\n'), 4) << poses;  // header + the 3 default poses
  EXPECT_NE(poses.find(",600,"), std::string::npos) << poses;           // 60 s at 10 Hz
  const sim::Scenario s =
      sim::parse_scenario("dataset: {format: ewap, path: " + eth.string() + "}\n", (out / "s.yaml").string());
  EXPECT_EQ(s.recorded.size(), 360u);
  EXPECT_GT(s.obstacles.size(), 50u);
  EXPECT_LT(s.obstacles.size(), 500u);
}

// End-to-end closed loop (issue 12): sim + tracker + predictor + planner, on a scenario built so that the
// hidden person walks into the robot's path; the oracle (which knows where they are) must never do worse
// than the LiDAR alone. Plus: determinism, batch writing navigation.md / summary.json, sharded batches
// merging to the navigation outputs of one run, and the contact diagnostic crowdsight-diag-nav.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/hashing.hpp>
#include <crowdsight/eval/nav_metrics.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/nav/distance_grid.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace crowdsight;

namespace {
const std::string kHidden = std::string(CROWDSIGHT_SOURCE_DIR) + "/tests/scenarios/nav_hidden_crossing.yaml";

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(NavClosedLoop, OracleNeverWorseThanLidarOnlyWhenTheHiddenPersonWouldHit) {
  const eval::Experiment ex = eval::load_experiment(kHidden);
  const sim::Scenario& sc = ex.scenario;
  // Built so the hidden person would hit it: a robot that drives straight on, blind, collides with them.
  {
    sim::Episode ep(sc, 0);
    sim::Frame f;
    while (ep.next(f) && !ep.world().robot_contact() && f.robot.x < 4.0)
      ep.world().set_robot_command(1.0, 0.0);
    ASSERT_TRUE(ep.world().robot_contact().has_value());
    EXPECT_TRUE(ep.world().robot_contact()->person);
    EXPECT_EQ(ep.world().robot_contact()->id, 0);
  }
  const auto def = eval::planner_def_for(sc);
  const auto lidar = eval::run_nav_episode(ex, 0, eval::NavVariant::LidarOnly, def);
  const auto oracle = eval::run_nav_episode(ex, 0, eval::NavVariant::Oracle, def);
  // With the LiDAR the person is first seen within 1 m in front: a surprise.
  EXPECT_EQ(lidar.metrics.surprises, 1);
  EXPECT_LE(oracle.metrics.collision, lidar.metrics.collision);
  EXPECT_LE(oracle.metrics.surprises, lidar.metrics.surprises);
  EXPECT_GE(oracle.metrics.success, lidar.metrics.success);
  EXPECT_TRUE(oracle.metrics.success) << "the oracle reaches the goal without contact";
  // The oracle reacts before the person is in sight: it has turned away by the time they appear.
  ASSERT_GE(lidar.trace.position.size(), 50u);
  ASSERT_GE(oracle.trace.position.size(), 50u);
  EXPECT_LT(oracle.trace.position[48].y(), lidar.trace.position[48].y() - 0.03);
}

TEST(NavClosedLoop, MemoryLayerMarksWhatTheLidarHitsNowAndRemembersIt) {
  const eval::Experiment ex = eval::load_experiment(kHidden);
  const auto def = eval::planner_def_for(ex.scenario);
  long checked = 0, remembered = 0;
  std::vector<Eigen::Vector2d> returns, earlier;
  const eval::NavObserver observer = [&](const eval::NavFrameView& v) {
    if (v.last) return;  // the episode's end: nothing planned, no layer
    ASSERT_NE(v.layer, nullptr);
    const predictor::Costmap& m = *v.layer;
    const auto cell = [&](const Eigen::Vector2d& p) -> int {
      const int c = static_cast<int>(std::floor((p.x() - m.def.origin_x) / m.def.resolution));
      const int r = static_cast<int>(std::floor((p.y() - m.def.origin_y) / m.def.resolution));
      return c < 0 || r < 0 || c >= m.def.width || r >= m.def.height ? -1 : r * m.def.width + c;
    };
    // A return of this frame lies in a 0.2 m memory cell hit now: age 0, cost round(254 (1 - 0 / 5)) = 254.
    // The 0.1 m layer samples the memory at its cell centres, and every 0.2 m square holds some of them,
    // all within 0.2 sqrt(2) < 0.3 m of the return: the highest of those is 254.
    nav::scan_points(v.frame.robot, v.frame.lidar.scan, returns);
    for (const auto& p : returns) {
      if (cell(p + Eigen::Vector2d(-0.3, -0.3)) < 0 || cell(p + Eigen::Vector2d(0.3, 0.3)) < 0) continue;
      std::uint8_t best = 0;
      for (double dx = -0.3; dx <= 0.3 + 1e-9; dx += 0.05)
        for (double dy = -0.3; dy <= 0.3 + 1e-9; dy += 0.05) {
          const Eigen::Vector2d q = p + Eigen::Vector2d(dx, dy);
          const int i = cell(q);
          const double cx = m.def.origin_x + (i % m.def.width + 0.5) * m.def.resolution;
          const double cy = m.def.origin_y + (i / m.def.width + 0.5) * m.def.resolution;
          if (std::hypot(cx - p.x(), cy - p.y()) <= 0.3)
            best = std::max(best, m.cells[static_cast<std::size_t>(i)]);
        }
      EXPECT_EQ(best, predictor::kCostLethal) << p.transpose();
      ++checked;
    }
    // Returns of up to 1 s ago are still marked unless a ray has passed through them since: the memory the
    // planner gets beyond the current scan.
    for (const auto& p : earlier)
      if (const int i = cell(p); i >= 0 && m.cells[static_cast<std::size_t>(i)] > 0) ++remembered;
    if (v.path.size() % 10 == 0) earlier = returns;
  };
  eval::run_nav_episode(ex, 0, eval::NavVariant::Memory, def, &observer);
  EXPECT_GT(checked, 100);
  EXPECT_GT(remembered, 0);
}

TEST(NavClosedLoop, EpisodesAreDeterministicForAnyThreadCount) {
  const eval::Experiment ex =
      eval::load_experiment(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/nav_doorway.yaml");
  const sim::Scenario& sc = ex.scenario;
  const auto def = eval::planner_def_for(sc);
  const auto one = eval::run_navigation(ex, {3, 4}, 1, def);
  const auto two = eval::run_navigation(ex, {3, 4}, 2, def);
  EXPECT_EQ(eval::navigation_csv(one), eval::navigation_csv(two));
  EXPECT_EQ(eval::navigation_json(one), eval::navigation_json(two));
  EXPECT_EQ(one.episodes[1][0].trace.position, two.episodes[1][0].trace.position);
}

TEST(NavClosedLoop, BatchWritesNavigationOutputs) {
  const std::string out = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_batch_out";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " batch " + kHidden +
                          " --seeds 2 --no-ablations --jobs 2 --out " + out + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string md = slurp(out + "/navigation.md"), js = slurp(out + "/summary.json");
  EXPECT_NE(md.find("| success |"), std::string::npos);
  EXPECT_NE(md.find("predictor − lidar_only"), std::string::npos);
  EXPECT_NE(md.find("oracle − lidar_only"), std::string::npos);
  for (const char* k : {"\"navigation\"", "\"lidar_only\"", "\"predictor\"", "\"oracle\"", "\"memory\"",
                        "\"success_rate\"", "\"collision_rate\"", "\"time_to_goal_s\"", "\"path_length_m\"",
                        "\"min_person_distance_m\"", "\"surprises_per_run\"", "\"freezing_s\"", "\"ci95\"",
                        "\"paired_predictor_minus_lidar_only\"", "\"paired_oracle_minus_lidar_only\"",
                        "\"paired_memory_minus_lidar_only\"", "\"paired_predictor_minus_memory\""})
    EXPECT_NE(js.find(k), std::string::npos) << k;
  EXPECT_NE(slurp(out + "/navigation.csv").find("seed,variant,success"), std::string::npos);
  // Resume: a rerun keeps the valid navigation files and runs only a missing or damaged seed, and its
  // outputs are the same bytes.
  const std::string paths = slurp(out + "/navigation_paths.csv"), csv = slurp(out + "/navigation.csv");
  const std::string nav0 = out + "/seeds/nav_00000000.txt", nav1 = out + "/seeds/nav_00000001.txt";
  const auto kept = std::filesystem::last_write_time(nav1);
  std::ofstream(nav0) << "crowdsight-nav truncated";
  const std::string rerun = std::string(CROWDSIGHT_CLI) + " batch " + kHidden +
                            " --seeds 2 --no-ablations --jobs 2 --no-progress --out " + out + " 2> " + out +
                            "/log.txt";
  ASSERT_EQ(std::system(rerun.c_str()), 0);
  EXPECT_NE(slurp(out + "/log.txt").find("[batch] navigation: 2 seeds x 4 variants (1 run, 1 reused)"),
            std::string::npos)
      << slurp(out + "/log.txt");
  EXPECT_EQ(std::filesystem::last_write_time(nav1), kept);  // not rewritten
  EXPECT_EQ(slurp(out + "/navigation.md"), md);
  EXPECT_EQ(slurp(out + "/navigation_paths.csv"), paths);
  EXPECT_EQ(slurp(out + "/navigation.csv"), csv);
}

TEST(NavClosedLoop, RunDrivesTheRobotAndRejectsAnUnknownVariant) {
  const std::string out = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_run_out";
  std::filesystem::remove_all(out);
  const std::string base = std::string(CROWDSIGHT_CLI) + " run " + kHidden + " --out " + out;
  ASSERT_EQ(std::system((base + " --nav-variant oracle 2> " + out + ".err").c_str()), 0);
  const std::string err = slurp(out + ".err");
  EXPECT_NE(err.find("robot (oracle): reached the goal"), std::string::npos) << err;
  // The scans are taken from the moving pose: robot_x of the last frame is near the goal's x = 4.
  const std::string scans = slurp(out + "/scans.csv");
  const auto last = scans.rfind('\n', scans.size() - 2);
  ASSERT_NE(last, std::string::npos);
  const std::string row = scans.substr(last + 1);
  std::stringstream ss(row);
  std::string frame, t, x;
  std::getline(ss, frame, ',');
  std::getline(ss, t, ',');
  std::getline(ss, x, ',');
  EXPECT_NEAR(std::stod(x), 4.0, 0.35);
  // The recording ends at the frame that reached the goal (the metrics' last frame), not one before it.
  const auto at = err.find("reached the goal in ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(t), std::stod(err.substr(at + 20)), 0.051) << row;  // printed with one decimal
  const int rc = std::system((base + " --nav-variant bogus > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

namespace {
int cli(const std::string& args, const std::string& log) {
  const int rc = std::system((std::string(CROWDSIGHT_CLI) + " " + args + " > " + log + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST(NavClosedLoop, ShardsMergeToTheNavigationOfOneRunAndDisagreeingShardsAreRefused) {
  namespace fs = std::filesystem;
  const std::string d = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_shard_out", log = d + "/log.txt";
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string batch =
      "batch " + std::string(CROWDSIGHT_SOURCE_DIR) +
      "/scenarios/nav_doorway.yaml --seeds 3 --no-ablations --jobs 2 --no-progress --out ";
  const std::string one = d + "/one", s0 = d + "/s0", s1 = d + "/s1", merged = d + "/merged";
  ASSERT_EQ(cli(batch + one, log), 0) << slurp(log);
  ASSERT_EQ(cli(batch + s0 + " --shard 0/2", log), 0) << slurp(log);
  ASSERT_EQ(cli(batch + s1 + " --shard 1/2", log), 0) << slurp(log);
  // Each shard scores its own seeds: 0 and 2, and 1.
  EXPECT_NE(slurp(s0 + "/navigation.md").find("2 seeds (0, 2)"), std::string::npos)
      << slurp(s0 + "/navigation.md");
  EXPECT_NE(slurp(s1 + "/navigation.md").find("1 seed (1),"), std::string::npos)
      << slurp(s1 + "/navigation.md");
  EXPECT_NE(slurp(s1 + "/summary.json").find("\"navigation\": {"), std::string::npos);
  ASSERT_EQ(cli("merge " + s0 + " " + s1 + " --out " + merged, log), 0) << slurp(log);
  for (const char* f : {"navigation.md", "navigation.csv", "navigation_paths.csv"}) {
    EXPECT_FALSE(slurp(one + "/" + f).empty()) << f;
    EXPECT_EQ(slurp(one + "/" + f), slurp(merged + "/" + f)) << f;
  }
  // freezing_s can be recomputed from the written speeds (navigation_paths.csv's v, 10 Hz frames).
  {
    std::map<std::string, std::vector<double>> speed;  // "seed,variant" -> v per frame
    std::istringstream paths(slurp(one + "/navigation_paths.csv"));
    std::string line;
    std::getline(paths, line);
    EXPECT_EQ(line, "seed,variant,t,x,y,v");
    while (std::getline(paths, line)) {
      const auto comma2 = line.find(',', line.find(',') + 1);
      speed[line.substr(0, comma2)].push_back(std::stod(line.substr(line.rfind(',') + 1)));
    }
    std::istringstream csv(slurp(one + "/navigation.csv"));
    std::getline(csv, line);  // header: freezing_s is the 12th column
    int checked = 0;
    while (std::getline(csv, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      ASSERT_GE(f.size(), 12u) << line;
      const auto& v = speed[f[0] + "," + f[1]];
      ASSERT_FALSE(v.empty()) << line;
      EXPECT_NEAR(eval::freezing_time(v, 0.1), std::stod(f[11]), 1e-4) << line;
      ++checked;
    }
    EXPECT_EQ(checked, 3 * eval::kNavVariantCount);
  }
  // summary.json: the same bytes but for the `run` object (the last field).
  auto without_run = [](const std::string& s) { return s.substr(0, s.find("\n  \"run\": {")); };
  const std::string summary = slurp(one + "/summary.json");
  ASSERT_NE(summary.find("\"paired_predictor_minus_lidar_only\""), std::string::npos);
  ASSERT_NE(summary.find("\"paired_oracle_minus_lidar_only\""), std::string::npos);
  EXPECT_EQ(without_run(summary), without_run(slurp(merged + "/summary.json")));

  // A navigation file reads back exactly: parse + serialize is the identity.
  const std::string mf = slurp(s1 + "/manifest.json"), key = "\"config_hash\": \"";
  const std::string cfg = mf.substr(mf.find(key) + key.size(), 16);
  const std::string nav1 = s1 + "/seeds/nav_00000001.txt", text = slurp(nav1);
  const auto eps = eval::parse_nav_seed(text, cfg, 1);
  ASSERT_TRUE(eps.has_value()) << nav1;
  eval::NavResults r;
  r.seeds = {1};
  for (int v = 0; v < eval::kNavVariantCount; ++v) r.episodes[static_cast<std::size_t>(v)] = {(*eps)[v]};
  EXPECT_EQ(eval::serialize_nav_seed(r, 0, cfg), text);
  EXPECT_FALSE(eval::parse_nav_seed(text, cfg, 2)) << "another seed";
  EXPECT_FALSE(eval::parse_nav_seed(text.substr(0, text.size() - 2), cfg, 1)) << "truncated";

  auto refused = [&](const std::string& expect) {
    fs::remove_all(merged);
    EXPECT_EQ(cli("merge " + s0 + " " + s1 + " --out " + merged, log), 2) << slurp(log);
    EXPECT_NE(slurp(log).find(expect), std::string::npos) << "expected '" << expect << "' in:\n"
                                                          << slurp(log);
    EXPECT_FALSE(fs::exists(merged)) << "a refused merge writes nothing";
  };
  // Two inputs with different (valid) results for seed 1.
  r.episodes[1][0].metrics.surprises += 1;
  const std::string other = s0 + "/seeds/nav_00000001.txt";
  std::ofstream(other, std::ios::binary) << eval::serialize_nav_seed(r, 0, cfg);
  refused(other + ": navigation: shards disagree: the navigation results of seed 1 differ from " + nav1);
  fs::remove(other);
  // A seed's file missing in the shard that holds the seed.
  fs::rename(nav1, nav1 + ".away");
  refused(nav1 + ": navigation: missing or invalid navigation results of seed 1");
  fs::rename(nav1 + ".away", nav1);
  // One shard ran the benchmark, the other did not (or says so); a manifest field of the wrong type.
  auto set_flag = [&](const std::string& value) {
    std::string m = mf;
    m.replace(m.find("\"navigation\": true"), 18, "\"navigation\": " + value);
    std::ofstream(s1 + "/manifest.json", std::ios::binary | std::ios::trunc) << m;
  };
  set_flag("false");
  refused(s1 + "/manifest.json: navigation: shards disagree: " + s0 + " ran the navigation benchmark and " +
          s1 + " did not");
  set_flag("\"yes\"");
  refused(s1 + "/manifest.json: navigation: must be true or false, got \"yes\"");
  std::ofstream(s1 + "/manifest.json", std::ios::binary | std::ios::trunc) << mf;
  fs::remove_all(merged);
  EXPECT_EQ(cli("merge " + s0 + " " + s1 + " --out " + merged, log), 0) << slurp(log);
}

#ifdef CROWDSIGHT_DIAG_NAV
TEST(NavClosedLoop, DiagNavPrintsTheCollisionOfTheEpisodeAndRejectsBadInput) {
  const std::string log = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_diag_out.txt";
  // With a 0.5 m LiDAR range the robot sees the crossing person too late and drives into them.
  const std::string set = " --set lidar.range_max=0.5";
  const eval::Experiment ex = eval::load_experiment(kHidden, {sim::parse_override(set.substr(7))});
  const auto ep =
      eval::run_nav_episode(ex, 0, eval::NavVariant::LidarOnly, eval::planner_def_for(ex.scenario));
  ASSERT_TRUE(ep.trace.collided && ep.trace.collided_person);
  auto diag = [&](const std::string& args) {
    const int rc =
        std::system((std::string(CROWDSIGHT_DIAG_NAV) + " " + args + " > " + log + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  ASSERT_EQ(diag(kHidden + " --seeds 1 --variant lidar_only" + set), 0) << slurp(log);
  const std::string out = slurp(log);
  char at[64];
  std::snprintf(at, sizeof at, "seed 0: person 0 at %.2f s, tracked ", ep.trace.contact_time);
  EXPECT_NE(out.find(at), std::string::npos) << out;
  // The hidden person steps out in front of the robot: first tracked well under 2 s before, ahead of
  // the robot (|bearing| < 30 deg), closing.
  const auto b = out.find("bearing ");
  ASSERT_NE(b, std::string::npos) << out;
  EXPECT_LT(std::abs(std::stod(out.substr(b + 8))), 30.0) << out;
  const auto c = out.find("closing ");
  ASSERT_NE(c, std::string::npos) << out;
  EXPECT_GT(std::stod(out.substr(c + 8)), 0.0) << out;
  EXPECT_NE(out.find("collisions 1 / 1 (person 1, obstacle 0), reached 0, timeout 0; person contacts first "
                     "tracked < 2 s before (or never): 1;"),
            std::string::npos)
      << out;
  // Without the short range the LiDAR robot gets through: no collision line.
  ASSERT_EQ(diag(kHidden + " --seeds 1 --variant lidar_only"), 0) << slurp(log);
  EXPECT_EQ(slurp(log).find("seed 0:"), std::string::npos) << slurp(log);
  EXPECT_NE(slurp(log).find("collisions 0 / 1"), std::string::npos) << slurp(log);
  // Bad input: exit 2, the option named.
  EXPECT_EQ(diag(kHidden + " --seeds 1 --variant bogus"), 2);
  EXPECT_NE(slurp(log).find("--variant"), std::string::npos) << slurp(log);
  EXPECT_EQ(diag(kHidden + " --seeds 0 --variant oracle"), 2);
  EXPECT_NE(slurp(log).find("--seeds"), std::string::npos) << slurp(log);
  EXPECT_EQ(diag(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml --seeds 1 --variant oracle"), 2);
  EXPECT_NE(slurp(log).find("goal"), std::string::npos) << slurp(log);
}
#endif

// `crowdsight run` end to end: files, headers, row counts, exit codes.
#include "cli_util.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const std::string& stderr_file) {
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " " + args + " 2>" + stderr_file;
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using crowdsight::test::temp_dir;

TEST(SimRunCli, WritesTheEpisode) {
  const fs::path dir = temp_dir("run");
  const std::string scenario = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";
  ASSERT_EQ(run("run " + scenario + " --seed 3 --duration 2 --out " + (dir / "ep").string(),
                (dir / "err").string()),
            0)
      << slurp(dir / "err");
  const fs::path ep = dir / "ep";
  const auto people = lines(ep / "people.csv");
  const auto scans = lines(ep / "scans.csv");
  const auto tracks = lines(ep / "tracks.csv");
  const auto obstacles = lines(ep / "obstacles.csv");
  const auto seen = lines(ep / "obstacle_seen.csv");
  const auto traj = lines(ep / "trajectories.txt");
  ASSERT_FALSE(people.empty());
  EXPECT_EQ(people[0], "frame,time,id,x,y,vx,vy,radius,stationary,visible,hits,reacting");
  EXPECT_EQ(people.size(), 1u + 20u * 10u);  // 2 s at 10 Hz, 10 people
  ASSERT_FALSE(scans.empty());
  EXPECT_EQ(scans[0].rfind("frame,time,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0,r1,", 0), 0u);
  EXPECT_NE(scans[0].find(",r359"), std::string::npos);
  EXPECT_EQ(scans.size(), 21u);
  EXPECT_EQ(std::count(scans[1].begin(), scans[1].end(), ','), 7 + 359);
  ASSERT_FALSE(tracks.empty());
  EXPECT_EQ(tracks[0], "frame,time,id,x,y,vx,vy");
  EXPECT_GT(tracks.size(), 1u);
  EXPECT_LT(tracks.size(), people.size());
  ASSERT_FALSE(obstacles.empty());
  EXPECT_EQ(obstacles[0], "id,type,boundary,cx,cy,radius,hx,hy,angle,vertices");
  const std::size_t n_obstacles = obstacles.size() - 1;
  EXPECT_GE(n_obstacles, 5u + 4u);  // 5..9 random + 4 walls
  EXPECT_EQ(seen.size(), 1u + 20u * n_obstacles);
  EXPECT_EQ(traj.size(), 20u * 10u);
  EXPECT_EQ(traj[0].rfind("0 0 ", 0), 0u);
  EXPECT_NE(slurp(dir / "err").find("20 frames"), std::string::npos) << slurp(dir / "err");
  // Same seed, same bytes.
  ASSERT_EQ(run("run " + scenario + " --seed 3 --duration 2 --out " + (dir / "again").string(),
                (dir / "err2").string()),
            0);
  for (const char* f : {"people.csv", "scans.csv", "tracks.csv", "obstacles.csv", "obstacle_seen.csv"})
    EXPECT_EQ(slurp(ep / f), slurp(dir / "again" / f)) << f;
  fs::remove_all(dir);
}

TEST(SimRunCli, BadScenarioExitsTwoWithMessage) {
  const fs::path dir = temp_dir("bad");
  {
    std::ofstream f(dir / "bad.yaml");
    f << "name: bad\nworld:\n  min: [-5, -5]\n  max: [5, 5]\n  colour: red\n";
  }
  EXPECT_EQ(
      run("run " + (dir / "bad.yaml").string() + " --out " + (dir / "ep").string(), (dir / "err").string()),
      2);
  const std::string err = slurp(dir / "err");
  EXPECT_NE(err.find("bad.yaml:5:"), std::string::npos) << err;
  EXPECT_NE(err.find("colour"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "ep" / "people.csv"));
  EXPECT_EQ(run("run " + (dir / "missing.yaml").string() + " --out " + (dir / "ep").string(),
                (dir / "err").string()),
            2);
  EXPECT_EQ(run("run --help", (dir / "err").string()), 0);
  fs::remove_all(dir);
}

}  // namespace

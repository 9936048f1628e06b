// `crowdsight walkers` end to end on a small hand-made CSV of recorded people (and on seq_eth when
// ../shared is there): outputs, determinism across thread counts, bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WalkersCli, WritesTableSummaryPlotsAndIsDeterministic) {
  const fs::path dir = fs::path(CROWDSIGHT_BINARY_DIR) / "test_out" / "walkers_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "tracks.csv");
    csv << "t,id,x,y\n";
    for (int k = 0; k < 30; ++k) {  // two people crossing at 1.2 m/s, one of them turning
      csv << 0.4 * k << ",1," << 0.48 * k - 6 << ",0\n";
      csv << 0.4 * k << ",2,0," << (k < 15 ? 0.48 * k - 6 : 0.0 + 0.3 * (k - 15)) << "\n";
    }
  }
  const std::string scen = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";
  const std::string base = (dir / "tracks.csv").string() + " " + scen + " --seeds 2 --models reactive,orca";
  ASSERT_EQ(run("walkers " + base + " --jobs 1 --out " + (dir / "a").string()), 0);
  ASSERT_EQ(run("walkers " + base + " --jobs 2 --out " + (dir / "b").string()), 0);
  const std::string table = slurp(dir / "a" / "table.md");
  EXPECT_NE(table.find("| paper | reactive |"), std::string::npos) << table;
  EXPECT_NE(table.find("| paper | orca |"), std::string::npos) << table;
  EXPECT_EQ(table, slurp(dir / "b" / "table.md"));
  const std::string json = slurp(dir / "a" / "summary.json");
  EXPECT_NE(json.find("\"turning\""), std::string::npos);
  EXPECT_NE(json.find("\"ks\""), std::string::npos);
  for (const char* m : {"speed", "turning", "nn_distance", "swerve_obstacle"})
    EXPECT_TRUE(fs::exists(dir / "a" / "plots" / (std::string("walkers_") + m + ".png"))) << m;
  EXPECT_TRUE(fs::exists(dir / "a" / "report.html"));
  // Bad input: a missing dataset gives exit 2 and no table.
  EXPECT_EQ(
      run("walkers " + (dir / "nope.csv").string() + " " + scen + " --seeds 1 --out " + (dir / "c").string()),
      2);
  EXPECT_FALSE(fs::exists(dir / "c" / "table.md"));
}

}  // namespace

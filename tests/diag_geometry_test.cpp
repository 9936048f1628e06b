// End-to-end test of the measurement tool crowdsight-diag-geometry (tools/diag/diag_geometry.cpp): its
// mirror / centre split of the side estimates must agree with how noisy_estimates places them, since
// predictor/README.md's side_estimates row rests on it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string kPaper = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";
const std::string kLog = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/diag_geometry_out.txt";

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int diag(const std::string& args) {
  const int rc =
      std::system((std::string(CROWDSIGHT_DIAG_GEOMETRY) + " " + args + " > " + kLog + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// (mirror, centre) counts of the side rows, person cause then obstacle cause.
std::vector<std::pair<long, long>> side_counts(const std::string& out) {
  std::vector<std::pair<long, long>> v;
  const std::regex re(R"(side estimates away (\d+) \(\d+ % hit\) / toward (\d+))");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
    v.emplace_back(std::stol((*it)[1]), std::stol((*it)[2]));
  return v;
}

}  // namespace

TEST(DiagGeometry, SplitsSideEstimatesAsTheyAreMadeAndRejectsBadInput) {
  ASSERT_EQ(diag(kPaper + " --seeds 2"), 0) << slurp(kLog);
  const auto both = side_counts(slurp(kLog));
  ASSERT_EQ(both.size(), 2u) << slurp(kLog);
  ASSERT_EQ(diag(kPaper + " --seeds 2 --set predictor.side_estimates=turned_away"), 0) << slurp(kLog);
  const auto away = side_counts(slurp(kLog));
  ASSERT_EQ(diag(kPaper + " --seeds 2 --set predictor.side_estimates=turn_centre"), 0) << slurp(kLog);
  const auto centre = side_counts(slurp(kLog));
  ASSERT_EQ(away.size(), 2u);
  ASSERT_EQ(centre.size(), 2u);
  for (int cause = 0; cause < 2; ++cause) {
    // Only mirrors made -> none counted as a centre, and the reverse.
    EXPECT_EQ(away[cause].second, 0) << cause;
    EXPECT_EQ(centre[cause].first, 0) << cause;
    // Clearing and own shadow judge each estimate alone, and the fixed robot's world does not depend on the
    // predictor: both sides kept = the mirrors of one run + the centres of the other.
    EXPECT_EQ(both[cause].first, away[cause].first) << cause;
    EXPECT_EQ(both[cause].second, centre[cause].second) << cause;
    EXPECT_GT(both[cause].first + both[cause].second, 0) << cause;
  }
  // Bad input: exit 2, what was wrong named.
  EXPECT_EQ(diag(kPaper + " --seeds 0"), 2);
  EXPECT_NE(slurp(kLog).find("--seeds"), std::string::npos) << slurp(kLog);
  EXPECT_EQ(diag(kPaper + " --seeds 1 --set predictor.bogus=1"), 2);
  EXPECT_NE(slurp(kLog).find("predictor.bogus"), std::string::npos) << slurp(kLog);
  EXPECT_EQ(diag(std::string(CROWDSIGHT_SOURCE_DIR) + "/no/such.yaml"), 2);
}

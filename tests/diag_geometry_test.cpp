// End-to-end test of the measurement tool crowdsight-diag-geometry (tools/diag/diag_geometry.cpp): its
// mirror / centre split of the side estimates must agree with how noisy_estimates places them, since
// predictor/README.md's side_estimates row rests on it.
#include "cli_util.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace {

using crowdsight::test::run_shell;

const std::string kPaper = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";

crowdsight::test::CliResult diag(const std::string& args) {
  return run_shell(std::string(CROWDSIGHT_DIAG_GEOMETRY) + " " + args + " 2>&1");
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
  const auto run = [](const std::string& extra) {
    const auto r = diag(kPaper + " --seeds 2" + extra);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return side_counts(r.out);
  };
  const auto both = run("");
  ASSERT_EQ(both.size(), 2u);
  const auto away = run(" --set predictor.side_estimates=turned_away");
  const auto centre = run(" --set predictor.side_estimates=turn_centre");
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
  const auto zero = diag(kPaper + " --seeds 0");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.out.find("--seeds"), std::string::npos) << zero.out;
  const auto key = diag(kPaper + " --seeds 1 --set predictor.bogus=1");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.out.find("predictor.bogus: unknown key"), std::string::npos) << key.out;
  const auto missing = diag(std::string(CROWDSIGHT_SOURCE_DIR) + "/no/such.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("no/such.yaml"), std::string::npos) << missing.out;
}

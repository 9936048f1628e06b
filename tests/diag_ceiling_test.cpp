// End-to-end test of the measurement tool crowdsight-diag-ceiling (tools/diag/diag_ceiling.cpp): the
// ceiling's rows restrict one set of swerves to ever smaller ones, so their APs must fall in order, and a
// predictor that makes no estimate leaves its rows at the base rate.
#include "cli_util.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace {

using crowdsight::test::run_shell;

const std::string kCorner = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/occ_corner.yaml";

crowdsight::test::CliResult diag(const std::string& args) {
  return run_shell(std::string(CROWDSIGHT_DIAG_CEILING) + " " + args + " 2>&1");
}

/// The AP column of every table row, in order.
std::vector<double> aps(const std::string& out) {
  std::vector<double> v;
  const std::regex re(R"(\n\| [^|]+ \| ([0-9.]+) \| [0-9.]+ \| [0-9.]+ \| -?[0-9.]+ % \|)");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
    v.push_back(std::stod((*it)[1]));
  return v;
}

}  // namespace

TEST(DiagCeiling, RowsFallInOrderAndNoEstimatesLeaveTheBaseRate) {
  const auto r = diag(kCorner + " --seeds 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;  // exit 1 would mean its ceiling differs from the batch's
  const auto v = aps(r.out);
  // 5 oracle rows, 3 displaced, 3 as posteriors; full (as the batch scores it: without a hidden person's
  // own marks), full crediting them, full without its Incorrect and without its Self obstacles; lidar_only
  // (without its trail of a hidden person), lidar_only crediting it.
  ASSERT_EQ(v.size(), 17u) << r.out;
  EXPECT_GT(v[0], 2 * v[15]) << r.out;  // the corner's ceiling is far above the memory
  EXPECT_LE(v[11], v[12]) << r.out;     // excluding own evidence lowers only positive cells: no AP rises
  EXPECT_LE(v[15], v[16]) << r.out;
  for (int k = 1; k < 5; ++k) EXPECT_LE(v[k], v[k - 1]) << k << "\n" << r.out;
  EXPECT_LT(v[4], v[3]) << r.out;   // the corner is bigger than its contacts' 0.4 m discs
  EXPECT_LT(v[7], v[4]) << r.out;   // 0.3 m off, most of a contact's cells are missed
  EXPECT_GT(v[10], v[7]) << r.out;  // drawing the posterior instead recovers some
  EXPECT_NE(r.out.find("| 100.0 % |"), std::string::npos) << r.out;
  // Nothing estimated: the restricted oracles mark nothing, AP = the base rate (the same for both).
  const auto none =
      diag(kCorner + " --seeds 2 --set predictor.enable_front=false --set predictor.enable_side=false");
  ASSERT_EQ(none.exit_code, 0) << none.out;
  const auto w = aps(none.out);
  ASSERT_EQ(w.size(), 17u) << none.out;
  EXPECT_DOUBLE_EQ(w[0], v[0]);  // the ceiling does not depend on the predictor
  EXPECT_DOUBLE_EQ(w[1], w[2]);
  EXPECT_DOUBLE_EQ(w[1], w[3]);
  for (int k = 4; k < 15; ++k) EXPECT_DOUBLE_EQ(w[1], w[k]) << k;  // the predictor draws nothing either
  EXPECT_LT(w[1], 0.2 * w[0]);
  // Bad input: exit 2, what was wrong named.
  const auto key = diag(kCorner + " --seeds 1 --set predictor.bogus=1");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.out.find("predictor.bogus: unknown key"), std::string::npos) << key.out;
}

// End-to-end test of the measurement tool crowdsight-diag-combine (tools/diag/diag_combine.cpp): its exact
// columns are the batch's own APs of full, lidar_only and combined on the same seeds, and the in-sample
// bound ranks the pairs of levels at least as well as either source's levels alone.
#include "cli_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace {

using crowdsight::test::run_shell;

const std::string kCorner = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/occ_corner.yaml";

crowdsight::test::CliResult diag(const std::string& args) {
  return run_shell(std::string(CROWDSIGHT_DIAG_COMBINE) + " " + args + " 2>&1");
}

/// The six numbers of the tool's one table row: full, lidar_only, combined, full and lidar_only in levels,
/// the bound.
std::vector<double> row(const std::string& out) {
  std::vector<double> v;
  const std::regex re(
      R"(\n\| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|)");
  std::smatch m;
  if (std::regex_search(out, m, re))
    for (int k = 1; k <= 6; ++k) v.push_back(std::stod(m[k]));
  return v;
}

/// occupancy.<variant>.ap of a batch's summary.json.
double summary_ap(const std::string& json, const std::string& variant) {
  const auto at = json.find("\"occupancy\": {");
  const std::regex re("\"" + variant + R"(": \{\s*"ap": ([0-9.]+))");
  std::smatch m;
  const std::string tail = at == std::string::npos ? std::string() : json.substr(at);
  return std::regex_search(tail, m, re) ? std::stod(m[1]) : -1.0;
}

}  // namespace

TEST(DiagCombine, ExactColumnsAreTheBatchsAndTheBoundIsAtLeastEitherSource) {
  const auto r = diag(kCorner + " --seeds 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;  // exit 1 would mean its two passes differ
  const auto v = row(r.out);
  ASSERT_EQ(v.size(), 6u) << r.out;
  const auto dir = crowdsight::test::temp_dir("diag_combine");
  const auto b =
      crowdsight::test::cli("batch " + kCorner + " --seeds 2 --no-ablations --out " + dir.string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const std::string json = crowdsight::test::read(dir / "summary.json");
  EXPECT_NEAR(v[0], summary_ap(json, "full"), 6e-5) << r.out;
  EXPECT_NEAR(v[1], summary_ap(json, "lidar_only"), 6e-5) << r.out;
  EXPECT_NEAR(v[2], summary_ap(json, "combined"), 6e-5) << r.out;
  EXPECT_GE(v[5] + 1e-4, std::max(v[3], v[4])) << r.out;
  EXPECT_GT(v[0], v[1]) << r.out;  // at the corner v2 beats the memory even on two seeds
  // Nothing drawn by the predictor: full is the base rate and the bound ranks the memory's levels alone.
  const auto none =
      diag(kCorner + " --seeds 2 --set predictor.enable_front=false --set predictor.enable_side=false");
  ASSERT_EQ(none.exit_code, 0) << none.out;
  const auto w = row(none.out);
  ASSERT_EQ(w.size(), 6u) << none.out;
  EXPECT_DOUBLE_EQ(w[1], v[1]);  // the memory does not depend on the predictor
  EXPECT_DOUBLE_EQ(w[2], w[1]);  // max(0, memory) is the memory
  EXPECT_LT(w[0], v[0]);
  EXPECT_GE(w[5] + 1e-4, w[4]) << none.out;
  // Bad input: exit 2, what was wrong named.
  const auto key = diag(kCorner + " --seeds 1 --set predictor.bogus=1");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.out.find("predictor.bogus: unknown key"), std::string::npos) << key.out;
}

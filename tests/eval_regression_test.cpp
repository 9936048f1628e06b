// Accuracy regression: a 16-seed batch of the paper scenario against tests/baseline/paper16.json.
// Fails when accuracy worsens beyond the tolerances stored in the baseline (improvements pass).
// Tolerances: 16 seeds give ~1200 predictions clustered by layout, so seed-to-seed noise after an
// unrelated simulator change is ~2-3 points of incorrect %; 4 points / 0.05 recall flag real losses.
// When a change legitimately moves the numbers, copy the candidate this test writes to
//   <build>/eval_regression/paper16.candidate.json
// over tests/baseline/paper16.json and give the reason in the commit message.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A top-level (two-space indented) numeric field of our JSON files; NaN if absent or null.
double number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\n  \"" + key + "\": (-?[0-9.eE+-]+)"))) return std::nan("");
  return std::stod(m[1]);
}

}  // namespace

TEST(EvalRegression, Paper16SeedsNoWorseThanBaseline) {
  const fs::path out = fs::path(CROWDSIGHT_BINARY_DIR) / "eval_regression";
  fs::remove_all(out);
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " batch " + CROWDSIGHT_SOURCE_DIR +
                          "/scenarios/paper.yaml --seeds 16 --no-ablations --no-progress --out " +
                          out.string() + " > " + (out.string() + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << slurp(out.string() + ".log");
  const std::string got = slurp(out / "summary.json");
  const std::string base = slurp(fs::path(CROWDSIGHT_SOURCE_DIR) / "tests/baseline/paper16.json");

  const double predictions = number(got, "predictions"), incorrect = number(got, "incorrect_pct"),
               unseen = number(got, "unseen_pct"), recall = number(got, "hidden_recall"),
               unseen_err = number(got, "mean_error_unseen_m");
  {  // candidate baseline for a deliberate update
    std::ofstream c(out / "paper16.candidate.json");
    c << "{\n  \"scenario\": \"scenarios/paper.yaml\",\n  \"first_seed\": 0,\n  \"seeds\": 16,\n"
      << "  \"predictions\": " << predictions << ",\n  \"incorrect_pct\": " << incorrect
      << ",\n  \"unseen_pct\": " << unseen << ",\n  \"hidden_recall\": " << recall
      << ",\n  \"mean_error_unseen_m\": " << unseen_err
      << ",\n  \"tol_incorrect_pp\": 4.0,\n  \"tol_unseen_pp\": 2.0,\n  \"tol_recall\": 0.05,\n"
      << "  \"tol_error_m\": 0.05,\n  \"tol_predictions_ratio\": 2.0\n}\n";
  }
  ASSERT_FALSE(base.empty()) << "tests/baseline/paper16.json missing";
  // Accuracy may only get better, within the stated tolerances.
  EXPECT_LE(incorrect, number(base, "incorrect_pct") + number(base, "tol_incorrect_pp"));
  EXPECT_GE(unseen, number(base, "unseen_pct") - number(base, "tol_unseen_pp"));
  EXPECT_GE(recall, number(base, "hidden_recall") - number(base, "tol_recall"));
  EXPECT_LE(unseen_err, number(base, "mean_error_unseen_m") + number(base, "tol_error_m"));
  // The predictor still predicts about as much (a silent pipeline would otherwise pass).
  const double ratio = number(base, "tol_predictions_ratio");
  EXPECT_GE(predictions, number(base, "predictions") / ratio);
  EXPECT_LE(predictions, number(base, "predictions") * ratio);
}

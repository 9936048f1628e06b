// Accuracy regression: a 16-seed batch of the paper scenario against tests/baseline/paper16.json.
// Fails when accuracy worsens beyond the tolerances stored in the baseline (improvements pass).
// Tolerances: 16 seeds give ~1200 predictions clustered by layout, so seed-to-seed noise after an
// unrelated simulator change is ~2-3 points of incorrect %; 4 points / 0.05 recall flag real losses.
// When a change legitimately moves the numbers, copy the candidate this test writes to
//   <build>/eval_regression/paper16.candidate.json
// over tests/baseline/paper16.json and give the reason in the commit message.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using Json = nlohmann::ordered_json;

/// A top-level numeric field; NaN if absent, null or not a number.
double number(const Json& json, const std::string& key) {
  const auto it = json.find(key);
  return it != json.end() && it->is_number() ? it->get<double>() : std::nan("");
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
  const Json got = Json::parse(slurp(out / "summary.json"));
  const std::string base_text = slurp(fs::path(CROWDSIGHT_SOURCE_DIR) / "tests/baseline/paper16.json");
  ASSERT_FALSE(base_text.empty()) << "tests/baseline/paper16.json missing";
  const Json base = Json::parse(base_text);

  const double predictions = number(got, "predictions"), incorrect = number(got, "incorrect_pct"),
               unseen = number(got, "unseen_pct"), recall = number(got, "hidden_recall"),
               unseen_err = number(got, "mean_error_unseen_m");
  {  // candidate baseline for a deliberate update (the tolerances are kept from the baseline)
    Json c{{"scenario", "scenarios/paper.yaml"},
           {"first_seed", 0},
           {"seeds", 16},
           {"predictions", got.value("predictions", Json())},
           {"incorrect_pct", got.value("incorrect_pct", Json())},
           {"unseen_pct", got.value("unseen_pct", Json())},
           {"hidden_recall", got.value("hidden_recall", Json())},
           {"mean_error_unseen_m", got.value("mean_error_unseen_m", Json())}};
    for (const char* tol :
         {"tol_incorrect_pp", "tol_unseen_pp", "tol_recall", "tol_error_m", "tol_predictions_ratio"})
      c[tol] = base.value(tol, Json(nullptr));
    std::ofstream(out / "paper16.candidate.json") << c.dump(2) << "\n";
  }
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

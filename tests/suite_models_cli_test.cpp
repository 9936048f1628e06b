// `crowdsight suite --walker-models` end to end (issue 13 item 4, eval/README.md section 15): every
// scenario once per walker model, one comparison row per (scenario, model), the same bytes for any
// --jobs, and a bad model name refused before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using crowdsight::test::cli;

fs::path temp_dir(const std::string& name) {
  return crowdsight::test::temp_dir("suite_" + name);
}

// A tiny scenario: paper.yaml's room, 6 people, 12 s.
const char* kTiny =
    "name: tiny\nduration: 12\nworld: {min: [-5, -5], max: [5, 5], walls: true}\n"
    "obstacles:\n  - random: {count: [3, 4], size: [0.4, 1.0], box_fraction: 0.5, keepout: 0.9, margin: "
    "0.5}\n"
    "people:\n  - random: {count: 6, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}\n"
    "robot: {pose: [0, 0, 0], radius: 0.25}\n"
    "lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}\ntracker: {min_hits: 2}\n";

}  // namespace

TEST(SuiteModelsCli, OneRowPerScenarioAndModelSameBytesAnyJobs) {
  const fs::path d = temp_dir("models");
  const fs::path yaml = d / "tiny.yaml";
  std::ofstream(yaml) << kTiny;
  std::string json_by_jobs[2];
  for (int jobs : {1, 2}) {
    const fs::path out = d / ("out" + std::to_string(jobs));
    const auto r =
        cli("suite " + yaml.string() + " --seeds 2 --no-ablations --walker-models reactive,orca --jobs " +
            std::to_string(jobs) + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    // A progress line per (scenario, model).
    EXPECT_THAT(r.out, HasSubstr("[suite] 1/2 " + yaml.string() + " walker.model=reactive"));
    EXPECT_THAT(r.out, HasSubstr("[suite] 2/2 " + yaml.string() + " walker.model=orca"));
    ASSERT_TRUE(fs::exists(out / "tiny" / "reactive" / "summary.json"));
    ASSERT_TRUE(fs::exists(out / "tiny" / "orca" / "summary.json"));
    const std::string text = crowdsight::test::read(out / "comparison.json");
    const auto j = nlohmann::json::parse(text);
    ASSERT_TRUE(j.contains("walker_models")) << text;
    const auto& rows = j["walker_models"];
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0]["scenario"], "tiny");
    EXPECT_EQ(rows[0]["walker_model"], "reactive");
    EXPECT_EQ(rows[1]["walker_model"], "orca");
    for (const auto& row : rows) {
      EXPECT_EQ(row["seeds"], 2);
      EXPECT_TRUE(row["full_predictions"].is_number());
      for (const char* v : {"full", "paper", "lidar_only", "prior"}) {
        ASSERT_TRUE(row["variants"].contains(v)) << v;
        const auto& m = row["variants"][v];
        EXPECT_TRUE(m["ap"].is_number()) << v;
        for (const char* k :
             {"paper_table_incorrect_pct", "per_frame_incorrect_pct", "ap", "never_seen_recall_matched"})
          EXPECT_TRUE(m.contains(k) && m.contains(std::string(k) + "_ci95")) << v << " " << k;
      }
      EXPECT_TRUE(row["variants"]["full"]["per_frame_incorrect_pct"].is_number());
      EXPECT_TRUE(row["variants"]["full"]["paper_table_incorrect_pct_ci95"].is_array());
      EXPECT_TRUE(
          row["variants"]["prior"]["per_frame_incorrect_pct"].is_null());  // the prior predicts nothing
    }
    // The model was really applied: orca walkers give other episodes than reactive ones.
    const auto a = nlohmann::json::parse(crowdsight::test::read(out / "tiny" / "reactive" / "summary.json"));
    const auto b = nlohmann::json::parse(crowdsight::test::read(out / "tiny" / "orca" / "summary.json"));
    EXPECT_NE(a["result_hash"], b["result_hash"]);
    EXPECT_NE(a["per_frame"]["predictions"], b["per_frame"]["predictions"]);
    const std::string md = crowdsight::test::read(out / "comparison.md");
    EXPECT_THAT(md, HasSubstr("## Walker models"));
    EXPECT_THAT(md, HasSubstr("| tiny | reactive |"));
    EXPECT_THAT(md, HasSubstr("| tiny | orca |"));
    EXPECT_THAT(md, HasSubstr("### At a glance"));
    // Paths aside, the output does not depend on --jobs.
    std::string t = text;
    for (std::size_t at = 0; (at = t.find(out.string(), at)) != std::string::npos;)
      t.replace(at, out.string().size(), "OUT");
    json_by_jobs[jobs - 1] = t;
  }
  EXPECT_EQ(json_by_jobs[0], json_by_jobs[1]);
  fs::remove_all(d);
}

TEST(SuiteModelsCli, BadModelIsRefusedBeforeAnythingRuns) {
  const fs::path d = temp_dir("badmodel");
  const fs::path yaml = d / "tiny.yaml";
  std::ofstream(yaml) << kTiny;
  const fs::path out = d / "out";
  auto r = cli("suite " + yaml.string() + " --seeds 2 --walker-models reactive,orcx --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(
      r.out,
      HasSubstr("--walker-models orcx: walker.model: expected reactive, social_force or orca, got 'orcx'"));
  EXPECT_THAT(r.out, Not(HasSubstr("[suite] 1/")));  // checked before the first batch
  EXPECT_FALSE(fs::exists(out / "tiny"));
  EXPECT_FALSE(fs::exists(out / "comparison.json"));
  r = cli("suite " + yaml.string() + " --seeds 2 --walker-models orca,orca --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--walker-models: a model twice"));
  r = cli("suite " + yaml.string() + " --seeds 2 --walker-models reactive, --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--walker-models: empty name"));
  r = cli("suite " + yaml.string() + " --seeds 2 --set walker.model --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--set: expected KEY=VALUE"));
  r = cli("batch " + yaml.string() + " --seeds 1 --set walker.model=sf --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--set walker.model=sf: walker.model: expected reactive"));
  EXPECT_FALSE(fs::exists(out / "comparison.json"));
  fs::remove_all(d);
}

TEST(SuiteModelsCli, BatchSetChangesTheConfigurationAndIsRefusedOnTheSameOut) {
  const fs::path d = temp_dir("batchset");
  const fs::path yaml = d / "tiny.yaml";
  std::ofstream(yaml) << kTiny;
  const fs::path out = d / "out";
  auto r = cli("batch " + yaml.string() + " --seeds 1 --no-ablations --no-progress --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The same directory with walkers changed from the command line: not mixed in.
  r = cli("batch " + yaml.string() +
          " --seeds 1 --no-ablations --no-progress --set walker.model=orca --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--set values"));
  fs::remove_all(d);
}

// A batch run with --set records the overrides in manifest.json ("set", in order), so a later
// `crowdsight report DIR` simulates its sample frames with the same scenario; a batch without them
// writes no "set" (older manifests stay byte-identical); a corrupt "set" is refused with exit 2.
TEST(SuiteModelsCli, BatchRecordsItsSetValuesForTheReport) {
  const fs::path d = temp_dir("set_manifest");
  const fs::path yaml = d / "tiny.yaml";
  std::ofstream(yaml) << kTiny;
  const fs::path with = d / "with", without = d / "without";
  auto r = cli("batch " + yaml.string() +
               " --seeds 1 --no-ablations --set walker.model=orca --set walker.route=astar --out " +
               with.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto m = nlohmann::json::parse(crowdsight::test::read(with / "manifest.json"));
  ASSERT_TRUE(m.contains("set")) << m.dump();
  EXPECT_EQ(m["set"], nlohmann::json::array({"walker.model=orca", "walker.route=astar"}));
  r = cli("report " + with.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;

  r = cli("batch " + yaml.string() + " --seeds 1 --no-ablations --out " + without.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_FALSE(nlohmann::json::parse(crowdsight::test::read(without / "manifest.json")).contains("set"));

  auto bad = m;
  bad["set"] = nlohmann::json::array({"walker.model"});  // no '='
  std::ofstream(with / "manifest.json") << bad.dump(2);
  r = cli("report " + with.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("manifest.json"));
  EXPECT_THAT(r.out, HasSubstr("set"));
}

// `validate` and `run` take the same --set: a bad value is blamed on the option, exit 2; a good one
// is applied (run's walker summary line comes from the orca episode).
TEST(SuiteModelsCli, ValidateAndRunTakeSet) {
  const fs::path d = temp_dir("set_run");
  const fs::path yaml = d / "tiny.yaml";
  std::ofstream(yaml) << kTiny;
  auto r = cli("validate " + yaml.string() + " --set walker.model=orcx");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--set walker.model=orcx"));
  r = cli("validate " + yaml.string() + " --set walker.model=orca");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  r = cli("run " + yaml.string() + " --duration 2 --set walker.model=orcx --out " + (d / "bad").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_FALSE(fs::exists(d / "bad" / "people.csv"));
  const auto a = cli("run " + yaml.string() + " --duration 4 --out " + (d / "reactive").string());
  const auto b =
      cli("run " + yaml.string() + " --duration 4 --set walker.model=orca --out " + (d / "orca").string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(b.exit_code, 0) << b.out;
  EXPECT_NE(crowdsight::test::read(d / "reactive" / "people.csv"),
            crowdsight::test::read(d / "orca" / "people.csv"));
}

// crowdsight batch / merge end to end: determinism over --jobs, shards merged == one run, resume
// after SIGKILL, refusal on a changed configuration, output schemas.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::path(CROWDSIGHT_BINARY_DIR) / "eval_batch_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The paper scenario shortened to `duration` seconds (same layout generators).
fs::path short_scenario(const fs::path& dir, int duration, const std::string& name = "short.yaml") {
  std::string y = slurp(fs::path(CROWDSIGHT_SOURCE_DIR) / "scenarios/paper.yaml");
  y = std::regex_replace(y, std::regex("duration: *[0-9.]+"), "duration: " + std::to_string(duration));
  const fs::path p = dir / name;
  std::ofstream(p) << y;
  return p;
}

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string field(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\n  \"" + key + "\": (\"[^\"]*\"|[^,\n]+)"))) return "";
  return m[1];
}

std::string result_hash(const fs::path& out) {
  return field(slurp(out / "summary.json"), "result_hash");
}

/// summary.json without the run-dependent `run` object.
std::string summary_sans_run(const fs::path& out) {
  return std::regex_replace(slurp(out / "summary.json"), std::regex("\n  \"run\": [^\n]*"), "");
}

std::size_t seed_files(const fs::path& out) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "seeds", ec))
    if (e.path().extension() == ".txt") ++n;
  return n;
}

}  // namespace

TEST(EvalBatch, ResultHashDoesNotDependOnJobs) {
  const auto d = work_dir("jobs");
  const auto sc = short_scenario(d, 8);
  std::string hashes[3];
  const int jobs[3] = {1, 2, 8};
  for (int i = 0; i < 3; ++i) {
    const auto out = d / ("j" + std::to_string(jobs[i]));
    ASSERT_EQ(run("batch " + sc.string() + " --seeds 6 --jobs " + std::to_string(jobs[i]) + " --out " +
                      out.string(),
                  d / "log.txt"),
              0)
        << slurp(d / "log.txt");
    hashes[i] = result_hash(out);
    EXPECT_EQ(hashes[i].size(), 66u);  // 64 hex digits in quotes
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
  EXPECT_EQ(summary_sans_run(d / "j1"), summary_sans_run(d / "j8"));
  EXPECT_EQ(slurp(d / "j1" / "predictions.csv"), slurp(d / "j2" / "predictions.csv"));
  // A different seed range gives a different hash (the hash is not constant).
  ASSERT_EQ(
      run("batch " + sc.string() + " --seeds 6 --first-seed 1 --out " + (d / "f1").string(), d / "log.txt"),
      0);
  EXPECT_NE(result_hash(d / "f1"), hashes[0]);
}

TEST(EvalBatch, ShardsMergedEqualOneRun) {
  const auto d = work_dir("shards");
  const auto sc = short_scenario(d, 8);
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 7 --jobs 2 --out " + (d / "one").string(), d / "log.txt"),
            0);
  std::string dirs;
  for (int k = 0; k < 3; ++k) {
    const auto out = d / ("s" + std::to_string(k));
    ASSERT_EQ(run("batch " + sc.string() + " --seeds 7 --jobs 1 --shard " + std::to_string(k) + "/3 --out " +
                      out.string(),
                  d / "log.txt"),
              0)
        << slurp(d / "log.txt");
    EXPECT_EQ(seed_files(out), k == 0 ? 3u : 2u);
    dirs += " " + out.string();
  }
  EXPECT_NE(result_hash(d / "s0"), result_hash(d / "one"));
  // Missing a shard: refused.
  EXPECT_EQ(run("merge " + (d / "s0").string() + " " + (d / "s1").string() + " --out " + (d / "bad").string(),
                d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("in none of the inputs"), std::string::npos) << slurp(d / "log.txt");
  ASSERT_EQ(run("merge" + dirs + " --out " + (d / "merged").string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  EXPECT_EQ(result_hash(d / "merged"), result_hash(d / "one"));
  EXPECT_EQ(summary_sans_run(d / "merged"), summary_sans_run(d / "one"));
  for (const char* f : {"predictions.csv", "scatter.csv", "cost_bins.csv", "table.md", "ablations.md"})
    EXPECT_EQ(slurp(d / "merged" / f), slurp(d / "one" / f)) << f;
}

TEST(EvalBatch, ResumeAfterSigkillGivesTheUninterruptedResult) {
  const auto d = work_dir("resume");
  const auto sc = short_scenario(d, 30);
  const int seeds = 10;
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 10 --jobs 2 --out " + (d / "ref").string(), d / "log.txt"),
            0);
  const auto out = d / "killed";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    const std::string o = out.string(), s = sc.string();
    execl(CROWDSIGHT_CLI, CROWDSIGHT_CLI, "batch", s.c_str(), "--seeds", "10", "--jobs", "1", "--out",
          o.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (seed_files(out) < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch finished before it could be killed";
  const std::size_t done = seed_files(out);
  EXPECT_GE(done, 2u);
  EXPECT_LT(done, static_cast<std::size_t>(seeds));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // Damage one finished seed file: it must be redone, not trusted.
  {
    const auto victim = out / "seeds" / "seed_00000000.txt";
    const std::string text = slurp(victim);
    std::ofstream(victim, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  }
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 10 --jobs 2 --out " + out.string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  const std::string log = slurp(d / "log.txt");
  EXPECT_NE(log.find(std::to_string(done - 1) + " seed(s) already done"), std::string::npos) << log;
  EXPECT_EQ(result_hash(out), result_hash(d / "ref"));
  EXPECT_EQ(summary_sans_run(out), summary_sans_run(d / "ref"));
  // A rerun of a complete directory runs nothing and changes nothing.
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 10 --out " + out.string(), d / "log.txt"), 0);
  EXPECT_NE(slurp(d / "log.txt").find("10 seed(s) already done, 0 to run"), std::string::npos);
  EXPECT_EQ(result_hash(out), result_hash(d / "ref"));
}

TEST(EvalBatch, RefusesAChangedConfiguration) {
  const auto d = work_dir("refuse");
  const auto sc = short_scenario(d, 5);
  const auto out = d / "out";
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 2 --out " + out.string(), d / "log.txt"), 0);
  short_scenario(d, 6);  // same path, different content
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 2 --out " + out.string(), d / "log.txt"), 2);
  EXPECT_NE(slurp(d / "log.txt").find("different configuration"), std::string::npos) << slurp(d / "log.txt");
  EXPECT_NE(slurp(d / "log.txt").find("scenario file content"), std::string::npos);
  short_scenario(d, 5);  // back to the original: accepted again, nothing to run
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 2 --out " + out.string(), d / "log.txt"), 0);
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 2 --no-ablations --out " + out.string(), d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("variants"), std::string::npos) << slurp(d / "log.txt");
}

TEST(EvalBatch, CliEndToEndOutputsAndSchemas) {
  const auto d = work_dir("cli");
  const auto sc = short_scenario(d, 20);
  const auto out = d / "out";
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 3 --out " + out.string(), d / "log.txt"), 0);
  const std::string log = slurp(d / "log.txt");
  EXPECT_NE(log.find("3/3 seeds"), std::string::npos) << log;
  EXPECT_NE(log.find("s wall"), std::string::npos) << log;
  auto first_line = [&](const char* f) {
    const std::string s = slurp(out / f);
    return s.substr(0, s.find('\n'));
  };
  EXPECT_EQ(
      first_line("predictions.csv"),
      "seed,time,x,y,distance,band,class,error,cost,timestamp,kind,source_track,sampling,pred_id,fused_count,"
      "entity");
  EXPECT_EQ(first_line("scatter.csv"), "error,cost,class");
  EXPECT_EQ(first_line("cost_bins.csv"), "sampling,class,cost_min,cost_max,count,mean_error_m");
  const std::string js = slurp(out / "summary.json");
  for (const char* k : {"scenario", "first_seed", "seeds", "predictions", "bands", "incorrect_pct",
                        "mean_error_m", "hidden_recall", "lead_time_s_median", "ablations", "result_hash"})
    EXPECT_FALSE(field(js, k).empty()) << k;
  EXPECT_EQ(field(js, "seeds"), "3");
  for (const char* v : {"no_clearing", "no_fusion", "no_decay", "front_only", "side_only", "lidar_only"})
    EXPECT_NE(js.find(std::string("\"") + v + "\": {"), std::string::npos) << v;
  // Each band's percentages sum to 100 (or the band is empty).
  std::regex band(
      "\"count\": ([0-9]+), \"agent_pct\": ([0-9.null]+), \"obstacle_pct\": ([0-9.null]+), "
      "\"incorrect_pct\": ([0-9.null]+), \"unseen_pct\": ([0-9.null]+)");
  int bands = 0;
  for (auto it = std::sregex_iterator(js.begin(), js.end(), band); it != std::sregex_iterator(); ++it) {
    ++bands;
    if ((*it)[1] == "0") continue;
    double sum = 0;
    for (int i = 2; i <= 5; ++i) sum += std::stod((*it)[i]);
    EXPECT_NEAR(sum, 100.0, 0.05);
  }
  EXPECT_EQ(bands, 6 * 3);  // headline + first + frame
  const std::string table = slurp(out / "table.md");
  EXPECT_NE(table.find("| 0.0-0.5 |"), std::string::npos);
  EXPECT_NE(table.find("| 2.5-3.0 |"), std::string::npos);
  EXPECT_NE(table.find("66.67"), std::string::npos);  // the paper's numbers are beside ours
  // Bad input: exit code 2 with a message.
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 3 --shard 3/3 --out " + (d / "x").string(), d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("shard"), std::string::npos);
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 3 --shard two --out " + (d / "x").string(), d / "log.txt"),
            2);
  EXPECT_EQ(run("batch " + (d / "missing.yaml").string() + " --out " + (d / "x").string(), d / "log.txt"), 2);
  EXPECT_EQ(run("merge " + (d / "nothing").string() + " --out " + (d / "x").string(), d / "log.txt"), 2);
}

TEST(EvalBatch, EvalSectionSetsRangeBandsAndCell) {
  // range_m 3 with 0.4 m bands: ceil(7.5) = 8 bands, the last one 2.8-3.0 m; no paper columns.
  const auto d = work_dir("eval_section");
  const auto sc = short_scenario(d, 4);
  std::ofstream(sc, std::ios::app)
      << "\neval: {range_m: 3.0, band_width_m: 0.4, cell_m: 0.2, correct_radius_m: 0.3}\n";
  std::string dirs;
  for (int k = 0; k < 2; ++k) {
    const auto out = d / ("s" + std::to_string(k));
    ASSERT_EQ(run("batch " + sc.string() + " --seeds 2 --no-ablations --shard " + std::to_string(k) +
                      "/2 --out " + out.string(),
                  d / "log.txt"),
              0)
        << slurp(d / "log.txt");
    dirs += " " + out.string();
  }
  // Merge rebuilds the settings from the manifest (not the defaults).
  ASSERT_EQ(run("merge" + dirs + " --out " + (d / "m").string(), d / "log.txt"), 0) << slurp(d / "log.txt");
  const std::string s = slurp(d / "m" / "summary.json");
  EXPECT_NE(s.find("\"correct_radius_m\": 0.3, \"band_width_m\": 0.4, \"max_range_m\": 3.0, \"cell_m\": 0.2"),
            std::string::npos)
      << s;
  const std::string bands = s.substr(s.find("\"bands\": ["));
  const std::string first_bands = bands.substr(0, bands.find(']'));
  std::ptrdiff_t n = 0;
  for (std::size_t p = 0; (p = first_bands.find("\"min_m\"", p)) != std::string::npos; ++p) ++n;
  EXPECT_EQ(n, 8) << first_bands;
  EXPECT_NE(first_bands.find("{\"min_m\": 2.8, \"max_m\": 3"), std::string::npos) << first_bands;
  const std::string table = slurp(d / "m" / "table.md");
  EXPECT_NE(table.find("| 2.8-3.0 |"), std::string::npos) << table;
  EXPECT_EQ(table.find("| paper |"), std::string::npos) << table;
}

TEST(EvalBatch, ScoringRangeDefaultsToTheLidarRange) {
  // No eval: section, lidar.range_max 2.5: the table stops at 2.5 m (5 bands), not at a fixed 3 m.
  const auto d = work_dir("eval_default_range");
  const auto sc = short_scenario(d, 4);
  std::string y = slurp(sc);
  y = std::regex_replace(y, std::regex("range_max: *3\\.0"), "range_max: 2.5");
  std::ofstream(sc) << y;
  ASSERT_EQ(
      run("batch " + sc.string() + " --seeds 1 --no-ablations --out " + (d / "o").string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  EXPECT_NE(slurp(d / "log.txt").find("predictions within 2.5 m"), std::string::npos) << slurp(d / "log.txt");
  const std::string s = slurp(d / "o" / "summary.json");
  EXPECT_NE(s.find("\"max_range_m\": 2.5"), std::string::npos) << s;
  const std::string table = slurp(d / "o" / "table.md");
  EXPECT_NE(table.find("| 2.0-2.5 |"), std::string::npos) << table;
  EXPECT_EQ(table.find("| 2.5-3.0 |"), std::string::npos) << table;
}

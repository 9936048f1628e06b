// crowdsight batch / merge end to end: determinism over --jobs, shards merged == one run, resume
// after SIGKILL, refusal on a changed configuration, output schemas, manifest errors. summary.json and
// manifest.json are read with nlohmann-json, as any consumer would.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/hashing.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

using Json = nlohmann::ordered_json;

/// DIR/summary.json parsed; a parse error fails the calling test.
Json summary(const fs::path& out) {
  return Json::parse(slurp(out / "summary.json"));
}

std::string result_hash(const fs::path& out) {
  return summary(out).value("result_hash", "");
}

/// summary.json without the run-dependent `run` object.
Json summary_sans_run(const fs::path& out) {
  Json j = summary(out);
  j.erase("run");
  return j;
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
    EXPECT_EQ(hashes[i].size(), 64u);  // 64 hex digits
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
  // Like batch, merge draws the report.
  EXPECT_TRUE(fs::exists(d / "merged" / "report.html"));
  EXPECT_TRUE(fs::exists(d / "merged" / "plots" / "bands.png"));
  // Overlapping inputs are merged, with a note.
  ASSERT_EQ(
      run("merge" + dirs + " " + (d / "s0").string() + " --out " + (d / "merged2").string(), d / "log.txt"),
      0);
  EXPECT_NE(slurp(d / "log.txt").find("is given twice"), std::string::npos) << slurp(d / "log.txt");
  EXPECT_EQ(result_hash(d / "merged2"), result_hash(d / "one"));
  // A damaged seed file is named, not reported as absent.
  std::ofstream(d / "s1" / "seeds" / "seed_00000001.txt") << "damaged\n";
  EXPECT_EQ(run("merge" + dirs + " --out " + (d / "bad2").string(), d / "log.txt"), 2);
  EXPECT_NE(slurp(d / "log.txt")
                .find("damaged or of another configuration (rerun its shard to redo it): " +
                      (d / "s1" / "seeds" / "seed_00000001.txt").string()),
            std::string::npos)
      << slurp(d / "log.txt");
  EXPECT_FALSE(fs::exists(d / "bad2"));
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
  EXPECT_NE(slurp(d / "log.txt").find("the content of " + sc.string() + " (hash "), std::string::npos)
      << slurp(d / "log.txt");
  // The same file with another --set: the message names the --set values.
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 2 --set duration=2 --out " + out.string(), d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("--set values (none -> duration=2)"), std::string::npos)
      << slurp(d / "log.txt");
  short_scenario(d, 5);  // back to the original: accepted again, nothing to run
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 2 --out " + out.string(), d / "log.txt"), 0);
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 2 --no-ablations --out " + out.string(), d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("variants"), std::string::npos) << slurp(d / "log.txt");
}

TEST(EvalBatch, OverridesAreNamedWhereverTheScenarioIs) {
  const auto d = work_dir("overrides");
  const auto sc = short_scenario(d, 5);
  ASSERT_EQ(
      run("batch " + sc.string() + " --seeds 2 --set predictor.retention_s=2 --out " + (d / "a").string(),
          d / "log.txt"),
      0)
      << slurp(d / "log.txt");
  EXPECT_NE(slurp(d / "a" / "table.md").find("` with `--set predictor.retention_s=2`, seeds 0–1"),
            std::string::npos)
      << slurp(d / "a" / "table.md");
  EXPECT_NE(
      slurp(d / "a" / "ablations.md").find("with `--set predictor.retention_s=2`: `full` is the predictor"),
      std::string::npos);
  EXPECT_NE(slurp(d / "a" / "summary.json").find("\"set\": [\n    \"predictor.retention_s=2\"\n  ]"),
            std::string::npos);
  EXPECT_NE(slurp(d / "a" / "report.html").find("run with <code>--set predictor.retention_s=2</code>"),
            std::string::npos);
  // Without overrides none of it (summaries of earlier runs stay byte-identical).
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 2 --out " + (d / "b").string(), d / "log.txt"), 0);
  EXPECT_EQ(slurp(d / "b" / "summary.json").find("\"set\""), std::string::npos);
  EXPECT_EQ(slurp(d / "b" / "table.md").find("--set"), std::string::npos);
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
      "entity,class_location");
  EXPECT_EQ(first_line("scatter.csv"), "error,cost,class");
  EXPECT_EQ(first_line("cost_bins.csv"), "sampling,class,cost_min,cost_max,count,mean_error_m");
  const std::string text = slurp(out / "summary.json");
  const Json js = Json::parse(text);
  for (const char* k : {"scenario", "first_seed", "seeds", "predictions", "bands", "incorrect_pct",
                        "mean_error_m", "hidden_recall", "lead_time_s_median", "ablations", "result_hash"})
    EXPECT_TRUE(js.contains(k) && !js[k].is_null()) << k;
  // The documented field order (eval/README.md section 7) is kept.
  std::vector<std::string> keys;
  for (const auto& [k, v] : js.items()) keys.push_back(k);
  const std::vector<std::string> expected_keys{"scenario",
                                               "scenario_name",
                                               "first_seed",
                                               "seeds",
                                               "frames",
                                               "sampling_mode",
                                               "predictions",
                                               "beyond_range",
                                               "obstacle_self",
                                               "bands",
                                               "incorrect_pct",
                                               "mean_error_m",
                                               "unseen_pct",
                                               "mean_error_unseen_m",
                                               "hidden_recall",
                                               "hidden_recall_obstacles",
                                               "hidden_recall_people",
                                               "hidden",
                                               "lead_time_s_median",
                                               "lead_time_s",
                                               "sampling",
                                               "ablations",
                                               "self_predictions",
                                               "paper_table",
                                               "per_frame",
                                               "occupancy",
                                               "occupancy_def",
                                               "hidden_recall_matched",
                                               "hidden_recall_matched_obstacles",
                                               "matched_threshold",
                                               "matched_mix",
                                               "lead_time_v2",
                                               "ci95",
                                               "eval",
                                               "config_hash",
                                               "result_hash",
                                               "run"};
  EXPECT_EQ(keys, expected_keys);
  EXPECT_EQ(js["seeds"], 3);
  for (const char* v : {"paper", "no_clearing", "no_fusion", "no_decay", "front_only", "side_only",
                        "lidar_only", "combined", "reaction_oracle", "reaction_oracle_window"})
    EXPECT_TRUE(js["ablations"].contains(v) && js["ablations"][v].is_object()) << v;
  // The ceiling of people-as-sensors (eval/README.md 10) marks only where something is, and recalls every
  // interval a tracked person's swerve made eligible.
  ASSERT_GT(js["hidden"]["eligible"].get<int>(), 0);
  for (const char* v : {"reaction_oracle", "reaction_oracle_window"}) {
    EXPECT_EQ(js["occupancy"][v]["false_alarm_m2"].get<double>(), 0.0) << v;
    EXPECT_EQ(js["ablations"][v]["hidden_recall"].get<double>(), 1.0) << v;
  }
  // Each band's percentages sum to 100 (or the band is empty).
  int bands = 0;
  for (const Json* list :
       {&js["bands"], &js["sampling"]["first"]["bands"], &js["sampling"]["frame"]["bands"]}) {
    ASSERT_TRUE(list->is_array());
    for (const auto& b : *list) {
      ++bands;
      if (b["count"] == 0) continue;
      double sum = 0;
      for (const char* c : {"agent_pct", "obstacle_pct", "incorrect_pct", "unseen_pct", "self_pct"})
        sum += b[c].get<double>();
      EXPECT_NEAR(sum, 100.0, 0.05);
    }
  }
  EXPECT_EQ(bands, 6 * 3);  // headline + first + frame
  // Number formatting is stable: percentages with at most 2 decimals, recall and errors at most 4,
  // always with a decimal point, never an exponent ("12.5", "3.0", "0.715").
  auto all_match = [&](const std::string& key, const std::string& number) {
    const std::regex re("\"" + key + "\": ([^,\n}]+)");
    int n = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it, ++n)
      EXPECT_TRUE(std::regex_match((*it)[1].str(), std::regex(number + "|null|\\[")))  // [ = a ci95 pair
          << key << ": " << (*it)[1];
    return n;
  };
  EXPECT_GE(all_match("agent_pct", "-?[0-9]+\\.[0-9]{1,2}"), 18);
  EXPECT_GE(all_match("incorrect_pct", "-?[0-9]+\\.[0-9]{1,2}"), 10);
  EXPECT_GE(all_match("hidden_recall", "[0-9]+\\.[0-9]{1,4}"), 7);
  EXPECT_GE(all_match("min_m", "[0-9]+\\.[0-9]{1,2}"), 18);
  EXPECT_EQ(all_match("seeds", "[0-9]+"), 1);
  const std::string table = slurp(out / "table.md");
  EXPECT_NE(table.find("| 0.0-0.5 |"), std::string::npos);
  EXPECT_NE(table.find("| 2.5-3.0 |"), std::string::npos);
  EXPECT_NE(table.find("| 66.7 |"), std::string::npos);  // the paper's numbers are beside ours
  // Bad input: exit code 2 with a message.
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 3 --shard 3/3 --out " + (d / "x").string(), d / "log.txt"),
            2);
  EXPECT_NE(slurp(d / "log.txt").find("shard"), std::string::npos);
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 3 --shard two --out " + (d / "x").string(), d / "log.txt"),
            2);
  EXPECT_EQ(run("batch " + (d / "missing.yaml").string() + " --out " + (d / "x").string(), d / "log.txt"), 2);
  EXPECT_EQ(run("merge " + (d / "nothing").string() + " --out " + (d / "x").string(), d / "log.txt"), 2);
}

TEST(EvalBatch, ResultHashIsOfTheSeedFilesNotOfSummaryJson) {
  const auto d = work_dir("hash_of_seeds");
  const auto sc = short_scenario(d, 5);
  const auto out = d / "out";
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 3 --no-ablations --out " + out.string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  const std::string hash = result_hash(out);
  // result_hash = SHA-256 of the seed files' bytes concatenated in seed order (eval/README.md section 8).
  std::string seeds;
  for (const char* f : {"seed_00000000.txt", "seed_00000001.txt", "seed_00000002.txt"})
    seeds += slurp(out / "seeds" / f);
  ASSERT_FALSE(seeds.empty());
  EXPECT_EQ(hash, crowdsight::eval::sha256_hex(seeds));
  // summary.json does not enter it: reformat it (compact, different values), then regenerate it from
  // the seed files by a rerun (every seed reused) and by a merge.
  Json tampered = summary(out);
  tampered["result_hash"] = "0000";
  tampered["predictions"] = -1;
  std::ofstream(out / "summary.json", std::ios::trunc) << tampered.dump();
  ASSERT_EQ(run("merge " + out.string() + " --out " + (d / "merged").string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  EXPECT_EQ(result_hash(d / "merged"), hash);
  fs::remove(out / "summary.json");
  ASSERT_EQ(run("batch " + sc.string() + " --seeds 3 --no-ablations --out " + out.string(), d / "log.txt"),
            0);
  EXPECT_NE(slurp(d / "log.txt").find("3 seed(s) already done, 0 to run"), std::string::npos);
  EXPECT_EQ(result_hash(out), hash);
  EXPECT_EQ(summary_sans_run(out), summary_sans_run(d / "merged"));
}

TEST(EvalBatch, BadManifestIsRefusedNamingTheFileAndField) {
  const auto d = work_dir("manifest");
  const auto sc = short_scenario(d, 5);
  const auto out = d / "out";
  const std::string batch = "batch " + sc.string() + " --seeds 1 --no-ablations --out " + out.string();
  ASSERT_EQ(run(batch, d / "log.txt"), 0) << slurp(d / "log.txt");
  const fs::path mf = out / "manifest.json";
  const Json good = Json::parse(slurp(mf));
  EXPECT_EQ(good["format"], crowdsight::eval::kSeedFormatVersion);
  EXPECT_EQ(good["shard"], "0/1");
  EXPECT_EQ(good["seeds"], 1);
  auto write = [&](const std::string& text) {
    std::ofstream(mf, std::ios::binary | std::ios::trunc) << text;
  };
  auto refused = [&](const std::string& args, const std::string& expect) {
    const std::string before = slurp(mf);
    EXPECT_EQ(run(args, d / "log.txt"), 2) << slurp(d / "log.txt");
    const std::string log = slurp(d / "log.txt");
    EXPECT_NE(log.find(expect), std::string::npos) << "expected '" << expect << "' in:\n" << log;
    EXPECT_EQ(slurp(mf), before) << "the bad manifest must be left as it was";
  };
  // Not JSON: file and line of the syntax error.
  write("{\n  \"format\": 2,\n  \"config_hash\" \"abc\"\n}\n");
  refused(batch, mf.string() + ":3: manifest: not valid JSON");
  refused("merge " + out.string() + " --out " + (d / "m").string(),
          mf.string() + ":3: manifest: not valid JSON");
  write("");
  refused(batch, mf.string() + ":1: manifest: not valid JSON");
  write("[1, 2]\n");
  refused(batch, mf.string() + ": manifest: must be a JSON object");
  // A missing field, a field of the wrong type, a bad shard: named.
  for (const char* key : {"config_hash", "seeds", "first_seed", "shard", "format"}) {
    Json j = good;
    j.erase(key);
    write(j.dump(2));
    refused(batch, mf.string() + ": " + key + ": required field is missing");
  }
  {
    Json j = good;
    j.erase("seeds");
    write(j.dump(2));
    refused("merge " + out.string() + " --out " + (d / "m").string(),
            mf.string() + ": seeds: required field is missing");
  }
  Json j = good;
  j["seeds"] = "three";
  write(j.dump(2));
  refused(batch, mf.string() + ": seeds: must be a non-negative integer, got \"three\"");
  j = good;
  j["first_seed"] = -4;
  write(j.dump(2));
  refused(batch, mf.string() + ": first_seed: must be a non-negative integer, got -4");
  j = good;
  j["shard"] = "2/2";
  write(j.dump(2));
  refused(batch, mf.string() + ": shard: must be \"k/N\"");
  // The good manifest again (any valid JSON layout): accepted, nothing to rerun.
  write(good.dump());
  ASSERT_EQ(run(batch, d / "log.txt"), 0) << slurp(d / "log.txt");
  EXPECT_NE(slurp(d / "log.txt").find("1 seed(s) already done, 0 to run"), std::string::npos);
}

TEST(EvalBatch, HelpShowsPlainFlagNamesAndOptionErrorsNameTheOptionOnce) {
  const auto d = work_dir("flags");
  ASSERT_EQ(run("batch --help", d / "help.txt"), 0);
  const std::string help = slurp(d / "help.txt");
  EXPECT_EQ(help.find('{'), std::string::npos) << "CLI11 default-value syntax leaked into --help:\n" << help;
  for (const char* flag : {"--no-progress ", "--no-ablations ", "--ablations "})
    EXPECT_NE(help.find(flag), std::string::npos) << flag << " missing from:\n" << help;
  // The flags still do what they say.
  const auto sc = short_scenario(d, 5);
  ASSERT_EQ(
      run("batch " + sc.string() + " --seeds 2 --no-ablations --out " + (d / "p").string(), d / "log.txt"),
      0);
  EXPECT_NE(slurp(d / "log.txt").find("[batch] 2/2 seeds"), std::string::npos) << slurp(d / "log.txt");
  EXPECT_FALSE(summary(d / "p")["ablations"].contains("no_clearing"));
  ASSERT_EQ(
      run("batch " + sc.string() + " --seeds 2 --no-progress --out " + (d / "q").string(), d / "log.txt"), 0);
  EXPECT_EQ(slurp(d / "log.txt").find("2/2 seeds"), std::string::npos) << slurp(d / "log.txt");
  EXPECT_TRUE(summary(d / "q")["ablations"].contains("no_clearing"));
  EXPECT_EQ(run("batch " + sc.string() + " --seeds 2 --ablations --no-ablations --out " + (d / "r").string(),
                d / "log.txt"),
            2);
  // Bad option values: "--seeds: must be a positive integer …", not "--seeds: seeds: must be >= 1".
  const std::pair<const char*, const char*> cases[] = {
      {"--seeds 0", "--seeds: must be a positive integer (1, 2, ...), got '0'"},
      {"--jobs -3", "--jobs: must be >= 0 (0 = all cores), got -3"},
      {"--shard 3/3", "--shard: must be k/N with 0 <= k < N, got 3/3"},
      {"--shard two", "--shard: expected k/N, got 'two'"}};
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(run("batch " + sc.string() + " " + args + " --out " + (d / "x").string(), d / "log.txt"), 2)
        << args;
    const std::string log = slurp(d / "log.txt");
    EXPECT_NE(log.find(message), std::string::npos) << args << ":\n" << log;
    for (const char* twice : {"seeds: seeds", "jobs: jobs", "shard: shard"})
      EXPECT_EQ(log.find(twice), std::string::npos) << log;
  }
  EXPECT_FALSE(fs::exists(d / "x" / "manifest.json"));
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
  const Json s = Json::parse(slurp(d / "m" / "summary.json"));
  EXPECT_EQ(s["eval"]["correct_radius_m"], 0.3);
  EXPECT_EQ(s["eval"]["band_width_m"], 0.4);
  EXPECT_EQ(s["eval"]["max_range_m"], 3.0);
  EXPECT_EQ(s["eval"]["cell_m"], 0.2);
  ASSERT_EQ(s["bands"].size(), 8u);
  EXPECT_EQ(s["bands"][7]["min_m"], 2.8);
  EXPECT_EQ(s["bands"][7]["max_m"], 3.0);
  const std::string table = slurp(d / "m" / "table.md");
  EXPECT_NE(table.find("| 2.8-3.0 |"), std::string::npos) << table;
  EXPECT_EQ(table.find("| paper | Δ |"), std::string::npos) << table;  // no paper columns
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
  EXPECT_NE(slurp(d / "log.txt").find("within 2.5 m (first confirmation"), std::string::npos)
      << slurp(d / "log.txt");
  EXPECT_EQ(Json::parse(slurp(d / "o" / "summary.json"))["eval"]["max_range_m"], 2.5);
  const std::string table = slurp(d / "o" / "table.md");
  EXPECT_NE(table.find("| 2.0-2.5 |"), std::string::npos) << table;
  EXPECT_EQ(table.find("| 2.5-3.0 |"), std::string::npos) << table;
}

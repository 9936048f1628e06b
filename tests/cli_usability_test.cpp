// What a new user trips over (issue 15): every mistake gets a plain message and exit code 2, and a
// refused command leaves nothing behind. Runs the real CLI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using crowdsight::test::cli;
using crowdsight::test::run_shell;

fs::path temp_dir(const std::string& name) {
  return crowdsight::test::temp_dir("cli_" + name);
}

std::string scenario(const std::string& name) {
  return std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/" + name;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

TEST(CliUsability, NegativeSeedsAreRefused) {
  const fs::path d = temp_dir("seeds");
  auto r = cli("run " + scenario("paper.yaml") + " --seed -1 --duration 1 --out " + (d / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--seed: must be a non-negative integer"));
  EXPECT_THAT(r.out, Not(HasSubstr("18446744073709551615")));
  EXPECT_FALSE(fs::exists(d / "run"));
  r = cli("batch " + scenario("paper.yaml") + " --first-seed -2 --seeds 3 --out " + (d / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--first-seed: must be a non-negative integer"));
  EXPECT_THAT(r.out, Not(HasSubstr("18446744073709551614")));
  EXPECT_FALSE(fs::exists(d / "b"));
  r = cli("batch " + scenario("paper.yaml") + " --seeds -5 --out " + (d / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--seeds: must be a positive integer (1, 2, ...), got '-5'"));
  r = cli("run " + scenario("paper.yaml") + " --seed 1.5 --duration 1 --out " + (d / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
}

TEST(CliUsability, UnknownVerbSuggestsTheClosest) {
  auto r = cli("vaildate x.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown command 'vaildate' (did you mean 'validate'?)"));
  r = cli("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown command 'frobnicate'"));
  EXPECT_THAT(r.out, Not(HasSubstr("did you mean")));
  r = cli("bacth");
  EXPECT_THAT(r.out, HasSubstr("(did you mean 'batch'?)"));
  r = cli("suit");  // verbs added later (suite) are suggested and listed too
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("(did you mean 'suite'?)"));
  EXPECT_THAT(r.out,
              HasSubstr("commands: validate, run, predict, replay, batch, merge, report, suite, walkers;"));
  EXPECT_EQ(cli("--version").exit_code, 0);
}

TEST(CliUsability, OutThatIsAFileIsBadInput) {
  const fs::path d = temp_dir("outfile");
  const fs::path file = d / "a_file";
  write(file, "x\n");
  for (const std::string& verb :
       {"run " + scenario("paper.yaml") + " --duration 1", "batch " + scenario("paper.yaml") + " --seeds 1",
        "merge " + d.string(), std::string("predict --tracks t.csv --scans s.csv")}) {
    for (const std::string& target : {file.string(), (file / "sub").string()}) {
      const auto r = cli(verb + " --out " + target);
      EXPECT_EQ(r.exit_code, 2) << verb << "\n" << r.out;
      EXPECT_THAT(r.out, HasSubstr("--out: ")) << verb;
      EXPECT_THAT(r.out, HasSubstr("is not a directory")) << verb;
      EXPECT_THAT(r.out, Not(HasSubstr("filesystem error"))) << verb;
    }
  }
  std::ifstream in(file);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "x\n");
}

TEST(CliUsability, OutThatCannotBeWrittenIsBadInput) {
  const fs::path d = temp_dir("readonly");
  const fs::path ro = d / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                          fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // Root writes anywhere: run as nobody then (setpriv, util-linux), or skip.
  std::string as = "";
  if (::geteuid() == 0) {
    if (run_shell("setpriv --reuid=65534 --regid=65534 --clear-groups true 2>&1").exit_code != 0)
      GTEST_SKIP() << "running as root without setpriv: cannot drop the right to write";
    as = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  for (const fs::path& target : {ro, ro / "sub"}) {
    const auto r = run_shell(as + CROWDSIGHT_CLI + " predict --tracks t.csv --scans s.csv --out " +
                             target.string() + " 2>&1");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_THAT(r.out, HasSubstr("--out: ")) << r.out;
    EXPECT_THAT(r.out, HasSubstr("is not writable")) << r.out;
    EXPECT_THAT(r.out, Not(HasSubstr("filesystem error"))) << r.out;
  }
  fs::permissions(ro, fs::perms::owner_all);
}

TEST(CliUsability, FailedMergeLeavesNothingBehind) {
  const fs::path d = temp_dir("merge");
  const std::string a = (d / "a").string();
  const auto b =
      cli("batch " + scenario("paper.yaml") + " --seeds 4 --shard 0/2 --no-ablations --no-progress -o " + a);
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const fs::path out = d / "merged";
  const auto r = cli("merge " + a + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("are in none of the inputs: 1 3"));
  EXPECT_FALSE(fs::exists(out)) << "a refused merge must not leave copied seed files";
  // Into an existing directory: it stays as it was.
  fs::create_directories(out);
  write(out / "keep.txt", "k");
  EXPECT_EQ(cli("merge " + a + " -o " + out.string()).exit_code, 2);
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) n += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(n, 1u);
}

TEST(CliUsability, RunVideoShowsProgressAndCountsObstaclesWithoutWalls) {
  const fs::path d = temp_dir("run_video");
  const auto r =
      cli("run " + scenario("paper.yaml") + " --seed 0 --duration 1 --video -o " + (d / "v").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("[run] frame 10/10 (100%)"));
  // paper.yaml seed 0: 7 random obstacles inside 4 boundary walls (obstacles.csv has 11 rows).
  EXPECT_THAT(r.out, HasSubstr(": 10 frames, 10 people, 7 obstacles (+4 boundary walls);"));
  const auto quiet = cli("run " + scenario("paper.yaml") +
                         " --seed 0 --duration 1 --video --no-progress -o " + (d / "q").string());
  EXPECT_THAT(quiet.out, Not(HasSubstr("[run] frame")));
}

/// `crowdsight run` logs of 5 s of paper.yaml (tracks.csv, scans.csv) plus edited copies of the scans:
/// free.csv (every ray "no return") and ragged.csv (the 4th scan has 350 of 360 ranges).
fs::path predict_logs() {
  static const fs::path d = [] {
    const fs::path dir = temp_dir("predict_logs");
    const auto r = cli("run " + scenario("paper.yaml") + " --seed 0 --duration 5 -o " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir / "scans.csv");
    std::ofstream free_scans(dir / "free.csv"), ragged(dir / "ragged.csv");
    std::string line;
    std::getline(in, line);
    free_scans << line << "\n";
    ragged << line << "\n";
    const std::size_t first_range_field =
        7;  // frame,time,robot_x,robot_y,robot_yaw,angle_min,angle_increment
    for (int row = 0; std::getline(in, line); ++row) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      std::string a, b;
      for (std::size_t i = 0; i < f.size(); ++i) {
        a += (i ? "," : "") + (i < first_range_field ? f[i] : std::string());
        if (row != 3 || i < first_range_field + 350) b += (i ? "," : "") + f[i];
      }
      free_scans << a << "\n";
      ragged << b << "\n";
    }
    return dir;
  }();
  return d;
}

std::string predict(const std::string& scans, const std::string& extra, const fs::path& out) {
  const fs::path d = predict_logs();
  return "predict --tracks " + (d / "tracks.csv").string() + " --scans " + (d / scans).string() + " " +
         extra + " -o " + out.string();
}

TEST(CliUsability, PredictTakesAScenarioWithoutPredictorSection) {
  const fs::path d = temp_dir("predict_params");
  const auto r = cli(predict("scans.csv", "--params " + scenario("paper.yaml"), d / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("paper.yaml: a scenario without a predictor: section; using the default"));
  EXPECT_TRUE(fs::exists(d / "out" / "predictions.csv"));
  for (const char* ext : {".pgm", ".yaml", ".png"})  // map_server pair + coloured preview
    EXPECT_TRUE(fs::exists(d / "out" / "costmaps" / (std::string("costmap_000000") + ext))) << ext;
  // A file that is neither a scenario nor has predictor: is still refused.
  write(d / "p.yaml", "something: 1\n");
  const auto bad = cli(predict("scans.csv", "--params " + (d / "p.yaml").string(), d / "out2"));
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("p.yaml:1: predictor: required key is missing"));
}

TEST(CliUsability, PredictSaysWhyEveryEstimateWasCleared) {
  const fs::path d = temp_dir("predict_cleared");
  const auto r = cli(predict("free.csv", "--range-max 3", d / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m,
                                std::regex(R"(stages: 50 of 50 frames with tracks, (\d+) triggers \(.*\), )"
                                           R"((\d+) estimates made, (\d+) cleared, .*, 0 kept; )")))
      << r.out;
  EXPECT_THAT(r.out, Not(HasSubstr("unusable")));  // every scan was usable: no "(0 of them with 0 ...)"
  EXPECT_GT(std::stoi(m[2]), 0);
  EXPECT_EQ(m[2], m[3]);
  EXPECT_THAT(r.out, HasSubstr("no predictions: clearing removed every estimate"));
  // With the real scans some survive, and no excuse is printed.
  const auto ok = cli(predict("scans.csv", "", d / "out2"));
  EXPECT_THAT(ok.out, Not(HasSubstr("no predictions")));
  EXPECT_THAT(ok.out, Not(HasSubstr(", 0 kept")));
  // Estimates reach fusion but no obstacle can be corroborated: that is what the excuse says, and the
  // stage line counts the obstacle-frames held back.
  write(d / "strict.yaml", "predictor: {confirm_min_people: 50, confirm_min_frames: 0}\n");
  const auto strict = cli(predict("scans.csv", "--params " + (d / "strict.yaml").string(), d / "out3"));
  EXPECT_EQ(strict.exit_code, 0) << strict.out;
  ASSERT_TRUE(
      std::regex_search(strict.out, m, std::regex(R"(, (\d+) kept; .*, (\d+) obstacle-frames unconfirmed)")))
      << strict.out;
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_GT(std::stoi(m[2]), 0);
  EXPECT_THAT(strict.out, HasSubstr("no predictions: no fused obstacle was corroborated"));
}

TEST(CliUsability, PredictRefusesAScanWithAnotherRayCount) {
  const fs::path d = temp_dir("predict_ragged");
  const auto r = cli(predict("ragged.csv", "", d / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out,
              HasSubstr("ragged.csv:5: row has 357 fields (350 ranges) but the header on line 1 has 367 "
                        "(360 ranges r0..r359)"));
  EXPECT_FALSE(fs::exists(d / "out" / "predictions.csv"));
}

TEST(CliUsability, PredictRefusesAHugeCostmap) {
  const fs::path d = temp_dir("predict_huge");
  const auto r = cli(predict("scans.csv", "--costmap-resolution 0.001 --costmap-size 100", d / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--costmap-resolution: 100 m at 0.001 m per cell is 100000 x 100000"));
  EXPECT_THAT(r.out, Not(HasSubstr("bad_alloc")));
  EXPECT_FALSE(fs::exists(d / "out"));
  // Without costmaps (--costmap-rate 0) the costmap settings do not matter.
  EXPECT_EQ(
      cli(predict("scans.csv", "--costmap-rate 0 --costmap-resolution 0.001 --costmap-size 100", d / "o2"))
          .exit_code,
      0);
}

TEST(CliUsability, MistypedOptionsGetADidYouMean) {
  const fs::path d = temp_dir("options");
  auto r = cli("batch " + scenario("paper.yaml") + " --seed 4 -o " + (d / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("crowdsight batch: unknown option '--seed' (did you mean '--seeds'?)"));
  // Said once: not also CLI11's list of unexpected arguments, which has the option's value in it.
  EXPECT_THAT(r.out, Not(HasSubstr("were not expected")));
  EXPECT_FALSE(fs::exists(d / "b"));
  r = cli("batch " + scenario("paper.yaml") + " --frist-seed=3 --seeds 2 -o " + (d / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown option '--frist-seed' (did you mean '--first-seed'?)"));
  // A number's range is said plainly, not as CLI11's range up to DBL_MAX.
  r = cli("run " + scenario("paper.yaml") + " --duration 0 -o " + (d / "r").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--duration: must be > 0, got '0'"));
  EXPECT_THAT(r.out, Not(HasSubstr("1797693")));
  // --costmap draws into a video or frames: alone it would do nothing.
  r = cli("run " + scenario("paper.yaml") + " --duration 1 --costmap -o " + (d / "c").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--costmap: draws into the video or the frames: add --video or --frames"));
  EXPECT_FALSE(fs::exists(d / "c"));
  r = cli("report " + (d / "no_such").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("no such directory"));
}

// `report DIR` on a damaged or older batch directory: exit 2 naming the file, and the earlier report and
// plots untouched (it checks before drawing anything).
TEST(CliUsability, ReportRefusesADamagedOrOlderBatch) {
  const fs::path d = temp_dir("report_damaged");
  const fs::path b = d / "b";
  auto r =
      cli("batch " + scenario("paper.yaml") + " --seeds 2 --no-ablations --no-progress -o " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string html = crowdsight::test::read(b / "report.html");
  const std::string scatter_png = crowdsight::test::read(b / "plots" / "scatter.png");
  ASSERT_FALSE(html.empty());
  const auto refused = [&](const std::string& what, const std::string& message) {
    const auto rr = cli("report " + b.string());
    EXPECT_EQ(rr.exit_code, 2) << what << "\n" << rr.out;
    EXPECT_THAT(rr.out, HasSubstr(message)) << what;
    EXPECT_EQ(crowdsight::test::read(b / "report.html"), html) << what;
    EXPECT_EQ(crowdsight::test::read(b / "plots" / "scatter.png"), scatter_png) << what;
  };
  const std::string summary = crowdsight::test::read(b / "summary.json");
  fs::rename(b / "scatter.csv", d / "scatter.csv");
  refused("no scatter.csv", "scatter.csv: missing");
  fs::rename(d / "scatter.csv", b / "scatter.csv");
  write(b / "summary.json", summary.substr(0, summary.size() / 2));
  refused("truncated summary.json", "summary.json:");
  std::string old = summary;
  old.replace(old.find("\"paper_table\""), 13, "\"paper_tablX\"");  // a summary from before protocol v2
  write(b / "summary.json", old);
  refused("no paper_table", "paper_table: missing: written by an older crowdsight");
  write(b / "summary.json", summary);
  const std::string manifest = crowdsight::test::read(b / "manifest.json");
  std::string other = manifest;
  other.replace(other.find("\"format\": "), 11, "\"format\": 9");
  write(b / "manifest.json", other);
  refused("another format", "manifest.json: format: is 9");
  write(b / "manifest.json", manifest);
  r = cli("report " + b.string() + " --no-frames");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // With no prediction of a hidden entity to show, the sample frames' caption says their moment is arbitrary.
  const std::string predictions = crowdsight::test::read(b / "predictions.csv");
  write(b / "predictions.csv", predictions.substr(0, predictions.find('\n') + 1));
  r = cli("report " + b.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const std::string sampled = crowdsight::test::read(b / "report.html");
  EXPECT_THAT(sampled,
              HasSubstr("(an arbitrary moment: predictions.csv has no prediction of a hidden entity"));
  EXPECT_THAT(sampled, Not(HasSubstr("the first prediction of a hidden entity in the batch")));
}

// Ctrl-C during a run: exit status 130, a message, and none of the CSVs it was writing, neither whole
// (they are not) nor as temporaries. (A run of paper.yaml drawing frames takes well over the 3 s.)
TEST(CliUsability, InterruptedRunLeavesNoTemporaries) {
  const fs::path d = temp_dir("interrupt");
  const auto r = crowdsight::test::run_shell(
      "timeout --preserve-status -s INT 3 " + std::string(CROWDSIGHT_CLI) + " run " + scenario("paper.yaml") +
      " --seed 3 --frames --no-progress -o " + (d / "o").string() + " 2>&1");
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_THAT(r.out, HasSubstr("crowdsight: interrupted; partial outputs removed"));
  for (const auto& e : fs::recursive_directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  EXPECT_FALSE(fs::exists(d / "o" / "people.csv"));
}

// Frames of an earlier run in DIR/frames are replaced, not mixed with this run's.
TEST(CliUsability, RunFramesReplacesAnEarlierRunsFrames) {
  const fs::path d = temp_dir("frames");
  fs::create_directories(d / "o" / "frames");
  write(d / "o" / "frames" / "frame_000099.png", "old");
  write(d / "o" / "frames" / "notes.txt", "mine");
  const auto r = cli("run " + scenario("paper.yaml") + " --seed 0 --duration 0.3 --frames --no-progress -o " +
                     (d / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(d / "o" / "frames"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"frame_000000.png", "frame_000001.png", "frame_000002.png",
                                             "notes.txt"}));
}

TEST(CliUsability, PredictChecksTheWholeScenarioItTakesParametersFrom) {
  const fs::path d = temp_dir("predict_bad_scenario");
  std::string y = crowdsight::test::read(scenario("paper.yaml"));
  const auto at = y.find("range_max:");
  ASSERT_NE(at, std::string::npos);
  y.replace(at, 10, "rnage_max:");
  write(d / "typo.yaml", y);
  const auto r = cli(predict("scans.csv", "--params " + (d / "typo.yaml").string(), d / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("typo.yaml:"));
  EXPECT_THAT(r.out, HasSubstr("rnage_max: unknown key (did you mean 'range_max'?)"));
  EXPECT_FALSE(fs::exists(d / "out" / "predictions.csv"));
}

// A goal the static obstacles wall off is said so (validate warns, run says why the robot never moved),
// and a navigation run reports what its walkers did (it runs its own world).
TEST(CliUsability, WalledOffGoalIsSaidAndNavigationRunsCountTheirWalkers) {
  const fs::path d = temp_dir("walled");
  write(d / "walled.yaml",
        "duration: 3\nworld: {min: [-5, -4], max: [5, 4], walls: true}\nobstacles:\n"
        "  - wall: {from: [2, -4], to: [2, 4]}\nrobot: {pose: [-4, 0, 0], goal: [4, 0]}\n");
  auto r = cli("validate " + (d / "walled.yaml").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out,
              HasSubstr("walled.yaml:5: robot.goal: warning: the static obstacles of seed 0 leave no path "
                        "from the robot's start to its goal"));
  r = cli("run " + (d / "walled.yaml").string() + " --nav-variant lidar_only -o " + (d / "w").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out,
              HasSubstr("warning: the static obstacles leave no path from the robot's start to its goal"));
  r = cli("run " + scenario("paper.yaml") +
          " --seed 0 --duration 20 --set robot.goal=[4,4] --nav-variant lidar_only -o " + (d / "n").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("crowdsight run: walkers: "));
  EXPECT_THAT(r.out, Not(HasSubstr("walkers: 0 goals reached, 0 stuck")));
  EXPECT_THAT(r.out, Not(HasSubstr("no path from the robot's start")));
}

TEST(CliUsability, RunChecksTheNavigationVariantBeforeWritingAnything) {
  const fs::path d = temp_dir("navvariant");
  const fs::path out = d / "run";
  auto r =
      cli("run " + scenario("nav_doorway.yaml") + " --seed 1 --nav-variant predicter --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--nav-variant: predicter not in {lidar_only,predictor,oracle,memory}"));
  EXPECT_FALSE(fs::exists(out));  // it used to write obstacles.csv first
  // Into an earlier run's directory: its files are left as they were.
  r = cli("run " + scenario("paper.yaml") + " --seed 1 --duration 0.5 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string before = crowdsight::test::read(out / "obstacles.csv");
  r = cli("run " + scenario("nav_doorway.yaml") + " --seed 7 --nav-variant predicter --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(crowdsight::test::read(out / "obstacles.csv"), before);
  // A variant for a robot that does not move is a mistake, not a silent no-op.
  r = cli("run " + scenario("paper.yaml") + " --seed 1 --duration 0.5 --nav-variant oracle --out " +
          (d / "still").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("paper.yaml has no robot.goal: its robot stands still"));
  EXPECT_FALSE(fs::exists(d / "still"));
}

TEST(CliUsability, ValidateWarnsWhatCannotWorkInANavigationScenario) {
  const fs::path d = temp_dir("navwarn");
  // A moving robot's keys without a goal: the robot never moves.
  auto r =
      cli("validate " + scenario("paper.yaml") + " --set robot.v_max=0.5 --set robot.goal_tolerance=0.5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("warning: robot: goal_tolerance, v_max set, but without robot.goal the robot "
                               "stays fixed"));
  r = cli("validate " + scenario("paper.yaml"));
  EXPECT_THAT(r.out, Not(HasSubstr("without robot.goal")));
  // A duration shorter than the route at full speed: every episode times out. nav_doorway's route from
  // (-4, 0) through the door to (4, 0) is 8.1 m on the robot's prior map.
  r = cli("validate " + scenario("nav_doorway.yaml") + " --set duration=5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("duration: warning: 5 s is less than the 8.1 s the robot needs for its 8.1 m "
                               "route (seed 0) at v_max"));
  r = cli("validate " + scenario("nav_doorway.yaml"));
  EXPECT_THAT(r.out, Not(HasSubstr("timeout")));
  // pose and start together: one problem, not also an unknown key.
  write(d / "both.yaml",
        "world: {min: [-5, -5], max: [5, 5]}\nrobot: {pose: [0, 0], start: [1, 0], goal: [3, 0]}\n");
  r = cli("validate " + (d / "both.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("robot.start: give either pose or start, not both"));
  EXPECT_THAT(r.out, Not(HasSubstr("unknown key")));
  EXPECT_THAT(r.out, HasSubstr("1 problem found"));
}

TEST(CliUsability, WarnsWhenTheSceneCannotTestTheMethod) {
  const fs::path d = temp_dir("cannot");
  write(d / "empty.yaml",
        "world: {min: [-5, -5], max: [5, 5]}\nobstacles:\n  - circle: {center: [2, 0], radius: 0.3}\n"
        "people:\n  - {start: [0, 2], speed: 0}\n");
  auto r = cli("validate " + (d / "empty.yaml").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("warning: no walking people (only standing ones): nobody swerves"));
  r = cli("batch " + (d / "empty.yaml").string() +
          " --seeds 1 --no-ablations --no-progress --set duration=2 --out " + (d / "b").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("[batch] warning: no tracked person ever reacted to a hidden entity"));
  EXPECT_THAT(r.out, HasSubstr("hidden recall - (0/0)"));  // not 0.000: summary.json has null
  r = cli("validate " + scenario("paper.yaml"));
  EXPECT_THAT(r.out, Not(HasSubstr("nobody swerves")));
  // A shard with no seed (more shards than seeds) is not an error, but it says so.
  r = cli("batch " + scenario("paper.yaml") + " --seeds 1 --shard 1/2 --no-ablations --no-progress --out " +
          (d / "s").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("[batch] warning: shard 1/2 of 1 seed(s) holds no seed"));
}

}  // namespace

// Batch plots and the HTML report: drawn from hand-written CSV/JSON (read by header name, extra
// columns tolerated) and from a real tiny batch through the CLI.
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
namespace ev = crowdsight::eval;

namespace {

fs::path out_dir(const std::string& name) {
  const fs::path p = fs::path(CROWDSIGHT_BINARY_DIR) / "test-output" / "report" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& s) {
  std::ofstream(p) << s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A tiny batch directory: columns in a different order than the batch writes them, plus extras.
fs::path tiny_batch() {
  const fs::path d = out_dir("tiny");
  write(
      d / "scatter.csv",
      "class,extra,cost,error\nunseen,x,1.0,0.05\nagent,x,0.5,0.2\nobstacle,x,0.1,0.1\nincorrect,x,0.7,0.9\n"
      "incorrect,x,0.3,2.5\n");
  write(d / "cost_bins.csv",
        "sampling,class,cost_min,cost_max,count,mean_error_m\nfirst,unseen,0.9,1.0,1,0.05\n"
        "first,agent,0.5,0.6,1,0.2\nfirst,obstacle,0.1,0.2,1,0.1\nfirst,incorrect,0.7,0.8,1,0.9\n"
        "frame,unseen,0.9,1.0,7,0.5\n");
  write(d / "summary.json", R"({"scenario": "does/not/exist.yaml", "scenario_name": "tiny", "first_seed": 3,
  "seeds": 2, "predictions": 5, "frames": 20,
  "bands": [{"min_m": 0.0, "max_m": 0.5, "count": 2, "agent_pct": 50.0, "obstacle_pct": 0.0,
             "incorrect_pct": 0.0, "unseen_pct": 50.0},
            {"min_m": 0.5, "max_m": 1.0, "count": 3, "agent_pct": 0.0, "obstacle_pct": 33.33,
             "incorrect_pct": 66.67, "unseen_pct": 0.0}],
  "incorrect_pct": 40.0, "mean_error_m": {"agent": 0.2, "obstacle": 0.1, "unseen": 0.05, "incorrect": 1.7},
  "hidden_recall": 0.5, "lead_time_s_median": 1.25,
  "lead_time_s": {"count": 2, "censored": 1, "median": 1.25,
                  "histogram": [{"min_s": 0.0, "max_s": 0.5, "count": 0}, {"min_s": 0.5, "max_s": 1.0, "count": 1},
                                {"min_s": 1.0, "max_s": 1.5, "count": 1}]},
  "ablations": {"no_clearing": {"incorrect_pct": 70.0, "hidden_recall": 0.6, "predictions": 9},
                "lidar_only": {"incorrect_pct": 0.0, "hidden_recall": 0.0, "predictions": 0}},
  "result_hash": "abc123", "run": {"wall_time_s": 1.5, "jobs": 2, "seeds_run": 2, "seeds_reused": 0,
  "command": "crowdsight batch tiny.yaml --seeds 2 --first-seed 3"}})");
  return d;
}

}  // namespace

TEST(ReportPlots, TinyBatchPlotsHaveTheExpectedSize) {
  const fs::path d = tiny_batch();
  ev::PlotDef def;
  const auto files = ev::write_batch_plots(d.string(), def);
  ASSERT_EQ(files.size(), 5u);
  for (const char* name : {"scatter", "cost_bins", "bands", "lead_time", "ablations"}) {
    const cv::Mat m = cv::imread((d / "plots" / (std::string(name) + ".png")).string());
    ASSERT_FALSE(m.empty()) << name;
    EXPECT_EQ(m.cols, def.width) << name;
    EXPECT_EQ(m.rows, def.height) << name;
  }
  // The unseen point at (cost 1.0, error 0.05) is a translucent orange dot (unseen = RGB 255,127,14).
  // Plot area: x 130..1556 px for cost 0..1.05, y 148..898 px for error 1.5..0 m (Figure::axes margins).
  const cv::Mat s = cv::imread((d / "plots" / "scatter.png").string());
  const cv::Vec3b dot = s.at<cv::Vec3b>(873, 1488);  // BGR
  EXPECT_GT(dot[2] - dot[0], 60) << "not orange: " << dot;
  const cv::Vec3b empty = s.at<cv::Vec3b>(873, 1300);  // same height, no point: background tint
  EXPECT_LT(std::abs(empty[2] - empty[0]), 20) << empty;
  // Same inputs, same bytes.
  const std::string first = slurp(d / "plots" / "bands.png");
  ev::write_batch_plots(d.string(), def);
  EXPECT_EQ(first, slurp(d / "plots" / "bands.png"));
}

TEST(ReportPlots, MissingInputsAreAnError) {
  const fs::path d = out_dir("empty");
  EXPECT_THROW(ev::write_batch_plots(d.string()), std::runtime_error);
}

TEST(ReportPlots, HtmlHasTablesAndEmbeddedImages) {
  const fs::path d = tiny_batch();
  ev::ReportDef def;
  const std::string path = ev::write_report(d.string(), def);
  ASSERT_EQ(fs::path(path), d / "report.html");
  const std::string html = slurp(path);
  EXPECT_NE(html.find("<table class=\"bands\">"), std::string::npos);
  EXPECT_NE(html.find("<th colspan=\"4\">Paper Table 1 (%)</th>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"paper\">83.33</td>"), std::string::npos);  // paper 0.5-1.0 m obstacle
  EXPECT_NE(html.find("<td>66.7</td>"), std::string::npos);                   // ours 0.5-1.0 m incorrect
  EXPECT_NE(html.find("<table class=\"abl\">"), std::string::npos);
  EXPECT_NE(html.find("no_clearing"), std::string::npos);
  EXPECT_NE(html.find("crowdsight batch tiny.yaml --seeds 2 --first-seed 3"), std::string::npos);
  std::size_t images = 0;
  for (auto p = html.find("src=\"data:image/png;base64,iVBORw0KGgo"); p != std::string::npos;
       p = html.find("src=\"data:image/png;base64,iVBORw0KGgo", p + 1))
    ++images;
  EXPECT_EQ(images, 5u);  // the five plots; no sample frames without the scenario file
  EXPECT_NE(html.find("Scenario file not found"), std::string::npos);
  EXPECT_EQ(html.find("src=\"plots/"), std::string::npos);  // self-contained: no external images
}

#ifdef CROWDSIGHT_CLI
TEST(ReportPlots, CliBatchThenReportWithSampleFrames) {
  const fs::path d = out_dir("cli");
  const std::string src = CROWDSIGHT_SOURCE_DIR;
  const std::string cmd = "cd '" + src + "' && '" + CROWDSIGHT_CLI +
                          "' batch scenarios/paper.yaml --seeds 2 --no-ablations --no-progress --out '" +
                          d.string() + "' > /dev/null 2>&1 && '" + CROWDSIGHT_CLI + "' report '" +
                          d.string() + "' --dt 0.5 > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("<table class=\"bands\">"), std::string::npos);
  EXPECT_NE(html.find("Sample frames: t &minus; &delta;t"), std::string::npos);
  for (const char* f : {"t_minus_dt.png", "t.png", "t_plus_dt.png"}) {
    const cv::Mat m = cv::imread((d / "frames_sample" / f).string());
    ASSERT_FALSE(m.empty()) << f;
    EXPECT_EQ(m.cols, 1920);
    EXPECT_EQ(m.rows, 1080);
  }
  // report on a directory without batch outputs: bad input (exit code 2).
  const fs::path e = out_dir("cli-empty");
  const std::string bad =
      "'" + std::string(CROWDSIGHT_CLI) + "' report '" + e.string() + "' > /dev/null 2>&1";
  const int rc = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}
#endif

TEST(ReportPlots, SummaryJsonIsReadAsJsonAndASyntaxErrorNamesFileAndLine) {
  // Any valid layout is read (here: one line, keys in another order); the hand-written reader this
  // replaced only knew the batch's own layout.
  const fs::path d = out_dir("compact");
  write(
      d / "summary.json",
      R"({"run":{"command":"crowdsight batch x.yaml"},"result_hash":"feed","seeds":2,"first_seed":7,)"
      R"("scenario":"does/not/exist.yaml","bands":[{"count":1,"agent_pct":100.0,"min_m":0.0,"max_m":0.5}]})");
  ev::ReportDef def;
  const std::string html = slurp(ev::write_report(d.string(), def));
  EXPECT_NE(html.find("<code>feed</code>"), std::string::npos);
  EXPECT_NE(html.find("crowdsight batch x.yaml"), std::string::npos);
  // A syntax error (missing comma on line 3) is bad input naming the file and the line.
  write(d / "summary.json", "{\n  \"seeds\": 2,\n  \"first_seed\": 7\n  \"scenario\": \"x\"\n}\n");
  try {
    ev::write_report(d.string(), def);
    ADD_FAILURE() << "a broken summary.json was accepted";
  } catch (const crowdsight::sim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((d / "summary.json").string() + ":4: json: not valid JSON"), std::string::npos)
        << what;
  }
  EXPECT_THROW(ev::write_batch_plots(d.string()), crowdsight::sim::InputError);
}

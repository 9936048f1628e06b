// Batch plots and the HTML report: drawn from hand-written CSV/JSON (read by header name, extra
// columns tolerated) and from a real tiny batch through the CLI.
#include <crowdsight/eval/costmap_preview.hpp>
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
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
/// Each test its own directory: ctest runs them in parallel processes.
fs::path tiny_batch(const std::string& name) {
  const fs::path d = out_dir(name);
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
  const fs::path d = tiny_batch("tiny_plots");
  ev::PlotDef def;
  def.scatter_max_error_m = 1.5;  // a fixed range (the default 0 fits the data, see below)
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

TEST(ReportPlots, ScatterAxisFitsTheData) {
  // Largest error 0.8 m: the axis runs to 0.9 m (10 % margin, 0.1 m steps), not 1.5 m.
  const fs::path d = out_dir("scatter_fit");
  write(d / "scatter.csv", "class,cost,error\nunseen,1.0,0.05\nincorrect,0.5,0.8\n");
  ev::PlotDef def;
  ev::write_batch_plots(d.string(), def);
  const cv::Mat s = cv::imread((d / "plots" / "scatter.png").string());
  ASSERT_FALSE(s.empty());
  // Plot area y 148..898 px for error 0.9..0 m: the unseen dot (error 0.05) is at y = 898 - 0.05/0.9*750.
  const int y = static_cast<int>(std::lround(898 - 0.05 / 0.9 * 750));
  const cv::Vec3b dot = s.at<cv::Vec3b>(y, 1488);
  EXPECT_GT(dot[2] - dot[0], 60) << "no orange dot at y " << y << ": " << dot;
  // With the old fixed 1.5 m range that pixel would be well above the dot (y 873).
  const cv::Vec3b old_place = s.at<cv::Vec3b>(y - 25, 1488);
  EXPECT_LT(std::abs(old_place[2] - old_place[0]), 30) << old_place;
}

TEST(ReportPlots, MissingInputsAreAnError) {
  const fs::path d = out_dir("empty");
  EXPECT_THROW(ev::write_batch_plots(d.string()), std::runtime_error);
}

TEST(ReportPlots, HtmlHasTablesAndEmbeddedImages) {
  const fs::path d = tiny_batch("tiny_html");
  ev::ReportDef def;
  const std::string path = ev::write_report(d.string(), def);
  ASSERT_EQ(fs::path(path), d / "report.html");
  const std::string html = slurp(path);
  EXPECT_NE(html.find("<table class=\"bands\">"), std::string::npos);
  // "tiny" is not the paper's scenario: no paper columns.
  EXPECT_EQ(html.find("Paper Table 1 (%)"), std::string::npos);
  EXPECT_EQ(html.find("<td class=\"paper\">"), std::string::npos);
  EXPECT_NE(html.find("is not the paper's setup"), std::string::npos);
  EXPECT_NE(html.find("<td>66.7</td>"), std::string::npos);  // ours 0.5-1.0 m incorrect
  EXPECT_NE(html.find("<table class=\"abl\">"), std::string::npos);
  EXPECT_NE(html.find("no_clearing"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>full</td><td>5</td><td>40.0</td>"), std::string::npos);  // the full row
  // The band table scrolls inside its box instead of being cut on narrow windows.
  EXPECT_NE(html.find("<div class=\"scroll\"><table class=\"bands\">"), std::string::npos);
  EXPECT_NE(html.find(".scroll{max-width:100%;overflow-x:auto"), std::string::npos);
  EXPECT_NE(html.find("crowdsight batch tiny.yaml --seeds 2 --first-seed 3"), std::string::npos);
  std::size_t images = 0;
  for (auto p = html.find("src=\"data:image/png;base64,iVBORw0KGgo"); p != std::string::npos;
       p = html.find("src=\"data:image/png;base64,iVBORw0KGgo", p + 1))
    ++images;
  EXPECT_EQ(images, 5u);  // the five plots; no sample frames without the scenario file
  EXPECT_NE(html.find("Scenario file not found"), std::string::npos);
  EXPECT_EQ(html.find("src=\"plots/"), std::string::npos);  // self-contained: no external images
}

TEST(ReportPlots, PaperColumnsDeltaColoursAndOneRounding) {
  const fs::path d = out_dir("paper_html");
  // Band 2.0-2.5 m of the 80-seed paper batch: 136 incorrect of 1110 = 12.2523 %, stored rounded as
  // 12.25 in summary.json; printed once from the counts it is 12.3 (as in table.md), not 12.2.
  write(d / "summary.json", R"({"scenario": "scenarios/paper.yaml", "scenario_name": "paper", "seeds": 1,
  "predictions": 1110,
  "bands": [{"min_m": 0.0, "max_m": 0.5, "count": 0}, {"min_m": 0.5, "max_m": 1.0, "count": 0},
            {"min_m": 1.0, "max_m": 1.5, "count": 0}, {"min_m": 1.5, "max_m": 2.0, "count": 0},
            {"min_m": 2.0, "max_m": 2.5, "count": 1110, "agent_pct": 5.23, "obstacle_pct": 78.74,
             "incorrect_pct": 12.25, "unseen_pct": 3.78, "agent": 58, "obstacle": 874, "incorrect": 136,
             "unseen": 42}],
  "incorrect_pct": 12.25, "unseen_pct": 3.78,
  "ablations": {"no_clearing": {"predictions": 5931, "incorrect_pct": 27.15, "unseen_pct": 2.07,
                                "incorrect": 1610, "unseen": 123},
                "combined": {"predictions": 1000100, "self_predictions": 100, "paper_incorrect_pct": 0.0,
                             "paper_incorrect": 1, "paper_unseen_pct": 12.45, "paper_unseen": 124504,
                             "per_frame_incorrect_pct": 2.05, "per_frame_incorrect": 4101,
                             "per_frame_predictions": 200000}}})");
  ev::ReportDef def;
  def.sample_frames = false;
  const std::string html = slurp(ev::write_report(d.string(), def));
  EXPECT_NE(html.find("<th colspan=\"4\">Paper Table 1 (%)</th>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"paper\">11.71</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>12.3</td>"), std::string::npos);
  EXPECT_EQ(html.find("<td>12.2</td>"), std::string::npos);
  EXPECT_NE(html.find("12.3 %"), std::string::npos);  // headline
  // Δ: incorrect +0.5 (more incorrect than the paper) is worse, unseen 3.8 - 54.75 is worse, agent and
  // obstacle are uncoloured.
  EXPECT_NE(html.find("<td class=\"worse\">+0.5</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"worse\">-51.0</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"neutral\">-11.2</td>"), std::string::npos);
  EXPECT_EQ(html.find("class=\"pos\""), std::string::npos);
  EXPECT_NE(html.find("fewer <b>Incorrect</b> is better"), std::string::npos);
  // Ablations: 1610 / 5931 = 27.146 % -> 27.1; the full row comes first.
  EXPECT_NE(html.find("<tr><td>full</td><td>1110</td><td>12.3</td><td>3.8</td>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>no_clearing</td><td>5931</td><td>27.1</td><td>2.1</td>"), std::string::npos);
  // The paper reading's shares from their counts: 124504 / 1000000 = 12.4504 % -> 12.5 (re-rounding the
  // stored 12.45 gives 12.4); 4101 / 200000 = 2.0505 % -> 2.1 (the stored 2.05 gives 2.0).
  EXPECT_NE(html.find("<tr><td>combined</td><td>1000000</td><td>0.0</td><td>12.5</td><td>2.1</td>"),
            std::string::npos)
      << html.substr(html.find("<tr><td>combined"), 200);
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
  // The headline is the paper table's (Self excluded, location reading), as table.md and batch's line.
  std::smatch sm;
  const std::string summary = slurp(d / "summary.json");
  ASSERT_TRUE(std::regex_search(
      summary, sm,
      std::regex(
          R"re("paper_table":\s*\{\s*"predictions":\s*(\d+),\s*"self":\s*(\d+),\s*"incorrect_pct":\s*([0-9.]+))re")))
      << summary;
  char pct[32];
  std::snprintf(pct, sizeof pct, "%.1f %%", std::stod(sm[3]));
  EXPECT_NE(html.find(sm[1].str() + " scored predictions"), std::string::npos) << sm[1];
  EXPECT_NE(html.find("; " + sm[2].str() + " more lie on the very person who swerved"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>Incorrect predictions (error &gt; 0.4 m)</td><td>" + std::string(pct)),
            std::string::npos)
      << pct;
  EXPECT_NE(html.find("<th rowspan=\"2\">Self (excluded)</th>"), std::string::npos);
  EXPECT_NE(slurp(d / "table.md").find(std::string(pct).substr(0, std::string(pct).size() - 2) + " ("),
            std::string::npos);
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

TEST(CostmapPreview, NorthUpDarkForHighCostGreyForUnknown) {
  namespace pr = crowdsight::predictor;
  pr::Costmap m;
  m.def.width = 4;
  m.def.height = 2;
  // Row 0 (lowest y): free, low, high, lethal; row 1: unknown everywhere.
  m.cells = {0, 40, 200, pr::kCostLethal, 255, 255, 255, 255};
  const ev::Image img = ev::costmap_preview(m, 100);
  ASSERT_EQ(img.width, 320);        // 4 cells x 50 px, widened to fit the legend
  ASSERT_EQ(img.height, 100 + 36);  // 2 x 50 px + legend
  const auto lum = [&](int x, int y) {
    const auto c = img.at(x, y);
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
  };
  // Bottom row of cells (y 50..99) is row 0.
  EXPECT_EQ(img.at(25, 75), (ev::Rgb{255, 255, 255}));
  EXPECT_GT(lum(75, 75), lum(125, 75));
  EXPECT_GT(lum(125, 75), lum(175, 75));
  EXPECT_LT(lum(175, 75), 20.0);                        // lethal is (nearly) black
  EXPECT_EQ(img.at(25, 25), (ev::Rgb{128, 128, 128}));  // unknown, top row
  const fs::path d = out_dir("costmap_preview");
  ev::write_costmap_preview(m, (d / "m.png").string(), 100);
  const cv::Mat back = cv::imread((d / "m.png").string());
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 320);
}

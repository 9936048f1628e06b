// report.html in a real browser (issue 15 item 10): Debian's chromium, headless, renders a freshly
// generated report without console messages (the report has no scripts, so any is an error: a
// blocked resource, a parse problem), its DOM holds the tables, and the screenshot is not blank.
// Skips with a message where chromium is not installed (CI installs it: tools/dev deps-browser).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "");
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0)
        return (fs::path(dir) / name).string();
  }
  return {};
}

struct Browser {
  std::string exe;
  fs::path work;
  /// chromium headless with ARGS on URL; stdout to out, stderr (with console messages) to err.
  int run(const std::string& args, const std::string& url, const fs::path& out, const fs::path& err) const {
    static int n = 0;
    const fs::path profile = work / ("profile" + std::to_string(n++));
    return sh("timeout 180 '" + exe +
              "' --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars "
              "--user-data-dir='" +
              profile.string() + "' --enable-logging=stderr --v=0 " + args + " '" + url + "' > '" +
              out.string() + "' 2> '" + err.string() + "'");
  }
};

/// Console lines chromium logged (`...:CONSOLE...` or `Uncaught`).
std::vector<std::string> console_lines(const std::string& log) {
  std::vector<std::string> out;
  std::stringstream ss(log);
  for (std::string l; std::getline(ss, l);)
    if (l.find(":CONSOLE") != std::string::npos || l.find("Uncaught") != std::string::npos) out.push_back(l);
  return out;
}

class ReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    b_.exe = find_chromium();
    if (b_.exe.empty())
      GTEST_SKIP() << "chromium not on PATH: the real-browser check of report.html is skipped "
                      "(install it with tools/dev deps-browser, as CI does)";
    b_.work = fs::temp_directory_path() / ("crowdsight_browser_" + std::to_string(::getpid()));
    fs::remove_all(b_.work);
    fs::create_directories(b_.work);
  }
  void TearDown() override {
    std::error_code ec;
    if (!b_.work.empty()) fs::remove_all(b_.work, ec);
  }
  Browser b_;
};

TEST_F(ReportBrowser, ConsoleErrorsAreDetected) {
  // The detector itself: a page with a script error must be reported.
  std::ofstream(b_.work / "bad.html")
      << "<html><body><p>x</p><script>throw new Error('kaboom');</script></body></html>";
  ASSERT_EQ(b_.run("--dump-dom", "file://" + (b_.work / "bad.html").string(), b_.work / "dom.txt",
                   b_.work / "err.txt"),
            0)
      << slurp(b_.work / "err.txt");
  const auto lines = console_lines(slurp(b_.work / "err.txt"));
  ASSERT_FALSE(lines.empty()) << slurp(b_.work / "err.txt");
  EXPECT_THAT(lines.front(), HasSubstr("kaboom"));
}

TEST_F(ReportBrowser, FreshReportRendersCleanly) {
  const fs::path out = b_.work / "batch";
  const std::string src = CROWDSIGHT_SOURCE_DIR;
  ASSERT_EQ(sh("cd '" + src + "' && '" + CROWDSIGHT_CLI +
               "' batch scenarios/paper.yaml --seeds 3 --no-progress -o '" + out.string() + "' > '" +
               (b_.work / "batch.log").string() + "' 2>&1"),
            0)
      << slurp(b_.work / "batch.log");
  const std::string url = "file://" + (out / "report.html").string();
  // DOM: the page parsed, tables and images are there.
  ASSERT_EQ(b_.run("--dump-dom", url, b_.work / "dom.html", b_.work / "dom.err"), 0)
      << slurp(b_.work / "dom.err");
  const std::string dom = slurp(b_.work / "dom.html");
  EXPECT_THAT(dom, HasSubstr("<table class=\"bands\">"));
  EXPECT_THAT(dom, HasSubstr("Paper Table 1 (%)"));
  EXPECT_THAT(dom, HasSubstr("<td>full</td>"));
  EXPECT_THAT(dom, HasSubstr("data:image/png;base64,"));
  EXPECT_TRUE(console_lines(slurp(b_.work / "dom.err")).empty()) << slurp(b_.work / "dom.err");
  // Screenshot: exists, has the window size, and is not a blank or single-colour page.
  const fs::path shot = b_.work / "shot.png";
  ASSERT_EQ(b_.run("--screenshot='" + shot.string() + "' --window-size=1400,2000", url, b_.work / "shot.out",
                   b_.work / "shot.err"),
            0)
      << slurp(b_.work / "shot.err");
  const auto console = console_lines(slurp(b_.work / "shot.err"));
  EXPECT_TRUE(console.empty()) << console.front();
  const cv::Mat img = cv::imread(shot.string());
  ASSERT_FALSE(img.empty()) << "no screenshot at " << shot;
  EXPECT_EQ(img.cols, 1400);
  EXPECT_EQ(img.rows, 2000);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 15.0) << "screenshot nearly one colour (mean " << mean[0] << ")";
  // Text and figures everywhere, not just a header: the top, middle and lower thirds all vary.
  for (int k = 0; k < 3; ++k) {
    cv::meanStdDev(grey(cv::Rect(0, k * 2000 / 3, 1400, 2000 / 3)), mean, stddev);
    EXPECT_GT(stddev[0], 8.0) << "third " << k << " of the screenshot is (nearly) blank";
  }
}

}  // namespace

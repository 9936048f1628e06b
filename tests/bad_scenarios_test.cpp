// The bad-input catalogue: every file in tests/bad_scenarios/ is a malformed scenario whose leading
// `# expect: LINE: key: message` comments state the diagnostics `crowdsight validate` must print.
// Each file is run through the real CLI (exit code 2, stderr names file, line and key).
#include "cli_util.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const fs::path kCatalogue = fs::path(CROWDSIGHT_SOURCE_DIR) / "tests" / "bad_scenarios";

struct CliResult {
  int exit_code = -1;
  std::string err;  ///< stderr (stdout is discarded)
};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Run `crowdsight validate ARGS...`, capturing stderr.
CliResult validate(const std::vector<std::string>& args) {
  std::string cmd = shell_quote(CROWDSIGHT_CLI) + " validate";
  for (const auto& a : args) cmd += " " + shell_quote(a);
  const crowdsight::test::CliResult run = crowdsight::test::run_shell(cmd + " 2>&1 1>/dev/null");
  CliResult r;
  r.exit_code = run.exit_code;
  r.err = run.out;
  return r;
}

/// One expected diagnostic from a `# expect:` comment.
struct Expectation {
  int line = 0;      ///< 0 = whole-file diagnostic (no line, no key)
  std::string rest;  ///< "key: message" (or just "message" for whole-file ones)
};

std::vector<Expectation> expectations(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Expectation> out;
  static const std::regex with_line(R"(^# expect: ([0-9]+): (.+)$)");
  static const std::regex without_line(R"(^# expect: (.+)$)");
  std::string l;
  while (std::getline(in, l) && l.rfind("# expect: ", 0) == 0) {
    std::smatch m;
    if (std::regex_match(l, m, with_line))
      out.push_back({std::stoi(m[1]), m[2]});
    else if (std::regex_match(l, m, without_line))
      out.push_back({0, m[1]});
  }
  return out;
}

std::vector<std::string> catalogue() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kCatalogue, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A scratch directory under the build tree, removed at the end of the test.
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& name)
      : path(fs::path(CROWDSIGHT_BINARY_DIR) / "tests" /
             ("scratch_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    for (const auto& e : fs::directory_iterator(path, ec))
      fs::permissions(e.path(), fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
};

class BadScenario : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(BadScenarioCatalogue, HasAtLeastTwentyCasesEachWithAnExpectation) {
  const auto names = catalogue();
  EXPECT_GE(names.size(), 20u);
  for (const auto& n : names)
    EXPECT_FALSE(expectations(kCatalogue / n).empty()) << n << " has no '# expect:' line";
}

TEST_P(BadScenario, ValidateExitsTwoAndNamesFileLineAndKey) {
  const fs::path file = kCatalogue / GetParam();
  const auto expected = expectations(file);
  ASSERT_FALSE(expected.empty()) << "no '# expect:' comment in " << file;
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const auto& e : expected) {
    // Diagnostic::str(): `file:line: key: message`, or `file: message` for whole-file problems.
    const std::string want =
        file.string() + (e.line > 0 ? ":" + std::to_string(e.line) + ": " : ": ") + e.rest;
    EXPECT_THAT(r.err, HasSubstr(want));
  }
  // Only the expected problems (and the count line), nothing spurious.
  const auto lines = std::count(r.err.begin(), r.err.end(), '\n');
  EXPECT_EQ(lines, static_cast<long>(expected.size()) + 1) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenario, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.substr(0, p.param.size() - 5);  // drop ".yaml"
                           std::replace_if(
                               n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return n;
                         });

TEST(BadScenarioCatalogue, SeveralMistakesAreAllReportedInOnePass) {
  const fs::path file = kCatalogue / "several_mistakes.yaml";
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_GE(expectations(file).size(), 5u);
  EXPECT_THAT(r.err, HasSubstr(std::to_string(expectations(file).size()) + " problems found"));
  // Reported in file order.
  std::vector<int> lines;
  static const std::regex diag(R"(several_mistakes\.yaml:([0-9]+): )");
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), diag), end; it != end; ++it)
    lines.push_back(std::stoi((*it)[1]));
  EXPECT_EQ(lines.size(), expectations(file).size());
  EXPECT_TRUE(std::is_sorted(lines.begin(), lines.end())) << r.err;
}

TEST(BadScenarioCatalogue, SeveralFilesAreAllChecked) {
  const fs::path a = kCatalogue / "zero_rays.yaml", b = kCatalogue / "negative_radius.yaml";
  const fs::path good = fs::path(CROWDSIGHT_SOURCE_DIR) / "scenarios" / "paper.yaml";
  const CliResult r = validate({a.string(), good.string(), b.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(a.string() + ":5: lidar.rays:"));
  EXPECT_THAT(r.err, HasSubstr(b.string() + ":4: obstacles[0].circle.radius:"));
  EXPECT_THAT(r.err, HasSubstr("2 problems found"));
}

TEST(BadScenarioCatalogue, GoodScenarioPassesValidate) {
  const CliResult r = validate({(fs::path(CROWDSIGHT_SOURCE_DIR) / "scenarios" / "paper.yaml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(BadInput, MissingFile) {
  const fs::path file = kCatalogue / "does_not_exist.yaml";
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ": no such file"));
}

TEST(BadInput, DirectoryInsteadOfFile) {
  const CliResult r = validate({kCatalogue.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(kCatalogue.string() + ": not a regular file"));
}

TEST(BadInput, ZeroByteFile) {
  ScratchDir dir("zero_byte");
  const fs::path file = dir.path / "empty.yaml";
  std::ofstream(file).close();
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ": file is empty"));
}

TEST(BadInput, UnreadableFile) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: chmod 000 does not stop root from reading";
  ScratchDir dir("unreadable");
  const fs::path file = dir.path / "secret.yaml";
  std::ofstream(file) << "world: {min: [-5, -5], max: [5, 5]}\n";
  fs::permissions(file, fs::perms::none);
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ": cannot open file for reading"));
}

TEST(BadInput, BinaryGarbage) {
  ScratchDir dir("garbage");
  const fs::path file = dir.path / "garbage.yaml";
  std::string bytes;
  for (int i = 0; i < 512; ++i) bytes += static_cast<char>((i * 131 + 7) % 256);
  std::ofstream(file, std::ios::binary) << bytes;
  const CliResult r = validate({file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(file.string()));
}

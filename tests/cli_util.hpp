// Shared helpers of the end-to-end CLI tests: run the real `crowdsight` binary (CROWDSIGHT_CLI)
// capturing both streams, reading a file back, and a fresh per-process temporary directory.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace crowdsight::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  ///< stdout + stderr
};

/// Run the shell command `cmd`, capturing what it writes to stdout (redirect inside `cmd` for stderr).
inline CliResult run_shell(const std::string& cmd) {
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// Run `crowdsight ARGS` (ARGS is shell text), capturing stdout and stderr together.
inline CliResult cli(const std::string& args) {
  return run_shell(std::string(CROWDSIGHT_CLI) + " " + args + " 2>&1");
}

/// The whole file ("" when it cannot be read).
inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Remove `dir` when the test program exits, unless a test failed: then it is kept for a look, and its
/// path printed. Per-process names (…_PID) would otherwise pile up under /tmp, one set per run.
inline void remove_at_exit(const std::filesystem::path& dir) {
  struct Registry {
    std::mutex mutex;
    std::vector<std::filesystem::path> dirs;
    ~Registry() {
      const bool failed = ::testing::UnitTest::GetInstance()->Failed();
      for (const auto& d : dirs) {
        std::error_code ec;
        if (!failed)
          std::filesystem::remove_all(d, ec);
        else if (std::filesystem::exists(d, ec))
          std::fprintf(stderr, "[test] a test failed: kept %s\n", d.c_str());
      }
    }
  };
  static Registry registry;  // constructed after gtest's UnitTest, so destroyed before it
  const std::lock_guard<std::mutex> lock(registry.mutex);
  registry.dirs.push_back(dir);
}

/// An empty directory crowdsight_STEM_PID under the temporary directory (removed first if it exists,
/// and at exit unless a test failed).
inline std::filesystem::path temp_dir(const std::string& stem) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("crowdsight_" + stem + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  remove_at_exit(d);
  return d;
}

}  // namespace crowdsight::test

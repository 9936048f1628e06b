// Shared helpers of the replay tests: small synthetic ewap recordings written by the test (a fresh
// directory, H.txt, obsmat.txt rows, map.png), reading a file back and running the CLI.
#pragma once

#include "cli_util.hpp"  // read

#include <sys/wait.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <unistd.h>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace crowdsight::test {

namespace fs = std::filesystem;

/// `crowdsight ARGS > LOG 2>&1`; the exit code (-1 when it did not exit).
inline int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// An empty directory `name` under the temporary directory (removed first if it exists) with the
/// H.txt of an ewap recording at 20 px per metre: world x = 0.05 col - half, y = half - 0.05 row.
inline fs::path new_ewap_dir(const std::string& name, int half) {
  const fs::path dir =
      fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));  // parallel checkouts
  fs::remove_all(dir);
  fs::create_directories(dir);
  remove_at_exit(dir);
  std::ofstream(dir / "H.txt") << "0 0.05 -" << half << "\n-0.05 0 " << half << "\n0 0 1\n";
  return dir;
}

/// One obsmat.txt row as ewap writes it: frame, person id, x, 0, y, vx, 0, vy (m, m/s).
inline void obsmat_row(std::ostream& out, long frame, int id, double x, double y, double vx, double vy) {
  out << frame << ' ' << id << ' ' << x << " 0 " << y << ' ' << vx << " 0 " << vy << '\n';
}

/// An 8-bit map.png in `dir` (white = obstacle).
inline void write_map(const fs::path& dir, const cv::Mat& map) {
  cv::imwrite((dir / "map.png").string(), map);
}

}  // namespace crowdsight::test

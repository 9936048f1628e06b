// Each CLI verb lives in its own cmd_<verb>.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>

namespace crowdsight::cli {

/// Exit codes shared by every verb.
enum Exit : int { kOk = 0, kFailure = 1, kBadInput = 2 };

void add_validate(CLI::App& app);
void add_run(CLI::App& app);
void add_predict(CLI::App& app);
void add_replay(CLI::App& app, int argc, char** argv);
/// batch and merge record their command line in summary.json.
void add_batch(CLI::App& app, int argc, char** argv);
void add_merge(CLI::App& app, int argc, char** argv);
void add_report(CLI::App& app);
void add_suite(CLI::App& app, int argc, char** argv);
void add_walkers(CLI::App& app, int argc, char** argv);

}  // namespace crowdsight::cli

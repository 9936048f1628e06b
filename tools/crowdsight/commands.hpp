// Each CLI verb lives in its own cmd_<verb>.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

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

// --- shared helpers (cli_support.cpp) ---
/// Seeds and counts: digits only, so `--seed -1` is refused instead of wrapping to 2^64-1.
CLI::Validator non_negative_integer();
/// 1, 2, ... (a count that must not be 0): "must be a positive integer (1, 2, ...), got '0'".
CLI::Validator positive_integer();
/// Finite numbers > 0 (>= 0): "must be > 0, got '0'" rather than CLI11's range with DBL_MAX spelled out.
CLI::Validator positive_number();
CLI::Validator non_negative_number();
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate nearest to `word` by edit distance, or "" when none is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);
/// argv[1] names no verb: print "unknown command 'x' (did you mean 'y'?)" and return kBadInput; else kOk.
int check_verb(const CLI::App& app, int argc, char** argv);
/// After a parse error: for each option in argv the verb argv[1] does not have, print
/// "unknown option '--seed' (did you mean '--seeds'?)" on stderr; returns how many it printed.
int suggest_options(const CLI::App& app, int argc, char** argv);
/// An output directory that is a file (or lies under one) is bad input (sim::InputError); creates nothing.
void check_out_dir(const std::string& dir, const std::string& option = "--out");
/// check_out_dir, then create it; a path that is a file (or under one) is bad input (sim::InputError).
void prepare_out_dir(const std::string& dir, const std::string& option = "--out");

}  // namespace crowdsight::cli

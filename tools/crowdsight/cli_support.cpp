// Small helpers shared by the verbs: option validators, did-you-mean, output directories.
#include "commands.hpp"

#include <crowdsight/sim/diagnostics.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace crowdsight::cli {

CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!s.empty() && s.size() <= 19 && s.find_first_not_of("0123456789") == std::string::npos) return {};
        if (!s.empty() && s[0] == '-')
          return "must be a non-negative integer (0, 1, 2, ...), got '" + s + "'";
        return "expected a non-negative integer, got '" + s + "'";
      },
      "UINT");
}

CLI::Validator positive_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits =
            !s.empty() && s.size() <= 19 && s.find_first_not_of("0123456789") == std::string::npos;
        if (digits && s.find_first_not_of('0') != std::string::npos) return {};
        if (digits || (!s.empty() && s[0] == '-'))
          return "must be a positive integer (1, 2, ...), got '" + s + "'";
        return "expected a positive integer, got '" + s + "'";
      },
      "N>=1");
}

namespace {
CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& s) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != s.size() || !std::isfinite(v)) return "expected a number, got '" + s + "'";
        if (allow_zero ? v < 0.0 : v <= 0.0)
          return std::string(allow_zero ? "must be >= 0" : "must be > 0") + ", got '" + s + "'";
        return {};
      },
      allow_zero ? "NUMBER>=0" : "NUMBER>0");
}
}  // namespace

CLI::Validator positive_number() {
  return number_check(false);
}
CLI::Validator non_negative_number() {
  return number_check(true);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1] ? 1u : 0u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 3 + 1);  // at most ~1/3 of the letters wrong
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

int check_verb(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return kOk;
  const std::string word = argv[1];
  if (word.empty() || word[0] == '-') return kOk;  // an option (--help, --version): CLI11 handles it
  std::vector<std::string> verbs;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    verbs.push_back(sub->get_name());
  if (std::find(verbs.begin(), verbs.end(), word) != verbs.end()) return kOk;
  const std::string best = closest(word, verbs);
  std::string all;
  for (const auto& v : verbs) all += (all.empty() ? "" : ", ") + v;
  std::cerr << "crowdsight: unknown command '" << word << "'"
            << (best.empty() ? "" : " (did you mean '" + best + "'?)") << "\ncommands: " << all
            << "; see crowdsight --help\n";
  return kBadInput;
}

int suggest_options(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return 0;
  const CLI::App* verb = nullptr;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == argv[1]) verb = sub;
  if (verb == nullptr) return 0;
  std::vector<std::string> names;  // --long and -s spellings of the verb's options
  for (const auto* o : verb->get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& n : o->get_snames()) names.push_back("-" + n);
  }
  int reported = 0;
  for (int i = 2; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 2 || word[0] != '-' ||
        (word[1] != '-' && std::isdigit(static_cast<unsigned char>(word[1]))))
      continue;  // a value, or a negative number
    word = word.substr(0, word.find('='));
    if (std::find(names.begin(), names.end(), word) != names.end()) continue;
    const std::string best = closest(word, names);
    std::cerr << "crowdsight " << verb->get_name() << ": unknown option '" << word << "'"
              << (best.empty() ? "" : " (did you mean '" + best + "'?)") << "\n";
    ++reported;
  }
  return reported;
}

void check_out_dir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw sim::InputError(sim::Diagnostic{option, 0, "", "the output directory is empty"});
  std::error_code ec;
  const fs::path p(dir);
  const auto st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw sim::InputError(sim::Diagnostic{option, 0, "", "'" + dir + "' exists and is not a directory"});
  if (fs::exists(st)) {
    if (::access(p.c_str(), W_OK | X_OK) != 0)
      throw sim::InputError(sim::Diagnostic{option, 0, "", "'" + dir + "' is not writable"});
    return;
  }
  // The nearest existing ancestor must be a writable directory, too (`--out file.txt/sub`).
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    const auto ast = fs::status(a, ec);
    if (fs::exists(ast)) {
      if (!fs::is_directory(ast))
        throw sim::InputError(sim::Diagnostic{
            option, 0, "", "cannot create '" + dir + "': '" + a.string() + "' is not a directory"});
      if (::access(a.c_str(), W_OK | X_OK) != 0)
        throw sim::InputError(sim::Diagnostic{
            option, 0, "", "cannot create '" + dir + "': '" + a.string() + "' is not writable"});
      return;
    }
    if (a == a.parent_path()) break;
  }
  // A relative path with no existing ancestor is created in the working directory.
  if (p.is_relative() && ::access(".", W_OK | X_OK) != 0)
    throw sim::InputError(
        sim::Diagnostic{option, 0, "", "cannot create '" + dir + "': the working directory is not writable"});
}

void prepare_out_dir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  check_out_dir(dir, option);
  std::error_code ec;
  const fs::path p(dir);
  fs::create_directories(p, ec);
  if (ec || !fs::is_directory(p, ec))
    throw sim::InputError(sim::Diagnostic{
        option, 0, "",
        "cannot create the directory '" + dir + "'" + (ec ? ": " + ec.message() : std::string())});
}

}  // namespace crowdsight::cli

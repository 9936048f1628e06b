// The one place scenarios are read from YAML. Unknown keys, wrong types, non-finite numbers and
// impossible geometry are reported as `file:line: key: message`, all of them in one pass.
#pragma once

#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace crowdsight::sim {

/// The names a YAML key may take and what each selects (an enum key such as `walker.model`).
template <class E>
using Choices = std::initializer_list<std::pair<const char*, E>>;

/// `name` looked up in `choices`: true with `out` set, or false with `message` = "expected a, b or c, got
/// 'name'" (`out` unchanged). The one rule for every enum key of a scenario file.
template <class E>
bool pick_choice(const std::string& name, std::span<const std::pair<const char*, E>> choices, E& out,
                 std::string& message) {
  std::string names;
  std::size_t k = 0;
  for (const auto& [n, value] : choices) {
    if (name == n) {
      out = value;
      return true;
    }
    names += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + std::string(n);
    ++k;
  }
  message = "expected " + names + ", got '" + name + "'";
  return false;
}
template <class E>
bool pick_choice(const std::string& name, Choices<E> choices, E& out, std::string& message) {
  return pick_choice(name, std::span<const std::pair<const char*, E>>(choices.begin(), choices.size()), out,
                     message);
}

/// Read access to one extra top-level section of a scenario file (`predictor:`, `eval:`), for the
/// library that owns that section's struct. Same checks and messages as the simulator's own
/// sections (`file:line: section.key: message`); every key not read is reported as unknown, with a
/// did-you-mean, after the parser returns. yaml-cpp stays private to sim.
class SectionReader {
 public:
  virtual ~SectionReader() = default;
  virtual const std::string& name() const = 0;  ///< the section, e.g. "predictor"
  virtual int line(
      const std::string& key = "") const = 0;  ///< line of `key` (of the section if "" or absent)
  virtual bool has(const std::string& key) const = 0;
  /// Optional values: absent leaves `out` unchanged and returns false; a wrong type or a value
  /// outside [lo, hi] (lo excluded when strict_lo) is reported and leaves `out` unchanged.
  virtual bool get(const std::string& key, bool& out) = 0;
  virtual bool get(const std::string& key, std::string& out) = 0;
  virtual bool get_in(const std::string& key, double& out, double lo, double hi, bool strict_lo = false) = 0;
  virtual bool get_in(const std::string& key, int& out, int lo, int hi) = 0;
  /// Report a problem with `key` of this section at its line (`key` "" = the section itself).
  virtual void error(const std::string& key, const std::string& message) = 0;
  /// Optional enum key: absent leaves `out` unchanged and returns false; a name not in `choices` is
  /// reported (pick_choice's message) and leaves `out` unchanged.
  template <class E>
  bool get_choice(const std::string& key, E& out, Choices<E> choices) {
    return get_choice(key, out, std::span<const std::pair<const char*, E>>(choices.begin(), choices.size()));
  }
  /// The same with a table of names (e.g. predictor::velocity_source_names()).
  template <class E>
  bool get_choice(const std::string& key, E& out, std::span<const std::pair<const char*, E>> choices) {
    std::string name, message;
    if (!get(key, name)) return false;
    if (pick_choice(name, choices, out, message)) return true;
    error(key, message);
    return false;
  }
};

/// A parser for one extra top-level section. Sections without a registered parser are unknown keys.
struct SectionParser {
  std::string name;                           ///< top-level key
  std::function<void(SectionReader&)> parse;  ///< called when the section is present (a mapping)
  bool required = false;                      ///< read_sections_file: missing section is an error
};
using SectionParsers = std::vector<SectionParser>;

/// One value set from the command line (`--set walker.model=orca`), applied to the file's YAML
/// before it is read, so it is checked exactly like a value written in the file. `key` is a dotted
/// path of mapping keys and list indices (`obstacles[2].random.size`; missing mappings are created, list
/// entries must exist in the file), `value` is YAML (a scalar or a flow value). Problems with it are
/// reported as `<origin>: key: message` (no file line).
struct Override {
  std::string key;
  std::string value;
  std::string origin;  ///< what the user typed, for messages; "" = "--set KEY=VALUE"
  std::string label() const { return origin.empty() ? "--set " + key + "=" + value : origin; }
};
using Overrides = std::vector<Override>;

/// Parse "KEY=VALUE" (KEY: dot-separated names of letters, digits and '_', each optionally followed by
/// list indices `[k]`). Throws InputError
/// (file `--set`) for anything else.
Override parse_override(const std::string& text);
/// The overrides as text, one "KEY=VALUE" line each ("" for none): what a configuration hash covers.
std::string overrides_text(const Overrides& overrides);

/// Blames problems found with overrides applied on the command line that caused them. A diagnostic about
/// an overridden key, under it, or about the entry or section an override changed (`obstacles[1]` for
/// `obstacles[1].radius=0.3`) names the override instead of the file (file "--set KEY=VALUE", no line; the
/// last such override wins). Any other one keeps its file and line and gets "(with --set ... applied)",
/// since the file as written may not have it. Diagnostics already naming a --set are left as they are.
void blame_overrides(std::vector<Diagnostic>& diagnostics, const Overrides& overrides);

/// Parse and validate `path`; `sections` parse the top-level sections that are not the simulator's.
/// Throws InputError listing every problem found.
Scenario load_scenario(const std::string& path, const SectionParsers& sections = {},
                       const Overrides& overrides = {});

/// Parse and validate YAML text; `file` is used in messages. Throws InputError. With `load_data`
/// false a `dataset:` is left unresolved: adjust it, then call load_dataset (dataset.hpp).
Scenario parse_scenario(const std::string& yaml_text, const std::string& file,
                        const SectionParsers& sections = {}, bool load_data = true);

/// Like load_scenario but returns every problem instead of throwing (for `crowdsight validate`).
/// `out` receives the scenario when the returned list is empty.
std::vector<Diagnostic> check_scenario_file(const std::string& path, Scenario* out = nullptr,
                                            const SectionParsers& sections = {},
                                            const Overrides& overrides = {});
std::vector<Diagnostic> check_scenario_text(const std::string& yaml_text, const std::string& file,
                                            Scenario* out = nullptr, const SectionParsers& sections = {},
                                            bool load_data = true, const Overrides& overrides = {});

/// Read only the given sections of a YAML file: a scenario (its other sections are not read) or a
/// parameter file holding nothing but these sections (anything else is an unknown key). A scenario
/// (it has world: or dataset:) lacking a required section is not an error when `defaulted` is given:
/// the section's name is appended to it instead (its defaults apply; the caller may say so).
/// `*is_scenario` (if given) tells whether the file is a scenario.
std::vector<Diagnostic> read_sections_file(const std::string& path, const SectionParsers& sections,
                                           std::vector<std::string>* defaulted = nullptr,
                                           bool* is_scenario = nullptr);

/// "" when different seeds give different episodes; otherwise a warning saying that every seed is
/// the same episode (no random generators, no random goals, no jitter_m / start_phase: random, no
/// sensor noise), for `crowdsight validate` and `batch`.
std::string identical_seeds_warning(const Scenario& scenario);

/// "" unless the scenario has no walking person (authored or generated; recorded people count as walking):
/// then a warning that the method has nothing to read.
std::string no_walkers_warning(const Scenario& scenario);

/// "" unless the scenario sets a moving robot's keys (robot.v_max, accel_max, omega_max_deg,
/// alpha_max_deg, goal_tolerance) without robot.goal, which leaves the robot fixed: then a warning naming
/// them.
std::string fixed_robot_warning(const Scenario& scenario);

/// Semantic checks on an already-built scenario (also used for scenarios built in code).
std::vector<Diagnostic> validate_scenario(const Scenario& scenario);

}  // namespace crowdsight::sim

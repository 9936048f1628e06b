// crowdsight batch / merge: per-seed files under DIR/seeds, resume, shards, outputs.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/hashing.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/eval/summary.hpp>
#include <crowdsight/eval/table.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <sstream>

namespace crowdsight::eval {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<std::uint64_t> shard_seeds(std::uint64_t first, std::int64_t count, int k, int n) {
  std::vector<std::uint64_t> out;
  for (std::int64_t i = 0; i < count; ++i)
    if (i % n == k) out.push_back(first + static_cast<std::uint64_t>(i));
  return out;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// DIR/seeds/<kind>_<seed, 8 digits>.txt
fs::path seeds_entry(const fs::path& dir, const char* kind, std::uint64_t seed) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s_%08" PRIu64 ".txt", kind, seed);
  return dir / "seeds" / buf;
}

fs::path seed_file(const fs::path& dir, std::uint64_t seed) {
  return seeds_entry(dir, "seed", seed);
}

/// The seed's navigation results (written when the scenario has a robot goal; not in result_hash).
fs::path nav_file(const fs::path& dir, std::uint64_t seed) {
  return seeds_entry(dir, "nav", seed);
}

/// The evaluation settings as one line (manifest, config hash). cell= is written only when not the
/// default, so that results from before the eval: section keep their config hash and result_hash.
std::string eval_string(const EvalDef& d) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "person_radius=%.9g correct_radius=%.9g band_width=%.9g max_range=%.9g boundary=%d",
                d.person_radius, d.correct_radius, d.band_width, d.max_range, d.include_boundary ? 1 : 0);
  std::string s = buf;
  if (d.cell != EvalDef{}.cell) {
    std::snprintf(buf, sizeof buf, " cell=%.9g", d.cell);
    s += buf;
  }
  return s;
}

/// Inverse of eval_string (merge rebuilds the settings from a manifest).
std::optional<EvalDef> parse_eval_string(const std::string& s) {
  EvalDef d;
  int boundary = 0, used = 0;
  if (std::sscanf(s.c_str(),
                  "person_radius=%lg correct_radius=%lg band_width=%lg max_range=%lg boundary=%d%n",
                  &d.person_radius, &d.correct_radius, &d.band_width, &d.max_range, &boundary, &used) != 5)
    return std::nullopt;
  d.include_boundary = boundary != 0;
  std::string rest = s.substr(static_cast<std::size_t>(used));
  if (!rest.empty()) {
    int more = 0;
    if (std::sscanf(rest.c_str(), " cell=%lg%n", &d.cell, &more) != 1 ||
        static_cast<std::size_t>(more) != rest.size())
      return std::nullopt;
  }
  if (!(d.band_width > 0 && d.max_range > 0 && d.cell > 0 && d.correct_radius > 0)) return std::nullopt;
  if (eval_string(d) != s) return std::nullopt;  // exact round trip, or refuse
  return d;
}

std::string variants_string(const std::vector<Variant>& vs) {
  std::string s;
  for (const auto& v : vs) s += (s.empty() ? "" : ",") + v.name;
  return s;
}

struct Manifest {
  int format = kSeedFormatVersion;
  std::string config_hash, scenario_path, scenario_name, scenario_hash, variants, eval;
  std::uint64_t first_seed = 0;
  std::int64_t seeds = 0;
  int shard_k = 0, shard_n = 1;
  bool navigation = false;       ///< the closed-loop benchmark ran (seeds/nav_<n>.txt); absent = false
  std::vector<std::string> set;  ///< the --set KEY=VALUE overrides, in order; written only when any
};

using Json = nlohmann::ordered_json;

std::string manifest_json(const Manifest& m) {
  Json j{{"format", m.format},
         {"config_hash", m.config_hash},
         {"scenario", m.scenario_path},
         {"scenario_name", m.scenario_name},
         {"scenario_hash", m.scenario_hash},
         {"variants", m.variants},
         {"eval", m.eval},
         {"first_seed", m.first_seed},
         {"seeds", m.seeds},
         {"shard", std::to_string(m.shard_k) + "/" + std::to_string(m.shard_n)},
         {"navigation", m.navigation}};
  if (!m.set.empty()) j["set"] = m.set;  // absent without overrides: older manifests stay byte-identical
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

sim::InputError input_error(const std::string& file, const std::string& key, const std::string& message,
                            int line = 0) {
  return sim::InputError(sim::Diagnostic{file, line, key, message});
}

/// DIR/manifest.json, every field required (but `navigation`, false when absent) and of the type
/// manifest_json() writes. Throws sim::InputError naming the file (and the line, or the field) when it
/// is absent, not JSON or incomplete.
Manifest read_manifest(const fs::path& dir) {
  const fs::path path = dir / "manifest.json";
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(file, "manifest", "missing or unreadable: not a crowdsight batch directory");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(upto), '\n'));
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line 1, ...: ..."
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw input_error(file, "manifest", "not valid JSON (" + what + ")", line);
  }
  if (!j.is_object()) throw input_error(file, "manifest", "must be a JSON object");
  auto field = [&](const char* key) -> const Json& {
    const auto it = j.find(key);
    if (it == j.end()) throw input_error(file, key, "required field is missing");
    return *it;
  };
  auto str = [&](const char* key) {
    const Json& v = field(key);
    if (!v.is_string()) throw input_error(file, key, "must be a string, got " + v.dump());
    return v.get<std::string>();
  };
  auto integer = [&](const char* key, bool non_negative) {
    const Json& v = field(key);
    if (!v.is_number_integer() || (non_negative && !v.is_number_unsigned()))
      throw input_error(file, key,
                        std::string("must be ") + (non_negative ? "a non-negative integer" : "an integer") +
                            ", got " + v.dump());
    return v;
  };
  Manifest m;
  m.format = integer("format", false).get<int>();
  m.config_hash = str("config_hash");
  m.scenario_path = str("scenario");
  m.scenario_name = str("scenario_name");
  m.scenario_hash = str("scenario_hash");
  m.variants = str("variants");
  m.eval = str("eval");
  m.first_seed = integer("first_seed", true).get<std::uint64_t>();
  m.seeds = integer("seeds", true).get<std::int64_t>();
  const std::string sh = str("shard");
  int k = -1, n = 0;
  char extra = 0;
  if (std::sscanf(sh.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 0 || k >= n)
    throw input_error(file, "shard", "must be \"k/N\" with 0 <= k < N, got \"" + sh + "\"");
  m.shard_k = k;
  m.shard_n = n;
  if (const auto it = j.find("navigation"); it != j.end()) {  // manifests before it lack the field
    if (!it->is_boolean()) throw input_error(file, "navigation", "must be true or false, got " + it->dump());
    m.navigation = it->get<bool>();
  }
  if (const auto it = j.find("set"); it != j.end()) {  // only present when the batch had --set values
    if (!it->is_array()) throw input_error(file, "set", "must be an array of \"KEY=VALUE\" strings");
    for (const auto& v : *it) {
      if (!v.is_string() || v.get<std::string>().find('=') == std::string::npos)
        throw input_error(file, "set", "must be an array of \"KEY=VALUE\" strings, got " + v.dump());
      m.set.push_back(v.get<std::string>());
    }
  }
  return m;
}

/// Seed files left as path.tmp.<pid> by a killed process whose pid is gone.
void remove_stale_temporaries(const fs::path& seeds_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(seeds_dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto p = name.find(".tmp.");
    if (p == std::string::npos) continue;
    const long pid = std::atol(name.c_str() + p + 5);
    if (pid > 0 && pid != static_cast<long>(::getpid()) && ::kill(static_cast<pid_t>(pid), 0) != 0 &&
        errno == ESRCH)
      fs::remove(e.path(), ec);
  }
}

class Progress {
 public:
  Progress(std::ostream& log, std::int64_t total, bool enabled)
      : log_(log),
        total_(total),
        enabled_(enabled && total > 0),
        tty_(::isatty(2) == 1),
        start_(Clock::now()) {}
  void tick() {
    const std::int64_t done = ++done_;
    if (!enabled_) return;
    std::lock_guard lock(mu_);
    const double el = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = el / static_cast<double>(done) * static_cast<double>(total_ - done);
    const std::int64_t step = done * 20 / total_;
    if (!tty_ && step == last_step_ && done != total_) return;
    last_step_ = step;
    char buf[160];
    std::snprintf(buf, sizeof buf, "[batch] %" PRId64 "/%" PRId64 " seeds  %.1f s elapsed  ETA %.1f s", done,
                  total_, el, eta);
    if (tty_)
      log_ << "\r" << buf << "   " << (done == total_ ? "\n" : "") << std::flush;
    else
      log_ << buf << "\n" << std::flush;
  }

 private:
  std::ostream& log_;
  std::int64_t total_;
  bool enabled_, tty_;
  Clock::time_point start_;
  std::atomic<std::int64_t> done_{0};
  std::int64_t last_step_ = -1;
  std::mutex mu_;
};

std::string fmt_csv(const char* fmt, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  return std::string(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

std::string entity_label(EntityRef e) {
  if (e.kind == EntityKind::Obstacle) return "o" + std::to_string(e.id);
  if (e.kind == EntityKind::Person) return "p" + std::to_string(e.id);
  return "-";
}

/// Aggregate the seed files of `seeds` (all valid) and write every output of DIR.
Aggregate write_outputs(const fs::path& dir, const std::vector<std::uint64_t>& seeds, RunInfo info) {
  OutputWriter w(dir.string(), info.eval);
  for (const auto seed : seeds) {
    const std::string text = read_text(seed_file(dir, seed));
    const auto r = parse_seed(text, info.config_hash, seed, info.eval);
    if (!r) throw std::runtime_error("seed file became invalid: " + seed_file(dir, seed).string());
    w.add(*r, text);
  }
  return w.finish(info);
}

/// navigation.md, navigation.csv and navigation_paths.csv of `nav`.
void write_navigation_outputs(const fs::path& dir, const NavResults& nav, const std::string& scenario_name) {
  sim::write_file_atomic((dir / "navigation.md").string(), navigation_markdown(nav, scenario_name));
  sim::write_file_atomic((dir / "navigation.csv").string(), navigation_csv(nav));
  sim::write_file_atomic((dir / "navigation_paths.csv").string(), navigation_paths_csv(nav));
}

/// Runs the navigation variants on the seeds of `seeds` without a valid seeds/nav_<n>.txt (resume, as for
/// the seed files: a file of another config, format or seed, truncated or corrupt counts as missing), writes
/// their files and the navigation outputs; returns the results of every seed.
NavResults write_navigation(const fs::path& dir, const Experiment& experiment, const std::string& cfg,
                            const std::vector<std::uint64_t>& seeds, int jobs, std::ostream& log) {
  const auto t0 = Clock::now();
  NavResults nav;
  nav.seeds = seeds;
  for (auto& v : nav.episodes) v.resize(seeds.size());
  std::vector<std::uint64_t> todo;
  std::vector<std::size_t> todo_at;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const fs::path f = nav_file(dir, seeds[i]);
    std::error_code ec;
    const auto eps = fs::exists(f, ec) ? parse_nav_seed(read_text(f), cfg, seeds[i]) : std::nullopt;
    if (!eps) {
      todo.push_back(seeds[i]);
      todo_at.push_back(i);
      continue;
    }
    for (int v = 0; v < kNavVariantCount; ++v)
      nav.episodes[static_cast<std::size_t>(v)][i] = (*eps)[static_cast<std::size_t>(v)];
  }
  if (!todo.empty()) {
    const NavResults ran = run_navigation(experiment, todo, jobs, planner_def_for(experiment.scenario));
    for (std::size_t k = 0; k < todo.size(); ++k) {
      sim::write_file_atomic(nav_file(dir, todo[k]).string(), serialize_nav_seed(ran, k, cfg));
      for (int v = 0; v < kNavVariantCount; ++v)
        nav.episodes[static_cast<std::size_t>(v)][todo_at[k]] = ran.episodes[static_cast<std::size_t>(v)][k];
    }
  }
  // Reused results are what merge reads too: the outputs are byte for byte those of one run.
  write_navigation_outputs(dir, nav, experiment.scenario.name);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "[batch] navigation: %zu seeds x %d variants (%zu run, %zu reused) in %.2f s wall -> "
                "navigation.md\n",
                seeds.size(), kNavVariantCount, todo.size(), seeds.size() - todo.size(),
                std::chrono::duration<double>(Clock::now() - t0).count());
  log << buf;
  return nav;
}

/// merge: the navigation results of `seeds` from the inputs' seeds/nav_<n>.txt, each seed's taken from
/// the directory its seed file comes from. Throws sim::InputError when one is missing or invalid, or when
/// two inputs hold different results for the same seed.
NavResults gather_navigation(const std::vector<std::string>& dirs, const std::vector<std::uint64_t>& seeds,
                             const std::vector<fs::path>& source_dirs, const std::string& cfg) {
  NavResults nav;
  nav.seeds = seeds;
  for (auto& v : nav.episodes) v.resize(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const fs::path from = nav_file(source_dirs[i], seeds[i]);
    const std::string text = read_text(from);
    const auto eps = parse_nav_seed(text, cfg, seeds[i]);
    if (!eps)
      throw input_error(from.string(), "navigation",
                        "missing or invalid navigation results of seed " + std::to_string(seeds[i]) +
                            " (its manifest.json says the navigation benchmark ran); rerun that batch");
    for (const auto& d : dirs) {
      const fs::path other = nav_file(d, seeds[i]);
      std::error_code ec;
      if (!fs::exists(other) || fs::equivalent(other, from, ec)) continue;
      const std::string t = read_text(other);
      if (t != text && parse_nav_seed(t, cfg, seeds[i]))
        throw input_error(other.string(), "navigation",
                          "shards disagree: the navigation results of seed " + std::to_string(seeds[i]) +
                              " differ from " + from.string() + "; refusing to merge");
    }
    for (int v = 0; v < kNavVariantCount; ++v)
      nav.episodes[static_cast<std::size_t>(v)][i] = (*eps)[static_cast<std::size_t>(v)];
  }
  return nav;
}

void print_headline(std::ostream& log, const Aggregate& a, const EvalDef& def) {
  if (a.stats.empty()) return;
  // The paper table's reading (table.md, summary.json -> paper_table): first confirmation, Self
  // excluded, location reading.
  const auto& t = a.stats[0].table_location[0];
  const auto& r = a.stats[0].recall;
  const auto pct = [](std::optional<double> v) {
    char b[32];
    if (!v) return std::string("-");
    std::snprintf(b, sizeof b, "%.1f %%", *v);
    return std::string(b);
  };
  // No lead time at all (every recalled interval censored, or none recalled) is "-", not 0.00 s.
  std::string lead = "-";
  if (const auto m = quantile(r.lead_times, 0.5)) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f s", *m);
    lead = b;
  }
  // No eligible interval (no person reacted to a hidden entity): no recall, "-" (summary.json has null).
  std::string recall = "-";
  if (const auto rc = r.recall()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", *rc);
    recall = b;
  }
  char within[32];
  std::snprintf(within, sizeof within, "%.1f m", def.max_range);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "[batch] %s: incorrect %s, unseen %s (location reading); hidden recall %s (%" PRId64
                "/%" PRId64 "), lead time median %s\n",
                paper_count_phrase(t, within).c_str(), pct(t.overall_pct_paper(PredClass::Incorrect)).c_str(),
                pct(t.overall_pct_paper(PredClass::Unseen)).c_str(), recall.c_str(), r.recalled, r.eligible,
                lead.c_str());
  log << buf;
  if (r.eligible == 0)
    log << "[batch] warning: no tracked person ever reacted to a hidden entity in these seeds: hidden "
           "recall, "
           "lead time and the never-seen metrics are undefined, and the scene cannot show what the method "
           "adds (eval/README.md section 4)\n";
  log << "[batch] result_hash " << a.result_hash << "\n";
}

}  // namespace

struct OutputWriter::Impl {
  fs::path dir;
  EvalDef def;
  Aggregate agg;
  Sha256 sha;
  sim::AtomicFile pred, scatter;
  std::vector<std::string> labels;
  Impl(const fs::path& d, const EvalDef& e)
      : dir(d), def(e), pred((d / "predictions.csv").string()), scatter((d / "scatter.csv").string()) {}
};

OutputWriter::OutputWriter(const std::string& dir, const EvalDef& def)
    : impl_(std::make_unique<Impl>(fs::path(dir), def)) {
  impl_->pred.stream()
      << "seed,time,x,y,distance,band,class,error,cost,timestamp,kind,source_track,sampling,pred_id,"
         "fused_count,entity,class_location\n";
  impl_->scatter.stream() << "error,cost,class\n";
  for (int b = 0; b <= band_count(def); ++b) impl_->labels.push_back(band_label(b, def));
}

OutputWriter::~OutputWriter() = default;

void OutputWriter::add(const SeedResult& r, const std::string& seed_text) {
  Impl& m = *impl_;
  m.sha.update(seed_text);
  m.agg.add_seed(r, m.def);
  std::string rows, srows;
  for (const auto& x : r.records) {
    rows +=
        fmt_csv("%" PRIu64 ",%.9g,%.9g,%.9g,%.9g,%s,%s,%.9g,%.9g,%.9g,%s,%d,%s,%" PRIu64 ",%d,%s,%s\n",
                r.seed, x.time, x.x, x.y, x.distance, m.labels[static_cast<std::size_t>(x.band)].c_str(),
                kClassNames[static_cast<std::size_t>(x.cls)].data(), x.error, x.cost, x.timestamp,
                x.kind == predictor::EstimateKind::Front ? "front" : "side", x.source_track,
                kSamplingNames[static_cast<std::size_t>(x.sampling)].data(), x.pred_id, x.fused_count,
                entity_label(x.entity).c_str(), kClassNames[static_cast<std::size_t>(x.cls_location)].data());
    if (x.sampling == Sampling::First && x.band < band_count(m.def))
      srows +=
          fmt_csv("%.9g,%.9g,%s\n", x.error, x.cost, kClassNames[static_cast<std::size_t>(x.cls)].data());
  }
  m.pred.stream() << rows;
  m.scatter.stream() << srows;
}

Aggregate OutputWriter::finish(const RunInfo& info) {
  Impl& m = *impl_;
  Aggregate& agg = m.agg;
  agg.result_hash = m.sha.hex_digest();
  m.pred.commit();
  m.scatter.commit();
  std::string bins = "sampling,class,cost_min,cost_max,count,mean_error_m\n";
  for (int s = 0; s < 2; ++s)
    for (int c = 0; c < kClassCount; ++c)
      for (int b = 0; b < kCostBins; ++b) {
        const auto n = agg.bin_count[s][c][b];
        bins += fmt_csv("%s,%s,%.1f,%.1f,%" PRId64 ",", kSamplingNames[s].data(), kClassNames[c].data(),
                        b * 0.1, (b + 1) * 0.1, n);
        if (n > 0) bins += fmt_csv("%.6f", agg.bin_error[s][c][b] / static_cast<double>(n));
        bins += "\n";
      }
  sim::write_file_atomic((m.dir / "cost_bins.csv").string(), bins);
  sim::write_file_atomic((m.dir / "table.md").string(), table_markdown(agg, info));
  sim::write_file_atomic((m.dir / "ablations.md").string(), ablations_markdown(agg, info));
  sim::write_file_atomic((m.dir / "summary.json").string(), summary_json(agg, info));
  return agg;
}

std::string config_hash(const std::string& scenario_bytes, const std::vector<Variant>& variants,
                        const EvalDef& def) {
  std::string key = "crowdsight-eval " + std::to_string(kSeedFormatVersion) + "\n";
  key += "scenario " + hex64(fnv1a64(scenario_bytes)) + "\n";
  key += "variants " + variants_string(variants) + "\n";
  key += "eval " + eval_string(def) + "\n";
  return hex64(fnv1a64(key));
}

BatchReport run_batch(const BatchOptions& o, std::ostream& log) {
  const auto t0 = Clock::now();
  // Command-line values: the "file" is the option, there is no key (not "--seeds: seeds: ...").
  if (o.seeds < 1) throw input_error("--seeds", "", "must be >= 1, got " + std::to_string(o.seeds));
  if (o.shard_n < 1 || o.shard_k < 0 || o.shard_k >= o.shard_n)
    throw input_error(
        "--shard", "",
        "must be k/N with 0 <= k < N, got " + std::to_string(o.shard_k) + "/" + std::to_string(o.shard_n));
  if (o.jobs < 0)
    throw input_error("--jobs", "", "must be >= 0 (0 = all cores), got " + std::to_string(o.jobs));
  const Experiment experiment = load_experiment(o.scenario_path, o.overrides);
  const sim::Scenario& scenario = experiment.scenario;
  // --set values change the episodes like an edit of the file would: hashed with its bytes (none: the
  // file's bytes alone, so results without overrides keep their hashes).
  const std::string bytes =
      read_text(o.scenario_path) +
      (o.overrides.empty() ? std::string() : "\n# --set\n" + sim::overrides_text(o.overrides));
  const auto variants = make_variants(experiment.predictor, o.ablations, experiment.costmap);
  if (const auto w = sim::identical_seeds_warning(scenario); !w.empty())
    log << "[batch] warning: " << o.scenario_path << ": " << w << "\n";
  const EvalDef& def = experiment.eval;  // the scenario's eval: section (defaults otherwise)
  const std::string cfg = config_hash(bytes, variants, def);
  const fs::path dir = o.out_dir.empty() ? fs::path("out") / scenario.name : fs::path(o.out_dir);

  Manifest man;
  man.config_hash = cfg;
  man.scenario_path = o.scenario_path;
  man.scenario_name = scenario.name;
  man.scenario_hash = hex64(fnv1a64(bytes));
  man.variants = variants_string(variants);
  man.eval = eval_string(def);
  man.first_seed = o.first_seed;
  man.seeds = o.seeds;
  man.shard_k = o.shard_k;
  man.shard_n = o.shard_n;
  man.navigation = scenario.robot.has_goal;  // the closed-loop benchmark (issue 12, eval/README.md)
  for (const auto& ov : o.overrides) man.set.push_back(ov.key + "=" + ov.value);
  if (fs::exists(dir / "manifest.json")) {
    Manifest old;
    try {
      old = read_manifest(dir);
    } catch (const sim::InputError& e) {
      auto diags = e.diagnostics();
      for (auto& d : diags) d.message += "; use another --out or delete the directory";
      throw sim::InputError(std::move(diags));
    }
    if (old.config_hash != cfg) {
      std::string what;
      if (old.format != man.format)
        what += " format version " + std::to_string(old.format) + " -> " + std::to_string(man.format) + ";";
      if (old.scenario_hash != man.scenario_hash) {
        const auto joined = [](const std::vector<std::string>& v) {
          std::string t;
          for (const auto& x : v) t += (t.empty() ? "" : " ") + x;
          return t.empty() ? std::string("none") : t;
        };
        if (old.set != man.set)
          what += " --set values (" + joined(old.set) + " -> " + joined(man.set) + ");";
        else if (old.scenario_path != o.scenario_path)
          what += " scenario file (" + old.scenario_path + " -> " + o.scenario_path + ", different content);";
        else
          what += " the content of " + o.scenario_path + " (hash " + old.scenario_hash + " -> " +
                  man.scenario_hash + "; any edit counts, even a comment);";
      }
      if (old.variants != man.variants)
        what += " variants (" + old.variants + " -> " + man.variants + ", --ablations/--no-ablations);";
      if (old.eval != man.eval) what += " evaluation settings (" + old.eval + " -> " + man.eval + ");";
      throw input_error((dir / "manifest.json").string(), "config_hash",
                        "this directory holds results of a different configuration:" + what +
                            " refusing to mix them; use another --out or delete the directory");
    }
  }
  fs::create_directories(dir / "seeds");
  sim::write_file_atomic((dir / "manifest.json").string(), manifest_json(man));
  remove_stale_temporaries(dir / "seeds");

  const auto seeds = shard_seeds(o.first_seed, o.seeds, o.shard_k, o.shard_n);
  if (seeds.empty())  // more shards than seeds (a cluster array sized for another run): not an error
    log << "[batch] warning: shard " << o.shard_k << "/" << o.shard_n << " of " << o.seeds
        << " seed(s) holds no seed: nothing is simulated, and merge takes this directory as empty\n";
  std::vector<std::uint64_t> todo;
  for (const auto s : seeds) {
    const auto p = seed_file(dir, s);
    if (fs::exists(p) && parse_seed(read_text(p), cfg, s, def)) continue;
    todo.push_back(s);
  }
  BatchReport rep;
  rep.out_dir = dir.string();
  rep.seeds_reused = static_cast<std::int64_t>(seeds.size() - todo.size());
  rep.seeds_run = static_cast<std::int64_t>(todo.size());
  if (rep.seeds_reused > 0)
    log << "[batch] " << dir.string() << ": " << rep.seeds_reused << " seed(s) already done, " << todo.size()
        << " to run\n";

  const int jobs = o.jobs > 0 ? o.jobs : tbb::info::default_concurrency();
  Progress progress(log, static_cast<std::int64_t>(todo.size()), o.progress);
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, todo.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const SeedResult res = evaluate_seed(scenario, todo[i], variants, def);
            sim::write_file_atomic(seed_file(dir, todo[i]).string(), serialize_seed(res, cfg, def));
            progress.tick();
          }
        },
        tbb::simple_partitioner());
  });

  RunInfo info;
  info.scenario_path = o.scenario_path;
  info.scenario_name = scenario.name;
  info.config_hash = cfg;
  info.first_seed = o.first_seed;
  info.seeds = o.seeds;
  info.shard_k = o.shard_k;
  info.shard_n = o.shard_n;
  info.eval = def;
  info.jobs = jobs;
  info.command_line = o.command_line;
  info.set = man.set;
  info.seeds_run = rep.seeds_run;
  info.seeds_reused = rep.seeds_reused;
  NavResults nav;
  if (man.navigation) {
    nav = write_navigation(dir, experiment, cfg, seeds, jobs, log);
    info.navigation = &nav;
  }
  info.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const Aggregate agg = write_outputs(dir, seeds, info);
  rep.result_hash = agg.result_hash;
  rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  print_headline(log, agg, def);
  char buf[200];
  std::snprintf(buf, sizeof buf, "[batch] %s (%" PRId64 " run, %" PRId64 " reused) in %.2f s wall -> %s\n",
                counted(seeds.size(), "seed", "seeds").c_str(), rep.seeds_run, rep.seeds_reused, rep.wall_s,
                dir.string().c_str());
  log << buf;
  return rep;
}

sim::Overrides batch_overrides(const std::string& dir) {
  sim::Overrides out;
  if (!fs::exists(fs::path(dir) / "manifest.json")) return out;
  for (const auto& t : read_manifest(dir).set) out.push_back(sim::parse_override(t));
  return out;
}

BatchReport merge_batches(const std::vector<std::string>& dirs, const std::string& out,
                          const std::string& command_line, std::ostream& log) {
  const auto t0 = Clock::now();
  if (dirs.empty()) throw input_error("merge", "DIR", "no input directories");
  std::vector<Manifest> mans;
  for (const auto& d : dirs) {
    const auto m = read_manifest(d);
    if (!mans.empty()) {
      const auto& a = mans.front();
      if (m.config_hash != a.config_hash)
        throw input_error((fs::path(d) / "manifest.json").string(), "config_hash",
                          "differs from " + dirs.front() + " (" + m.config_hash + " vs " + a.config_hash +
                              "): shards of different configurations cannot be merged");
      if (m.first_seed != a.first_seed || m.seeds != a.seeds)
        throw input_error((fs::path(d) / "manifest.json").string(), "seeds",
                          "seed range differs from " + dirs.front());
      if (m.navigation != a.navigation)
        throw input_error((fs::path(d) / "manifest.json").string(), "navigation",
                          std::string("shards disagree: ") + (m.navigation ? d : dirs.front()) +
                              " ran the navigation benchmark and " + (m.navigation ? dirs.front() : d) +
                              " did not (a crowdsight from before sharded navigation?); rerun that shard");
    }
    mans.push_back(m);
  }
  Manifest man = mans.front();
  man.shard_k = 0;
  man.shard_n = 1;
  const fs::path od(out);
  if (fs::exists(od / "manifest.json")) {
    const auto old = read_manifest(od);
    if (old.config_hash != man.config_hash)
      throw input_error((od / "manifest.json").string(), "config_hash",
                        "the output directory holds results of a different configuration");
  }
  const auto parsed = parse_eval_string(man.eval);  // the scenario's eval: section, as run
  if (!parsed)
    throw input_error((fs::path(dirs.front()) / "manifest.json").string(), "eval",
                      "unsupported evaluation settings " + man.eval);
  const EvalDef def = *parsed;
  // Find every seed's source before writing anything: a refused merge leaves no files behind.
  const auto seeds = shard_seeds(man.first_seed, man.seeds, 0, 1);
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (fs::equivalent(dirs[i], dirs[j], ec))
        log << "[merge] note: " << dirs[i] << " is given twice (as " << dirs[j] << "); it is read once\n";
    }
  std::vector<std::uint64_t> missing;
  std::vector<fs::path> damaged;  // seed files that exist but do not parse for this configuration
  std::int64_t in_several = 0;    // seeds found in more than one input (overlapping shards)
  std::vector<fs::path> source(seeds.size()), source_dir(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (const auto& d : dirs) {
      const auto p = seed_file(d, seeds[i]);
      if (!fs::exists(p)) continue;
      if (!source[i].empty()) {
        std::error_code ec;
        if (!fs::equivalent(source_dir[i], d, ec)) ++in_several;
        break;
      }
      if (!parse_seed(read_text(p), man.config_hash, seeds[i], def)) {
        damaged.push_back(p);
        continue;
      }
      source[i] = p;
      source_dir[i] = d;
    }
    if (source[i].empty()) missing.push_back(seeds[i]);
  }
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += " " + std::to_string(missing[i]);
    std::string why;
    for (std::size_t i = 0; i < damaged.size() && i < 5; ++i)
      why += (i ? ", " : "; damaged or of another configuration (rerun its shard to redo it): ") +
             damaged[i].string();
    if (damaged.size() > 5) why += ", ...";
    throw input_error("merge", "seeds",
                      std::to_string(missing.size()) + " seed(s) of " + std::to_string(man.first_seed) +
                          ".." + std::to_string(man.first_seed + static_cast<std::uint64_t>(man.seeds) - 1) +
                          " are in none of the inputs:" + list + (missing.size() > 10 ? " ..." : "") + why);
  }
  if (in_several > 0)
    log << "[merge] note: " << in_several
        << " seed(s) are in more than one input (overlapping shards?); each is taken from the first\n";
  NavResults nav;
  if (man.navigation) nav = gather_navigation(dirs, seeds, source_dir, man.config_hash);
  fs::create_directories(od / "seeds");
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    std::error_code ec;
    if (const auto target = seed_file(od, seeds[i]); !fs::equivalent(source[i], target, ec))
      sim::write_file_atomic(target.string(), read_text(source[i]));
    if (!man.navigation) continue;
    const auto from = nav_file(source_dir[i], seeds[i]), to = nav_file(od, seeds[i]);
    if (!fs::equivalent(from, to, ec)) sim::write_file_atomic(to.string(), read_text(from));
  }
  if (man.navigation) {
    write_navigation_outputs(od, nav, man.scenario_name);
    log << "[merge] navigation: " << seeds.size() << " seeds x " << kNavVariantCount
        << " variants from seeds/nav_<n>.txt -> navigation.md\n";
  }
  sim::write_file_atomic((od / "manifest.json").string(), manifest_json(man));
  RunInfo info;
  info.scenario_path = man.scenario_path;
  info.scenario_name = man.scenario_name;
  info.config_hash = man.config_hash;
  info.first_seed = man.first_seed;
  info.seeds = man.seeds;
  info.eval = def;
  info.command_line = command_line;
  info.set = man.set;
  info.seeds_reused = static_cast<std::int64_t>(seeds.size());
  if (man.navigation) info.navigation = &nav;
  info.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  BatchReport rep;
  rep.out_dir = out;
  rep.seeds_reused = info.seeds_reused;
  const Aggregate agg = write_outputs(od, seeds, info);
  rep.result_hash = agg.result_hash;
  rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  print_headline(log, agg, def);
  char buf[200];
  std::snprintf(buf, sizeof buf, "[merge] %zu seeds from %s in %.2f s wall -> %s\n", seeds.size(),
                counted(dirs.size(), "directory", "directories").c_str(), rep.wall_s, out.c_str());
  log << buf;
  return rep;
}

}  // namespace crowdsight::eval

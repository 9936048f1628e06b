// Batch evaluation: every predictor variant on the same simulated frames, one seed at a time,
// per-seed result files, resumable runs, shards and their merge. See eval/README.md sections 1, 7, 8.
#pragma once

#include <crowdsight/eval/metrics.hpp>
#include <crowdsight/eval/reaction_oracle.hpp>
#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/sim/scenario.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace crowdsight::eval {

/// Version of the per-seed file format and of the protocol; part of the config hash. 5: Self includes a
/// supporter out of view and a person is not recalled by their own marks (eval/README.md sections 3, 4),
/// so a rerun does not reuse seeds scored by the older rule. 6: a hidden person's cells and matched-recall
/// peak are scored without that person's own evidence (section 10).
inline constexpr int kSeedFormatVersion = 6;

/// One predictor configuration evaluated in the batch (or the LiDAR-only baseline).
struct Variant {
  std::string name;
  bool lidar_only = false;
  /// Not a predictor of its own: the first variant (`full`) beside the `lidar_only` baseline of the same
  /// frame (union of their predictions, per-cell max of their occupancy scores; eval/README.md 1, 10).
  /// It must come after both in the variant list.
  bool combined = false;
  predictor::PredictorDef def;
  /// How the occupancy costmap draws this variant's predictions (predictor/costmap.hpp): footprint, error
  /// sigma, support confidence, unconfirmed obstacles. The window and resolution are the evaluator's.
  predictor::CostmapDef costmap;
  /// Not a predictor: the ceiling of people-as-sensors from the simulator's reaction labels (ReactionOracle,
  /// eval/README.md 10), its window = def.window_s. Remember: revealed static obstacles stay revealed;
  /// Window: they, like people, only while a reaction to them is < window_s old.
  ReactionOracle::Memory reaction_oracle = ReactionOracle::Memory::None;
  /// `combined` only: how the two scores of a cell make one (a, b: the first variant's and lidar_only's, the
  /// same size; out resized to it). nullptr: combine_scores, the per-cell max the protocol defines.
  /// crowdsight-diag-combine passes a pairing code instead.
  using Combine = void (*)(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b,
                           std::vector<std::uint8_t>& out);
  Combine combine = nullptr;
};

/// The evaluator's occupancy `window` (origin, size, resolution, fill) drawn in a variant's `style` (its
/// footprint, error sigma, cutoff, lethal value, confidence, unconfirmed obstacles, spread).
predictor::CostmapDef styled_window(const predictor::CostmapDef& window, const predictor::CostmapDef& style);

/// full, paper (PredictorDef::paper(), no costmap footprint), [no_clearing, no_fusion, no_decay, front_only,
/// side_only,] lidar_only, combined, reaction_oracle, reaction_oracle_window.
/// `costmap` (the scenario's `costmap:` section) is how every variant but `paper` is drawn; `paper` is drawn
/// as before v2 (point Gaussian of the filter covariance, full cost, confirmed only).
std::vector<Variant> make_variants(const predictor::PredictorDef& base, bool ablations,
                                   const predictor::CostmapDef& costmap = {});

/// One scored prediction of the first variant (a predictions.csv row).
struct Record {
  Sampling sampling = Sampling::First;
  double time = 0, x = 0, y = 0, distance = 0;
  int band = 0;
  PredClass cls = PredClass::Incorrect;           ///< strict reading
  PredClass cls_location = PredClass::Incorrect;  ///< location reading
  double error = 0, cost = 0, timestamp = 0;
  predictor::EstimateKind kind = predictor::EstimateKind::Front;
  int source_track = -1;
  std::uint64_t pred_id = 0;
  int fused_count = 0;
  EntityRef entity;
};

struct SeedResult {
  std::uint64_t seed = 0;
  std::int64_t frames = 0;
  std::vector<std::string> variants;
  std::vector<VariantStats> stats;  ///< per variant
  std::vector<Record> records;      ///< of variants[0], in frame order
};

/// Scores the frames of one episode for every variant. add_frame() runs the variants' predictors;
/// score() takes predictions made elsewhere (tests, scripted episodes).
class SeedEvaluator {
 public:
  SeedEvaluator(const sim::Scenario& scenario, std::span<const sim::Obstacle> obstacles,
                std::vector<Variant> variants, const EvalDef& def, std::uint64_t seed);
  ~SeedEvaluator();
  void add_frame(const sim::Frame& frame);
  /// `drawn`: what the occupancy costmap rasterises (the predictor's candidates(); predictor::rasterize
  /// skips the unconfirmed ones unless the variant's CostmapDef::include_unconfirmed); nullptr = the scored
  /// predictions.
  void score(std::size_t variant, const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
             const std::vector<predictor::Prediction>* drawn = nullptr);
  SeedResult finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Simulate seed `seed` of `scenario` once and evaluate every variant on its frames.
SeedResult evaluate_seed(const sim::Scenario& scenario, std::uint64_t seed,
                         const std::vector<Variant>& variants, const EvalDef& def);

/// The seed file's text (deterministic bytes; ends with a checksum line).
std::string serialize_seed(const SeedResult& r, const std::string& config_hash, const EvalDef& def);
/// Parse a seed file; nullopt if it is truncated, corrupt, of another format/config or another seed.
std::optional<SeedResult> parse_seed(const std::string& text, const std::string& config_hash,
                                     std::uint64_t seed, const EvalDef& def);

struct RunInfo;
struct Aggregate;

/// The aggregate outputs of a batch directory — predictions.csv, scatter.csv, cost_bins.csv, table.md,
/// ablations.md, summary.json (eval/README.md section 7) — written seed by seed. The one writer of
/// batch, merge and replay. result_hash = SHA-256 of the seed texts in the order added.
class OutputWriter {
 public:
  OutputWriter(const std::string& dir, const EvalDef& def);
  ~OutputWriter();
  /// `seed_text` is serialize_seed(r, ...): what the result hash covers.
  void add(const SeedResult& r, const std::string& seed_text);
  /// Write everything atomically; returns the aggregate (with result_hash).
  Aggregate finish(const RunInfo& info);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct BatchOptions {
  std::string scenario_path;
  sim::Overrides overrides;  ///< `--set` values applied to the scenario file (part of the config hash)
  std::uint64_t first_seed = 0;
  std::int64_t seeds = 80;
  int jobs = 0;     ///< 0 = all cores
  int shard_k = 0;  ///< this shard, 0 <= k < n
  int shard_n = 1;
  bool ablations = true;
  std::string out_dir;  ///< "" = out/<scenario name>
  std::string command_line;
  bool progress = true;
};

struct BatchReport {
  std::int64_t seeds_run = 0, seeds_reused = 0;
  double wall_s = 0.0;
  std::string out_dir, result_hash;
};

/// Hash of everything that determines a seed file's content except the seed (README section 8).
std::string config_hash(const std::string& scenario_bytes, const std::vector<Variant>& variants,
                        const EvalDef& def);

/// Run (or resume) a batch and write every output. Throws sim::InputError for bad input,
/// including a changed configuration on an existing --out.
BatchReport run_batch(const BatchOptions& options, std::ostream& log);

/// Combine shard directories into `out` exactly as one run would have written it.
BatchReport merge_batches(const std::vector<std::string>& dirs, const std::string& out,
                          const std::string& command_line, std::ostream& log);

/// The `--set` overrides a batch directory was run with (its manifest.json's "set"; none when the
/// directory has no manifest or ran without them), so later readers simulate the same scenario.
/// Throws sim::InputError for a corrupt manifest.
sim::Overrides batch_overrides(const std::string& dir);

/// Seeds [first, first+count) that belong to shard k of n.
std::vector<std::uint64_t> shard_seeds(std::uint64_t first, std::int64_t count, int k, int n);

}  // namespace crowdsight::eval

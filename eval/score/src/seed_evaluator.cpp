// Per-seed evaluation: all variants on the same frames, and the seed file format.
#include <crowdsight/eval/baseline.hpp>
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/hashing.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace crowdsight::eval {

predictor::CostmapDef styled_window(const predictor::CostmapDef& window, const predictor::CostmapDef& style) {
  predictor::CostmapDef w = window;
  w.footprint_radius_m = style.footprint_radius_m;
  w.error_sigma_m = style.error_sigma_m;
  w.cutoff_sigma = style.cutoff_sigma;
  w.lethal_value = style.lethal_value;
  w.support_confidence = style.support_confidence;
  w.single_support_wrong = style.single_support_wrong;
  w.include_unconfirmed = style.include_unconfirmed;
  w.draw_spread = style.draw_spread;
  return w;
}

std::vector<Variant> make_variants(const predictor::PredictorDef& base, bool ablations,
                                   const predictor::CostmapDef& costmap) {
  std::vector<Variant> v;
  v.push_back({"full", false, false, base, costmap});
  // The paper's pipeline as reproduced before v2 (issue 11), costmap without the entity footprint or the
  // error sigma (the pre-v2 point Gaussian of the filter covariance).
  {
    Variant paper{"paper", false, false, predictor::PredictorDef::paper(), costmap};
    paper.costmap.footprint_radius_m = 0.0;
    paper.costmap.error_sigma_m = 0.0;
    paper.costmap.support_confidence = false;
    paper.costmap.include_unconfirmed = false;
    paper.costmap.draw_spread = false;
    v.push_back(std::move(paper));
  }
  if (ablations) {
    auto add = [&](const char* name, auto&& change) {
      Variant x{name, false, false, base, costmap};
      change(x.def);
      v.push_back(std::move(x));
    };
    add("no_clearing", [](predictor::PredictorDef& d) { d.enable_clearing = false; });
    add("no_fusion", [](predictor::PredictorDef& d) { d.enable_fusion = false; });
    add("no_decay", [](predictor::PredictorDef& d) { d.enable_decay = false; });
    add("front_only", [](predictor::PredictorDef& d) { d.enable_side = false; });
    add("side_only", [](predictor::PredictorDef& d) { d.enable_front = false; });
  }
  v.push_back({"lidar_only", true, false, base, costmap});
  v.push_back({"combined", false, true, base, costmap});
  // The ceiling of people-as-sensors (eval/README.md 10), with and without a memory of static obstacles.
  v.push_back({"reaction_oracle", false, false, base, costmap, ReactionOracle::Memory::Remember});
  v.push_back({"reaction_oracle_window", false, false, base, costmap, ReactionOracle::Memory::Window});
  return v;
}

namespace {
/// Seed files must parse back: non-finite values (a broken prediction) are stored as +-1e300.
double finite(double v) {
  return std::isfinite(v) ? v : (v < 0 ? -1e300 : 1e300);
}
}  // namespace

struct SeedEvaluator::Impl {
  EvalDef def;
  std::vector<sim::Obstacle> obstacles;
  std::vector<Variant> variants;
  std::vector<predictor::Predictor> predictors;  // one per non-baseline variant (empty slot for baseline)
  std::vector<std::unique_ptr<LidarMemoryBaseline>> baselines;
  std::vector<std::unique_ptr<ReactionOracle>> oracles;  // one per reaction_oracle variant (else empty)
  std::vector<HiddenRecallTracker> recall;
  std::vector<std::unordered_set<std::uint64_t>> seen_ids;
  HiddenGrid grid;
  std::int64_t grid_frame = -1;  ///< frame index the grid was built for
  double grid_time = -1.0;
  std::vector<std::uint8_t> scores;
  predictor::Costmap costmap;
  // `combined` (eval/README.md 1, 10): this frame's scores of the first variant and of lidar_only, and
  // the union of their predictions.
  std::vector<std::uint8_t> first_scores, lidar_scores, combined_scores;
  double first_time = -1.0, lidar_time = -1.0;
  std::vector<predictor::Prediction> first_preds, combined_preds;
  // Own evidence (eval/README.md 10): this frame's own-excluded scores of the variant being scored, of the
  // first variant and of lidar_only (for `combined`), and the scores with them applied.
  std::vector<PersonScores> own, first_own, lidar_own;
  std::vector<std::uint8_t> fair;
  SeedResult result;
  explicit Impl(const EvalDef& d) : def(d), grid(d) {}
};

SeedEvaluator::SeedEvaluator(const sim::Scenario& scenario, std::span<const sim::Obstacle> obstacles,
                             std::vector<Variant> variants, const EvalDef& def, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(def)) {
  auto& m = *impl_;
  m.obstacles.assign(obstacles.begin(), obstacles.end());
  m.variants = std::move(variants);
  m.result.seed = seed;
  for (const auto& v : m.variants) {
    m.predictors.emplace_back(v.def);
    m.baselines.push_back(
        v.lidar_only ? std::make_unique<LidarMemoryBaseline>(scenario.bounds, scenario.lidar.range_max)
                     : nullptr);
    m.oracles.push_back(
        v.reaction_oracle != ReactionOracle::Memory::None
            ? std::make_unique<ReactionOracle>(
                  m.obstacles, def,
                  ReactionOracle::Def{.window_s = v.def.window_s, .memory = v.reaction_oracle})
            : nullptr);
    m.recall.emplace_back(m.obstacles, def);
    m.seen_ids.emplace_back();
    m.result.variants.push_back(v.name);
    m.result.stats.emplace_back(band_count(def));
  }
}

SeedEvaluator::~SeedEvaluator() = default;

void SeedEvaluator::add_frame(const sim::Frame& frame) {
  auto& m = *impl_;
  ++m.result.frames;
  for (std::size_t v = 0; v < m.variants.size(); ++v) {
    if (m.variants[v].combined) {
      score(v, frame, m.combined_preds);
    } else if (m.oracles[v]) {
      score(v, frame, m.oracles[v]->update(frame));
    } else if (m.baselines[v]) {
      const auto& preds = m.baselines[v]->update(frame.time, frame.robot, frame.lidar.scan, frame.lidar.hits);
      score(v, frame, preds);
      // The memory's cell ids and the predictor's obstacle ids are separate counters: keep them apart.
      m.combined_preds = m.first_preds;
      for (const auto& p : preds) {
        m.combined_preds.push_back(p);
        m.combined_preds.back().id |= std::uint64_t{1} << 63;
      }
    } else {
      const auto& preds = m.predictors[v].update(frame.time, frame.robot, frame.tracks, frame.lidar.scan);
      if (v == 0) m.first_preds.assign(preds.begin(), preds.end());
      score(v, frame, preds, &m.predictors[v].candidates());  // rasterize decides what of it is drawn
    }
  }
}

void SeedEvaluator::score(std::size_t v, const sim::Frame& frame,
                          std::span<const predictor::Prediction> preds,
                          const std::vector<predictor::Prediction>* drawn) {
  auto& m = *impl_;
  auto& stats = m.result.stats[v];
  if (m.grid_frame != frame.index || m.grid_time != frame.time) {
    m.grid.build(frame, m.obstacles);
    m.grid_frame = frame.index;
    m.grid_time = frame.time;
  }
  for (const auto& p : preds) {
    const Score s = score_prediction(frame, m.obstacles, p, m.def);
    const bool first = m.seen_ids[v].insert(p.id).second;
    for (auto r : {Reading::Strict, Reading::Location}) {
      auto& t = r == Reading::Strict ? stats.table : stats.table_location;
      t[static_cast<int>(Sampling::Frame)].add(s, r);
      if (first) t[static_cast<int>(Sampling::First)].add(s, r);
    }
    if (v != 0) continue;
    Record r;
    r.time = frame.time;
    r.x = finite(p.mean.x());
    r.y = finite(p.mean.y());
    r.distance = finite(s.distance);
    r.band = s.band;
    r.cls = s.cls;
    r.cls_location = s.cls_location;
    r.error = finite(s.error);
    r.cost = finite(p.cost);
    r.timestamp = finite(p.timestamp);
    r.kind = p.kind;
    r.source_track = p.supporting_tracks.empty() ? -1 : p.supporting_tracks.front();
    r.pred_id = p.id;
    r.fused_count = p.fused_count;
    r.entity = s.entity;
    if (first) {
      r.sampling = Sampling::First;
      m.result.records.push_back(r);
    }
    r.sampling = Sampling::Frame;
    m.result.records.push_back(r);
  }
  // Occupancy of the hidden space (README section 10): the variant's score of every window cell.
  std::span<const std::uint8_t> sc;
  if (m.variants[v].combined) {
    if (m.first_time != frame.time || m.lidar_time != frame.time)
      throw std::logic_error("combined variant scored before the first variant and lidar_only of this frame");
    const Variant::Combine combine = m.variants[v].combine ? m.variants[v].combine : &combine_scores;
    combine(m.first_scores, m.lidar_scores, m.combined_scores);
    sc = m.combined_scores;
  } else if (m.oracles[v]) {
    m.oracles[v]->scores(m.grid.window(), frame, m.scores);
    sc = m.scores;
  } else if (m.baselines[v]) {
    m.baselines[v]->scores(m.grid.window(), frame.time, m.scores, -1, true);  // past returns only (10)
    sc = m.scores;
  } else {
    const predictor::CostmapDef window = styled_window(m.grid.window(), m.variants[v].costmap);
    // The costmap draws every fused obstacle the predictor holds (unconfirmed ones at their confidence,
    // CostmapDef::include_unconfirmed); the predictions scored above are the confirmed ones only.
    predictor::rasterize_into(drawn ? std::span<const predictor::Prediction>(*drawn) : preds, window,
                              m.costmap);
    sc = m.costmap.cells;
  }
  if (v == 0) {
    m.first_scores.assign(sc.begin(), sc.end());
    m.first_time = frame.time;
  } else if (m.baselines[v]) {
    m.lidar_scores.assign(sc.begin(), sc.end());
    m.lidar_time = frame.time;
  }
  // Own evidence (section 10): every hidden person near the window gets the variant's scores without the
  // obstacles their swerve supports / the memory cells their returns last hit, when that changes anything.
  const auto people =
      hidden_people(frame, m.def.max_range + m.def.person_radius + m.def.correct_radius);  // beyond: no cells
  m.own.clear();
  if (m.variants[v].combined) {
    const Variant::Combine combine = m.variants[v].combine ? m.variants[v].combine : &combine_scores;
    for (const int id : people) {
      const PersonScores* a = find_person(m.first_own, id);
      const PersonScores* b = find_person(m.lidar_own, id);
      if (!a && !b) continue;
      PersonScores e{.person = id, .scores = {}};
      combine(a ? std::span<const std::uint8_t>(a->scores) : m.first_scores,
              b ? std::span<const std::uint8_t>(b->scores) : m.lidar_scores, e.scores);
      m.own.push_back(std::move(e));
    }
  } else if (m.baselines[v]) {
    for (const int id : people) {
      PersonScores e{.person = id, .scores = {}};
      m.baselines[v]->scores(m.grid.window(), frame.time, e.scores, id, true);
      if (!std::equal(e.scores.begin(), e.scores.end(), sc.begin(), sc.end())) m.own.push_back(std::move(e));
    }
  } else if (!m.oracles[v]) {  // the oracles reveal a person only from another person's swerve
    own_excluded_costmaps(drawn ? std::span<const predictor::Prediction>(*drawn) : preds,
                          styled_window(m.grid.window(), m.variants[v].costmap), people, m.own);
  }
  if (v == 0)
    m.first_own = m.own;
  else if (m.baselines[v])
    m.lidar_own = m.own;
  m.grid.exclude_own(sc, frame, m.own, m.fair);
  m.grid.accumulate(m.fair, stats.occupancy);
  m.recall[v].observe(frame, preds, &m.grid, sc, m.own);
}

SeedResult SeedEvaluator::finish() {
  auto& m = *impl_;
  for (std::size_t v = 0; v < m.variants.size(); ++v) {
    m.recall[v].finish();
    m.result.stats[v].recall = m.recall[v].stats();
  }
  return std::move(m.result);
}

SeedResult evaluate_seed(const sim::Scenario& scenario, std::uint64_t seed,
                         const std::vector<Variant>& variants, const EvalDef& def) {
  sim::Episode episode(scenario, seed);
  SeedEvaluator ev(scenario, episode.world().obstacles(), variants, def, seed);
  sim::Frame frame;
  while (episode.next(frame)) ev.add_frame(frame);
  return ev.finish();
}

// ---- seed file -----------------------------------------------------------------------------

namespace {

void appendf(std::string& s, const char* fmt, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n > 0) s.append(buf, static_cast<std::size_t>(std::min(n, static_cast<int>(sizeof buf) - 1)));
}

std::string entity_str(EntityRef e) {
  if (e.kind == EntityKind::Obstacle) return "o" + std::to_string(e.id);
  if (e.kind == EntityKind::Person) return "p" + std::to_string(e.id);
  return "-";
}

std::optional<EntityRef> parse_entity(const std::string& s) {
  if (s == "-") return EntityRef{};
  if (s.size() < 2 || (s[0] != 'o' && s[0] != 'p')) return std::nullopt;
  try {
    return EntityRef{s[0] == 'o' ? EntityKind::Obstacle : EntityKind::Person, std::stoi(s.substr(1))};
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

std::string serialize_seed(const SeedResult& r, const std::string& cfg, const EvalDef& def) {
  std::string s;
  appendf(s, "crowdsight-seed %d\nconfig %s\nseed %" PRIu64 "\nframes %" PRId64 "\nvariants %zu\n",
          kSeedFormatVersion, cfg.c_str(), r.seed, r.frames, r.variants.size());
  const int nb = band_count(def);
  for (std::size_t v = 0; v < r.variants.size(); ++v) {
    const auto& st = r.stats[v];
    appendf(s, "variant %s\n", r.variants[v].c_str());
    for (int rd = 0; rd < 2; ++rd)
      for (int m = 0; m < 2; ++m) {
        const auto& t = st.tables(static_cast<Reading>(rd), static_cast<Sampling>(m));
        for (int b = 0; b <= nb; ++b) {
          const auto& c = t.counts[static_cast<std::size_t>(b)];
          appendf(s, "t %d %d %d", rd, m, b);
          for (auto x : c) appendf(s, " %" PRId64, x);
          s += '\n';
        }
        appendf(s, "e %d %d", rd, m);
        for (double x : t.error_sum) appendf(s, " %.17g", x);
        s += '\n';
      }
    appendf(s, "r %" PRId64 " %" PRId64 " %" PRId64 " %" PRId64 " %" PRId64 " %zu\n", st.recall.eligible,
            st.recall.recalled, st.recall.censored, st.recall.eligible_obstacles,
            st.recall.recalled_obstacles, st.recall.lead_times.size());
    for (double l : st.recall.lead_times) appendf(s, "l %.9g\n", l);
    appendf(s, "i %zu\n", st.recall.intervals.size());
    for (const auto& h : st.recall.intervals)
      appendf(s, "iv %d %d %.9g %.9g %.9g %d\n", h.obstacle ? 1 : 0, h.sighted ? 1 : 0, h.start, h.end,
              h.t_first, static_cast<int>(h.peak));
    // Occupancy counts, one dense row of kScoreLevels numbers per (band, truth).
    appendf(s, "o %d\n", st.occupancy.bands());
    for (int b = 0; b < st.occupancy.bands(); ++b)
      for (int t = 0; t < kTruthCount; ++t) {
        appendf(s, "oc %d %d", b, t);
        for (auto x : st.occupancy.n[static_cast<std::size_t>(b)][t]) appendf(s, " %" PRId64, x);
        s += '\n';
      }
  }
  appendf(s, "records %zu\n", r.records.size());
  for (const auto& x : r.records)
    appendf(s, "%d %.9g %.9g %.9g %.9g %d %d %d %.9g %.9g %.9g %d %d %" PRIu64 " %d %s\n",
            static_cast<int>(x.sampling), x.time, x.x, x.y, x.distance, x.band, static_cast<int>(x.cls),
            static_cast<int>(x.cls_location), x.error, x.cost, x.timestamp, static_cast<int>(x.kind),
            x.source_track, x.pred_id, x.fused_count, entity_str(x.entity).c_str());
  append_checksum_line(s);
  return s;
}

std::optional<SeedResult> parse_seed(const std::string& text, const std::string& cfg, std::uint64_t seed,
                                     const EvalDef& def) {
  // Checksum first: the last line is "end <fnv1a64 of everything before it>".
  const auto body = checksummed_body(text);
  if (!body) return std::nullopt;
  std::istringstream in{std::string(*body)};
  std::string word;
  int version = 0;
  std::string file_cfg;
  SeedResult r;
  std::size_t nv = 0;
  if (!(in >> word >> version) || word != "crowdsight-seed" || version != kSeedFormatVersion)
    return std::nullopt;
  if (!(in >> word >> file_cfg) || word != "config" || file_cfg != cfg) return std::nullopt;
  if (!(in >> word >> r.seed) || word != "seed" || r.seed != seed) return std::nullopt;
  if (!(in >> word >> r.frames) || word != "frames") return std::nullopt;
  if (!(in >> word >> nv) || word != "variants" || nv > 64) return std::nullopt;
  const int nb = band_count(def);
  for (std::size_t v = 0; v < nv; ++v) {
    std::string name;
    if (!(in >> word >> name) || word != "variant") return std::nullopt;
    VariantStats st(nb);
    for (int rd = 0; rd < 2; ++rd)
      for (int m = 0; m < 2; ++m) {
        auto& t = (rd == 0 ? st.table : st.table_location)[static_cast<std::size_t>(m)];
        for (int b = 0; b <= nb; ++b) {
          int r0 = 0, mm = 0, bb = 0;
          if (!(in >> word >> r0 >> mm >> bb) || word != "t" || r0 != rd || mm != m || bb != b)
            return std::nullopt;
          for (auto& x : t.counts[static_cast<std::size_t>(b)])
            if (!(in >> x)) return std::nullopt;
        }
        int r0 = 0, mm = 0;
        if (!(in >> word >> r0 >> mm) || word != "e" || r0 != rd || mm != m) return std::nullopt;
        for (auto& x : t.error_sum)
          if (!(in >> x)) return std::nullopt;
      }
    std::size_t nl = 0;
    if (!(in >> word >> st.recall.eligible >> st.recall.recalled >> st.recall.censored >>
          st.recall.eligible_obstacles >> st.recall.recalled_obstacles >> nl) ||
        word != "r" || nl > 10'000'000)
      return std::nullopt;
    st.recall.lead_times.resize(nl);
    for (auto& l : st.recall.lead_times)
      if (!(in >> word >> l) || word != "l") return std::nullopt;
    std::size_t ni = 0;
    if (!(in >> word >> ni) || word != "i" || ni > 10'000'000) return std::nullopt;
    st.recall.intervals.resize(ni);
    for (auto& h : st.recall.intervals) {
      int ob = 0, si = 0, pk = 0;
      if (!(in >> word >> ob >> si >> h.start >> h.end >> h.t_first >> pk) || word != "iv" || pk < 0 ||
          pk >= kScoreLevels)
        return std::nullopt;
      h.obstacle = ob != 0;
      h.sighted = si != 0;
      h.peak = static_cast<std::uint8_t>(pk);
    }
    int ob = 0;
    if (!(in >> word >> ob) || word != "o" || ob != nb) return std::nullopt;
    for (int b = 0; b < nb; ++b)
      for (int t = 0; t < kTruthCount; ++t) {
        int bb = 0, tt = 0;
        if (!(in >> word >> bb >> tt) || word != "oc" || bb != b || tt != t) return std::nullopt;
        for (auto& x : st.occupancy.n[static_cast<std::size_t>(b)][t])
          if (!(in >> x) || x < 0) return std::nullopt;
      }
    r.variants.push_back(name);
    r.stats.push_back(std::move(st));
  }
  std::size_t nr = 0;
  if (!(in >> word >> nr) || word != "records" || nr > 100'000'000) return std::nullopt;
  r.records.resize(nr);
  for (auto& x : r.records) {
    int sampling = 0, cls = 0, cls_loc = 0, kind = 0;
    std::string ent;
    if (!(in >> sampling >> x.time >> x.x >> x.y >> x.distance >> x.band >> cls >> cls_loc >> x.error >>
          x.cost >> x.timestamp >> kind >> x.source_track >> x.pred_id >> x.fused_count >> ent))
      return std::nullopt;
    if (sampling < 0 || sampling > 1 || cls < 0 || cls >= kClassCount || cls_loc < 0 ||
        cls_loc >= kClassCount || x.band < 0 || x.band > nb)
      return std::nullopt;
    x.sampling = static_cast<Sampling>(sampling);
    x.cls = static_cast<PredClass>(cls);
    x.cls_location = static_cast<PredClass>(cls_loc);
    x.kind = static_cast<predictor::EstimateKind>(kind);
    const auto e = parse_entity(ent);
    if (!e) return std::nullopt;
    x.entity = *e;
  }
  if (in >> word) return std::nullopt;  // trailing garbage
  return r;
}

}  // namespace crowdsight::eval

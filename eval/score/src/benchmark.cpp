#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/benchmark.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crowdsight::eval {

SeedCompact SeedCompact::of(const SeedResult& r) {
  SeedCompact c;
  c.frames = r.frames;
  for (const auto& st : r.stats) {
    Variant v;
    for (int rd = 0; rd < 2; ++rd)
      for (int m = 0; m < 2; ++m)
        for (int k = 0; k < kClassCount; ++k)
          v.classes[rd][m][k] = st.tables(static_cast<Reading>(rd), static_cast<Sampling>(m))
                                    .in_range_class(static_cast<PredClass>(k));
    for (const auto& band : st.occupancy.n)
      for (int t = 0; t < kTruthCount; ++t)
        for (int s = 0; s < kScoreLevels; ++s) v.occupancy[t][s] += band[t][s];
    v.eligible = st.recall.eligible;
    v.recalled = st.recall.recalled;
    v.eligible_obstacles = st.recall.eligible_obstacles;
    v.recalled_obstacles = st.recall.recalled_obstacles;
    for (const auto& h : st.recall.intervals) {
      v.peaks.push_back(h.peak);
      v.peak_obstacle.push_back(h.obstacle ? 1 : 0);
    }
    c.variants.push_back(std::move(v));
  }
  return c;
}

std::optional<double> paper_pct(const std::array<std::int64_t, kClassCount>& classes, PredClass c) {
  const std::int64_t n = std::accumulate(classes.begin(), classes.end(), std::int64_t{0}) -
                         classes[static_cast<std::size_t>(PredClass::Self)];
  if (n <= 0 || c == PredClass::Self) return std::nullopt;
  return 100.0 * static_cast<double>(classes[static_cast<std::size_t>(c)]) / static_cast<double>(n);
}

Quantiles Quantiles::of(const std::vector<double>& v) {
  Quantiles q;
  q.count = static_cast<std::int64_t>(v.size());
  q.p10 = quantile(v, 0.1);
  q.p25 = quantile(v, 0.25);
  q.median = quantile(v, 0.5);
  q.p75 = quantile(v, 0.75);
  q.p90 = quantile(v, 0.9);
  if (!v.empty()) q.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return q;
}

const VariantOccupancy* Benchmark::find(const std::string& name) const {
  for (const auto& o : occupancy)
    if (o.variant == name) return &o;
  return nullptr;
}

namespace {

OccupancyCounts pool(const std::vector<SeedCompact>& seeds, std::size_t v, std::span<const int> w) {
  OccupancyCounts c(1);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (w[i] == 0 || v >= seeds[i].variants.size()) continue;
    const auto& o = seeds[i].variants[v].occupancy;
    for (int t = 0; t < kTruthCount; ++t)
      for (int s = 0; s < kScoreLevels; ++s) c.n[0][t][s] += w[i] * o[t][s];
  }
  return c;
}

std::int64_t pooled_frames(const std::vector<SeedCompact>& seeds, std::span<const int> w) {
  std::int64_t f = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) f += w[i] * seeds[i].frames;
  return f;
}

}  // namespace

Benchmark compute_benchmark(const std::vector<std::string>& variants, const std::vector<VariantStats>& merged,
                            const std::vector<SeedCompact>& per_seed, std::int64_t frames, const EvalDef& def,
                            const BootstrapDef& boot) {
  Benchmark b;
  if (merged.empty()) return b;
  const double cell = def.cell;
  const auto lidar_it = std::find(variants.begin(), variants.end(), "lidar_only");
  const std::size_t lidar = static_cast<std::size_t>(lidar_it - variants.begin());
  b.budget_m2 = false_alarm_area(merged[0].occupancy, kOccupancyThreshold, cell, frames);
  auto fill = [&](VariantOccupancy& o, const OccupancyCounts& c, bool prior) {
    auto m = [&](OccupancySplit s, int band) {
      return prior ? prior_metrics(c, s, band, cell, frames) : occupancy_metrics(c, s, band, cell, frames);
    };
    o.all = m(OccupancySplit::All, -1);
    o.statics = m(OccupancySplit::Static, -1);
    o.people = m(OccupancySplit::People, -1);
    for (int band = 0; band < c.bands(); ++band) o.bands.push_back(m(OccupancySplit::All, band));
  };
  for (std::size_t v = 0; v < variants.size(); ++v) {
    VariantOccupancy o;
    o.variant = variants[v];
    fill(o, merged[v].occupancy, false);
    const MatchedPoint point = matched_point(merged[v].occupancy, b.budget_m2, cell, frames);
    o.matched_threshold = point.threshold;
    o.matched_mix = point.mix;
    std::vector<std::uint8_t> peaks;
    std::vector<char> obst;
    for (const auto& h : merged[v].recall.intervals) {
      peaks.push_back(h.peak);
      obst.push_back(h.obstacle ? 1 : 0);
    }
    o.recall_matched = matched_recall(peaks, {}, point);
    o.recall_matched_obstacles = matched_recall(peaks, obst, point);
    b.occupancy.push_back(std::move(o));
  }
  {
    VariantOccupancy o;
    o.variant = "prior";
    fill(o, merged[0].occupancy, true);
    // The prior's constant score s_p has two operating points: nothing (FA 0) and every evaluated cell
    // (FA_all). ROC interpolation between them (README 11) marks everything with probability
    // min(1, B / FA_all), which recalls every eligible interval (each has evaluated cells near its entity).
    const auto& n = merged[0].occupancy;
    double pos = 0, neg = 0;
    for (const auto& row : n.n)
      for (int s = 0; s < kScoreLevels; ++s) {
        neg += static_cast<double>(row[0][s]);
        pos += static_cast<double>(row[1][s] + row[2][s]);
      }
    const bool scores = pos + neg > 0 && std::lround(254.0 * pos / (pos + neg)) >= 1;
    const double fa_all = frames > 0 ? neg * cell * cell / static_cast<double>(frames) : 0.0;
    const double mix = scores && fa_all > 0 ? std::min(1.0, b.budget_m2 / fa_all) : 0.0;
    o.matched_threshold = kScoreLevels;
    o.matched_mix = mix;
    if (merged[0].recall.eligible > 0) o.recall_matched = mix;
    if (merged[0].recall.eligible_obstacles > 0) o.recall_matched_obstacles = mix;
    b.occupancy.push_back(std::move(o));
  }

  // Lead time (section 12): interval durations, and how much earlier than the LiDAR's memory.
  std::vector<double> durations;
  for (const auto& h : merged[0].recall.intervals)
    if (h.sighted) durations.push_back(h.end - h.start);
  b.interval_s = Quantiles::of(durations);
  if (lidar < variants.size()) {
    const auto& base = merged[lidar].recall.intervals;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const auto& iv = merged[v].recall.intervals;
      if (iv.size() != base.size()) continue;
      std::vector<double> all, obst;
      std::int64_t open = 0;
      for (std::size_t i = 0; i < iv.size(); ++i) {
        if (iv[i].t_first < 0) continue;
        const double tb = base[i].t_first >= 0 ? base[i].t_first : base[i].end;
        open += base[i].t_first < 0 && !iv[i].sighted ? 1 : 0;
        all.push_back(tb - iv[i].t_first);
        if (iv[i].obstacle) obst.push_back(tb - iv[i].t_first);
      }
      b.lead_vs_lidar_only[variants[v]] = Quantiles::of(all);
      b.lead_vs_lidar_only_obstacles[variants[v]] = Quantiles::of(obst);
      b.lead_vs_lidar_only_open[variants[v]] = open;
    }
  }

  // Bootstrap (section 13): every metric from the same resampled seed sets.
  const auto& S = per_seed;
  auto classes = [&](std::size_t v, Reading r, Sampling m, std::span<const int> w) {
    std::array<std::int64_t, kClassCount> c{};
    for (std::size_t i = 0; i < S.size(); ++i)
      for (int k = 0; k < kClassCount; ++k)
        c[k] += w[i] * S[i].variants[v].classes[static_cast<int>(r)][static_cast<int>(m)][k];
    return c;
  };
  auto ratio = [&](std::size_t v, bool obstacles, std::span<const int> w) -> std::optional<double> {
    double n = 0, k = 0;
    for (std::size_t i = 0; i < S.size(); ++i) {
      const auto& x = S[i].variants[v];
      n += w[i] * static_cast<double>(obstacles ? x.eligible_obstacles : x.eligible);
      k += w[i] * static_cast<double>(obstacles ? x.recalled_obstacles : x.recalled);
    }
    if (n <= 0) return std::nullopt;
    return k / n;
  };
  auto matched = [&](std::size_t v, const MatchedPoint& pt, bool obstacles,
                     std::span<const int> w) -> std::optional<double> {
    double n = 0, hit = 0;
    for (std::size_t i = 0; i < S.size(); ++i) {
      const auto& x = S[i].variants[v];
      for (std::size_t j = 0; j < x.peaks.size(); ++j) {
        if (obstacles && !x.peak_obstacle[j]) continue;
        n += w[i];
        if (x.peaks[j] >= pt.threshold)
          hit += w[i];
        else if (x.peaks[j] == pt.threshold - 1)
          hit += w[i] * pt.mix;
      }
    }
    if (n <= 0) return std::nullopt;
    return hit / n;
  };
  const Reading H = kHeadlineReading;
  std::vector<std::string> names{"incorrect_pct",        "unseen_pct",    "per_frame_incorrect_pct",
                                 "per_frame_unseen_pct", "hidden_recall", "hidden_recall_obstacles"};
  for (const auto& v : variants) {
    names.push_back("ap_" + v);
    names.push_back("hidden_recall_matched_" + v);
    names.push_back("hidden_recall_matched_obstacles_" + v);
    if (&v != &variants.front()) names.push_back("per_frame_incorrect_pct_" + v);
  }
  const auto cis = bootstrap_cis(
      S.size(), names.size(),
      [&](std::span<const int> w) {
        std::vector<std::optional<double>> out;
        const auto first = classes(0, H, Sampling::First, w), frame = classes(0, H, Sampling::Frame, w);
        out.push_back(paper_pct(first, PredClass::Incorrect));
        out.push_back(paper_pct(first, PredClass::Unseen));
        out.push_back(paper_pct(frame, PredClass::Incorrect));
        out.push_back(paper_pct(frame, PredClass::Unseen));
        out.push_back(ratio(0, false, w));
        out.push_back(ratio(0, true, w));
        const auto f = pooled_frames(S, w);
        const auto full = pool(S, 0, w);
        const double budget = false_alarm_area(full, kOccupancyThreshold, cell, f);
        for (std::size_t v = 0; v < variants.size(); ++v) {
          const auto c = v == 0 ? full : pool(S, v, w);
          out.push_back(occupancy_metrics(c, OccupancySplit::All, -1, cell, f).ap);
          const MatchedPoint t = matched_point(c, budget, cell, f);
          out.push_back(matched(v, t, false, w));
          out.push_back(matched(v, t, true, w));
          if (v > 0) out.push_back(paper_pct(classes(v, H, Sampling::Frame, w), PredClass::Incorrect));
        }
        return out;
      },
      boot);
  for (std::size_t k = 0; k < names.size(); ++k) b.ci95.emplace_back(names[k], cis[k]);
  return b;
}

}  // namespace crowdsight::eval

#include <crowdsight/predictor/cost.hpp>
#include <crowdsight/predictor/kalman_fusion.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nanoflann.hpp>

namespace crowdsight::predictor {

double timestamp_scale(double dt, double c1, double c2) {
  return c1 - std::exp(-c2 * dt * dt);
}

FusionState measurement_of(const Estimate& e) {
  FusionState z;
  z << e.timestamp, e.cov(0, 0), e.cov(0, 1), e.cov(1, 0), e.cov(1, 1), e.mean.x(), e.mean.y();
  return z;
}

FusionCov measurement_noise(const Estimate& e, double now, const PredictorDef& def) {
  const double scale = timestamp_scale(e.timestamp - now, def.c1, def.c2);
  FusionCov r = FusionCov::Zero();
  r(0, 0) = def.measurement_time_var_s2;
  for (int i = 1; i <= 4; ++i) r(i, i) = def.measurement_shape_var;
  r.block<2, 2>(5, 5) = e.cov;
  return scale * r;
}

Eigen::Matrix2d position_noise(const Estimate& e, double now, const PredictorDef& def) {
  return timestamp_scale(e.timestamp - now, def.c1, def.c2) * e.cov;
}

double mahalanobis2(const Eigen::Vector2d& d, const Eigen::Matrix2d& s) {
  const Eigen::LLT<Eigen::Matrix2d> llt(s);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return d.dot(llt.solve(d));
}

FusionCov process_noise(const FusionState& x, double now, double frame_dt, const PredictorDef& def) {
  const double scale = timestamp_scale(std::max(x(0) - now, 0.0), def.c1, def.c2);
  // A frame gap counts for at most an hour: a jump to t = 1e308 (or a difference of two huge times) must
  // not overflow the covariance to inf/NaN (found by tests/fuzz/fuzz_predictor_update).
  constexpr double kMaxGrowthDt = 3600.0;  // s
  return (def.process_noise * std::min(frame_dt, kMaxGrowthDt) * scale) * FusionCov::Identity();
}

bool kalman_correct(FusionState& x, FusionCov& p, const FusionState& z, const FusionCov& r) {
  const FusionCov s = p + r;
  const Eigen::LLT<FusionCov> llt(s);
  if (llt.info() != Eigen::Success) return false;
  const FusionCov k = llt.solve(p).transpose();  // K = P S^-1 (P, S symmetric)
  const FusionState xn = x + k * (z - x);
  const FusionCov ik = FusionCov::Identity() - k;
  FusionCov pn = ik * p * ik.transpose() + k * r * k.transpose();  // Joseph form
  pn = (0.5 * (pn + pn.transpose())).eval();                       // eval: pn.transpose() aliases pn
  if (!xn.allFinite() || !pn.allFinite()) return false;
  x = xn;
  p = pn;
  return true;
}

// --- KD-tree ----------------------------------------------------------------------------------------
namespace {
struct Cloud {
  std::span<const Eigen::Vector2d> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<Eigen::Index>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, int>;
}  // namespace

struct PointIndex::Impl {
  Cloud cloud;
  std::unique_ptr<Tree> tree;
  mutable std::vector<std::pair<int, double>> hits;
};

PointIndex::PointIndex() : impl_(new Impl) {}
PointIndex::~PointIndex() {
  delete impl_;
}

void PointIndex::build(std::span<const Eigen::Vector2d> points) {
  impl_->cloud.pts = points;
  impl_->tree.reset();
  if (points.empty()) return;
  impl_->tree = std::make_unique<Tree>(2, impl_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();
}

int PointIndex::nearest_within(const Eigen::Vector2d& q, double radius) const {
  if (!impl_->tree) return -1;
  int idx = -1;
  double d2 = 0.0;
  nanoflann::KNNResultSet<double, int> rs(1);
  rs.init(&idx, &d2);
  impl_->tree->findNeighbors(rs, q.data(), nanoflann::SearchParams());
  if (rs.size() == 0 || d2 > radius * radius) return -1;
  return idx;
}

void PointIndex::within(const Eigen::Vector2d& q, double radius, std::vector<int>& out) const {
  out.clear();
  if (!impl_->tree) return;
  nanoflann::SearchParams params;
  params.sorted = true;
  // nanoflann 1.4: the radius argument is the SQUARED distance for the L2 metrics.
  impl_->tree->radiusSearch(q.data(), radius * radius, impl_->hits, params);
  for (const auto& h : impl_->hits) out.push_back(h.first);
}

// --- Fusion -----------------------------------------------------------------------------------------
void Fusion::clear() {
  predictions_.clear();
  states_.clear();
  covs_.clear();
  fresh_.clear();
  counted_.clear();
  moments_.clear();
  next_id_ = 1;
}

void Fusion::predict(double now, double frame_dt, const PredictorDef& def) {
  fresh_time_ = def.fresh_occupancy_time;
  if (frame_dt <= 0.0) return;
  // Only the covariance grows: mean, shape and witness spread stay as the last sync() left them.
  for (std::size_t i = 0; i < states_.size(); ++i) {
    covs_[i] += process_noise(states_[i], now, frame_dt, def);
    sync_time_and_cov(i);
  }
}

void Fusion::sync_time_and_cov(std::size_t i) {
  Prediction& p = predictions_[i];
  p.timestamp = fresh_time_ ? fresh_[i] : states_[i](0);
  p.cov = covs_[i].block<2, 2>(5, 5);
}

void Fusion::sync(std::size_t i) {
  sync_time_and_cov(i);
  Prediction& p = predictions_[i];
  const FusionState& x = states_[i];
  p.mean = x.segment<2>(5);
  Eigen::Matrix2d sh;
  sh << x(1), 0.5 * (x(2) + x(3)), 0.5 * (x(2) + x(3)), x(4);
  p.shape = sh;
  // Witness spread about the current mean: (1/n) sum (d_k - c)(d_k - c)^T, d_k = z_k - anchor, c = mean -
  // anchor, n = fused_count (estimates whose correction was accepted).
  const Moments& m = moments_[i];
  const double n = static_cast<double>(std::max(p.fused_count, 1));
  const Eigen::Vector2d c = p.mean - m.anchor, mean = m.sum / n;
  Eigen::Matrix2d sp = m.sum2 / n - mean * c.transpose() - c * mean.transpose() + c * c.transpose();
  sp = (0.5 * (sp + sp.transpose())).eval();
  p.spread = sp.allFinite() ? sp : Eigen::Matrix2d::Zero();
}

bool corroborated(const Prediction& p, const PredictorDef& def) {
  // Off, or without fusion (every estimate is its own prediction: nothing can corroborate it).
  if (!def.enable_fusion || (def.confirm_min_people <= 0 && def.confirm_min_frames <= 0)) return true;
  return (def.confirm_min_people > 0 &&
          p.supporting_tracks.size() >= static_cast<std::size_t>(def.confirm_min_people)) ||
         (def.confirm_min_frames > 0 && p.support_frames >= def.confirm_min_frames);
}

void Fusion::create(const Estimate& e, double now, const PredictorDef& def) {
  Prediction p;
  p.id = next_id_++;
  p.kind = e.kind;
  p.supporting_tracks = {e.source_track};
  p.fused_count = 1;
  p.first_seen = now;
  p.last_support = now;
  p.support_frames = 1;
  p.confirmed = corroborated(p, def);
  predictions_.push_back(std::move(p));
  states_.push_back(measurement_of(e));
  covs_.push_back(measurement_noise(e, now, def));
  fresh_.push_back(e.timestamp);
  counted_.push_back(now);
  moments_.push_back({e.mean, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero()});
  sync(predictions_.size() - 1);
}

void Fusion::fuse_into(std::size_t i, const Estimate& e, double now, const PredictorDef& def) {
  if (!kalman_correct(states_[i], covs_[i], measurement_of(e), measurement_noise(e, now, def))) return;
  Prediction& p = predictions_[i];
  auto it = std::lower_bound(p.supporting_tracks.begin(), p.supporting_tracks.end(), e.source_track);
  if (it == p.supporting_tracks.end() || *it != e.source_track)
    p.supporting_tracks.insert(it, e.source_track);
  ++p.fused_count;
  moments_[i].add(e.mean);
  // The freshest witnesses' occupancy time: reset by the first estimate of a new support frame, then the
  // earliest of that frame's estimates.
  fresh_[i] = now != p.last_support ? e.timestamp : std::min(fresh_[i], e.timestamp);
  // Support frames are counted one reference step apart, so "two frames" means the same span of a reaction
  // (0.1 s by default) from a 10 or a 20 Hz tracker.
  if (now != p.last_support && at_least_one_step(now - counted_[i], def.reference_step_s)) {
    ++p.support_frames;
    counted_[i] = now;
  }
  p.last_support = now;
  p.confirmed = p.confirmed || corroborated(p, def);
  sync(i);
}

void Fusion::correct(std::span<const Estimate> kept, double now, const PredictorDef& def) {
  fresh_time_ = def.fresh_occupancy_time;
  if (!def.enable_fusion) {
    for (const Estimate& e : kept) create(e, now, def);
    return;
  }
  if (kept.empty()) return;
  // 1. Gate against the existing obstacles (means at the start of the frame). Only an obstacle within the
  //    gate of the estimates' bounding box can be gated, so the index holds those alone: a long-held memory
  //    (retain_until_cleared) does not rebuild a tree of every obstacle every frame.
  Eigen::Vector2d lo = kept.front().mean, hi = lo;
  for (const Estimate& e : kept) {
    lo = lo.cwiseMin(e.mean);
    hi = hi.cwiseMax(e.mean);
  }
  lo.array() -= def.gate_radius_m;
  hi.array() += def.gate_radius_m;
  points_.clear();
  gated_.clear();
  for (std::size_t i = 0; i < predictions_.size(); ++i) {
    const Eigen::Vector2d& m = predictions_[i].mean;
    if (!(m.x() >= lo.x() && m.x() <= hi.x() && m.y() >= lo.y() && m.y() <= hi.y())) continue;
    points_.push_back(m);
    gated_.push_back(i);
  }
  index_.build(points_);
  // The statistical gate reads each candidate's position covariance at the start of the frame too, so the
  // assignment does not depend on the order of the estimates.
  const double chi2 = -2.0 * std::log1p(-def.gate_probability);  // 2-dof chi-square quantile
  gated_cov_.clear();
  if (def.gate_mahalanobis)
    for (std::size_t i : gated_) gated_cov_.push_back(covs_[i].block<2, 2>(5, 5));
  unmatched_.clear();
  for (const Estimate& e : kept) {
    int j = -1;
    if (!def.gate_mahalanobis) {
      j = index_.nearest_within(e.mean, def.gate_radius_m);
    } else {
      const Eigen::Matrix2d r = position_noise(e, now, def);
      index_.within(e.mean, def.gate_radius_m, scratch_);
      double best = 0.0;
      for (int k : scratch_) {  // sorted by distance: of equal d^2 the nearer mean wins
        const double d2 = mahalanobis2(e.mean - points_[static_cast<std::size_t>(k)],
                                       gated_cov_[static_cast<std::size_t>(k)] + r);
        if (d2 <= chi2 && (j < 0 || d2 < best)) {
          best = d2;
          j = k;
        }
      }
    }
    if (j >= 0)
      fuse_into(gated_[static_cast<std::size_t>(j)], e, now, def);
    else
      unmatched_.push_back(&e);
  }
  // 2. Cluster the unmatched estimates: each not-yet-used one seeds a new obstacle and absorbs the unused
  //    estimates within the gate of it.
  if (unmatched_.empty()) return;
  points_.clear();
  for (const Estimate* e : unmatched_) points_.push_back(e->mean);
  index_.build(points_);
  std::vector<char> used(unmatched_.size(), 0);
  for (std::size_t i = 0; i < unmatched_.size(); ++i) {
    if (used[i]) continue;
    used[i] = 1;
    create(*unmatched_[i], now, def);
    const std::size_t o = predictions_.size() - 1;
    index_.within(unmatched_[i]->mean, def.gate_radius_m, scratch_);
    const Eigen::Matrix2d ri =
        def.gate_mahalanobis ? position_noise(*unmatched_[i], now, def) : Eigen::Matrix2d::Zero();
    for (int k : scratch_) {
      const Estimate& ek = *unmatched_[static_cast<std::size_t>(k)];
      if (used[static_cast<std::size_t>(k)]) continue;
      if (def.gate_mahalanobis &&
          !(mahalanobis2(ek.mean - unmatched_[i]->mean, ri + position_noise(ek, now, def)) <= chi2))
        continue;
      used[static_cast<std::size_t>(k)] = 1;
      fuse_into(o, ek, now, def);
    }
  }
  index_.build({});  // the index must not outlive points_' contents
}

void Fusion::add_alone(std::span<const Estimate> alone, double now, const PredictorDef& def) {
  fresh_time_ = def.fresh_occupancy_time;
  for (const Estimate& e : alone) create(e, now, def);
}

void Fusion::erase_if_flagged(const std::vector<char>& drop) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < predictions_.size(); ++r) {
    if (drop[r]) continue;
    if (w != r) {
      predictions_[w] = std::move(predictions_[r]);
      states_[w] = states_[r];
      covs_[w] = covs_[r];
      fresh_[w] = fresh_[r];
      counted_[w] = counted_[r];
      moments_[w] = moments_[r];
    }
    ++w;
  }
  predictions_.resize(w);
  states_.resize(w);
  covs_.resize(w);
  fresh_.resize(w);
  counted_.resize(w);
  moments_.resize(w);
}

std::size_t Fusion::decay(double now, const PredictorDef& def) {
  fresh_time_ = def.fresh_occupancy_time;
  std::vector<char> drop(predictions_.size(), 0);
  bool any = false;
  // v2: a front obstacle only one person supports lives window_s after its last support (PredictorDef).
  const bool single_window = def.enable_decay && def.single_support_window_retention;
  for (std::size_t i = 0; i < predictions_.size(); ++i)
    if (is_expired(predictions_[i], now, def) ||
        (single_window && predictions_[i].supporting_tracks.size() < 2 &&
         predictions_[i].kind == EstimateKind::Front &&
         longer_than(now - predictions_[i].last_support, std::min(def.window_s, def.retention_s),
                     def.clock_tolerance_s))) {
      drop[i] = 1;
      any = true;
    }
  const auto cap = static_cast<std::size_t>(std::max(def.max_predictions, 0));
  std::size_t alive = static_cast<std::size_t>(std::count(drop.begin(), drop.end(), 0));
  if (alive > cap) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < predictions_.size(); ++i)
      if (!drop[i]) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return predictions_[a].last_support < predictions_[b].last_support;
    });
    for (std::size_t k = 0; k < alive - cap; ++k) drop[order[k]] = 1;
    any = true;
  }
  if (any) erase_if_flagged(drop);
  for (Prediction& p : predictions_) p.cost = occupancy_cost(p.timestamp, now, def);
  return any ? static_cast<std::size_t>(std::count(drop.begin(), drop.end(), 1)) : 0;
}

}  // namespace crowdsight::predictor

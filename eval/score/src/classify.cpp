#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/shadow.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace crowdsight::eval {

int band_count(const EvalDef& def) {
  // ceil(range / width): the last band is narrower when the width does not divide the range.
  return std::max(1, static_cast<int>(std::ceil(def.max_range / def.band_width - 1e-9)));
}

int band_of(double distance, const EvalDef& def) {
  const int n = band_count(def);
  if (!(distance <= def.max_range)) return n;  // beyond (or NaN)
  const int k = static_cast<int>(std::floor(distance / def.band_width));
  return std::clamp(k, 0, n - 1);
}

namespace {
/// A band edge with one decimal, or as many more (up to 6) as it needs: 0.5 -> "0.5", 0.25 -> "0.25".
std::string edge_text(double x) {
  char buf[40];
  for (int decimals = 1;; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    if (decimals == 6 || std::fabs(std::strtod(buf, nullptr) - x) <= 1e-9) return buf;
  }
}
}  // namespace

std::string band_label(int band, const EvalDef& def) {
  if (band >= band_count(def)) return ">" + edge_text(def.max_range);
  return edge_text(band * def.band_width) + "-" +
         edge_text(std::min((band + 1) * def.band_width, def.max_range));
}

Score score_prediction(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles,
                       const predictor::Prediction& prediction, const EvalDef& def) {
  Score s;
  const Vec2 robot{frame.robot.x, frame.robot.y};
  s.distance = (prediction.mean - robot).norm();
  s.band = band_of(s.distance, def);
  const NearestEntity n = nearest_entity(frame, obstacles, prediction.mean, def);
  s.entity = n.entity;
  s.error = n.distance;
  s.shadow = point_hidden(frame.robot, frame.lidar.scan, prediction.mean);
  const bool hidden = n.entity.kind != EntityKind::None && entity_hidden(frame, n.entity);
  const auto& st = prediction.supporting_tracks;
  // Visible or hidden: a prediction on the person whose swerve produced it is not cross-agent.
  const bool own =
      n.entity.kind == EntityKind::Person && std::find(st.begin(), st.end(), n.entity.id) != st.end();
  const PredClass by_kind = n.entity.kind == EntityKind::Person ? PredClass::Agent : PredClass::Obstacle;
  if (n.entity.kind == EntityKind::None || !(n.distance <= def.correct_radius)) {
    s.cls = s.cls_location = PredClass::Incorrect;
  } else if (own) {
    s.cls = s.cls_location = PredClass::Self;
  } else {
    s.cls = hidden ? PredClass::Unseen : by_kind;
    s.cls_location = s.shadow ? PredClass::Unseen : by_kind;
  }
  if (n.entity.kind == EntityKind::None) s.error = 1e300;
  return s;
}

}  // namespace crowdsight::eval

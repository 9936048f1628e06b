// Choosing robot poses for a recording (eval/README.md "Choosing poses").
#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/eval/replay.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crowdsight::eval {

namespace {

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

PoseChoice choose_poses(const sim::Scenario& s, const PoseChoiceDef& def) {
  PoseChoice out;
  const double range = s.lidar.range_max;
  double person_radius = 0.2;
  struct Sample {
    Vec2 p;
    double obstacle = 1e300;  // m, to the nearest mapped obstacle's surface
    int nearest = -1;         // that obstacle
  };
  std::vector<std::vector<Sample>> tracks;
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& tr : s.recorded) {
    std::vector<Sample> t;
    for (const auto& x : tr.samples)
      if (x.t >= 0.0 && x.t <= s.duration) t.push_back({x.position});
    if (t.empty()) continue;
    person_radius = tr.radius;
    for (auto& x : t) {
      lo = lo.cwiseMin(x.p), hi = hi.cwiseMax(x.p);
      for (std::size_t i = 0; i < s.obstacles.size(); ++i)
        if (const double d = distance_to_obstacle(s.obstacles[i], x.p); d < x.obstacle)
          x.obstacle = d, x.nearest = static_cast<int>(i);
    }
    tracks.push_back(std::move(t));
  }
  out.map = !s.obstacles.empty();
  out.required_clearance = s.robot.radius + person_radius + def.margin;
  out.near_obstacle = def.near_obstacle;
  if (tracks.empty()) return out;
  lo -= Vec2(1.0, 1.0), hi += Vec2(1.0, 1.0);  // the walkable area: where people walked, + 1 m
  std::vector<PoseCandidate> cands;
  const int nx = static_cast<int>(std::floor((hi.x() - lo.x()) / def.grid)) + 1;
  const int ny = static_cast<int>(std::floor((hi.y() - lo.y()) / def.grid)) + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = lo + def.grid * Vec2(i, j);
      if (c.x() < s.bounds.min.x() || c.y() < s.bounds.min.y() || c.x() > s.bounds.max.x() ||
          c.y() > s.bounds.max.y())
        continue;
      ++out.candidates;
      PoseCandidate pc;
      pc.obstacle_clearance = 1e300;
      std::vector<double> to_obstacle(s.obstacles.size());
      for (std::size_t q = 0; q < s.obstacles.size(); ++q) {
        to_obstacle[q] = distance_to_obstacle(s.obstacles[q], c);
        pc.obstacle_clearance = std::min(pc.obstacle_clearance, to_obstacle[q]);
      }
      if (pc.obstacle_clearance <= s.robot.radius + def.margin) {
        ++out.in_obstacle;
        continue;
      }
      pc.people_clearance = 1e300;
      Vec2 sum = Vec2::Zero();
      int counted = 0;
      for (const auto& t : tracks) {
        bool in_range = false, near = false;
        for (std::size_t k = 0; k < t.size(); ++k) {
          const double d = (t[k].p - c).norm();
          pc.people_clearance =
              std::min(pc.people_clearance, k ? segment_distance(t[k - 1].p, t[k].p, c) : d);
          if (d > range) continue;
          in_range = true;
          ++pc.samples_in_range;
          if (t[k].obstacle <= def.near_obstacle &&
              to_obstacle[static_cast<std::size_t>(t[k].nearest)] <= range) {
            near = true;
            sum += t[k].p;
            ++counted;
          }
        }
        pc.people_in_range += in_range;
        pc.near_obstacles += near;
      }
      if (pc.people_clearance <= out.required_clearance) {
        ++out.walked_through;
        continue;
      }
      if (counted == 0)  // no obstacle nearby: face the people in range instead
        for (const auto& t : tracks)
          for (const auto& x : t)
            if ((x.p - c).norm() <= range) sum += x.p, ++counted;
      const Vec2 dir = counted ? Vec2(sum / counted - c) : Vec2(1.0, 0.0);
      pc.pose = {c.x(), c.y(), std::atan2(dir.y(), dir.x())};
      cands.push_back(pc);
    }
  std::stable_sort(cands.begin(), cands.end(), [](const PoseCandidate& a, const PoseCandidate& b) {
    if (a.near_obstacles != b.near_obstacles) return a.near_obstacles > b.near_obstacles;
    if (a.people_in_range != b.people_in_range) return a.people_in_range > b.people_in_range;
    if (a.samples_in_range != b.samples_in_range) return a.samples_in_range > b.samples_in_range;
    return a.people_clearance > b.people_clearance;
  });
  const double sep = def.separation > 0 ? def.separation : range;
  out.requested = def.count;
  out.separation = sep;
  for (const auto& c : cands) {
    if (static_cast<int>(out.chosen.size()) >= def.count) break;
    bool far = true;
    for (const auto& o : out.chosen) far = far && std::hypot(o.pose.x - c.pose.x, o.pose.y - c.pose.y) >= sep;
    if (far) out.chosen.push_back(c);
  }
  return out;
}

std::string describe_pose_choice(const PoseChoice& ch, double range_max) {
  char buf[400];
  std::string s;
  std::snprintf(buf, sizeof buf,
                "[replay] poses chosen from %d grid points: %d rejected because someone walks within %.2f m "
                "(robot + person radius + margin), %d too near an obstacle; ranked by people within %.1f m "
                "%s, then recorded samples in range\n",
                ch.candidates, ch.walked_through, ch.required_clearance, ch.in_obstacle, range_max,
                ch.map ? "next to a mapped obstacle, then all people in range"
                       : "(no map: people can only hide people)");
  s += buf;
  for (std::size_t k = 0; k < ch.chosen.size(); ++k) {
    const auto& c = ch.chosen[k];
    std::string obs = c.obstacle_clearance < 1e299 ? "" : "no mapped obstacle";
    if (obs.empty()) {
      std::snprintf(buf, sizeof buf, "nearest obstacle %.2f m", c.obstacle_clearance);
      obs = buf;
    }
    std::string near;  // without a map nobody can be next to a mapped obstacle: not said
    if (ch.map) {
      std::snprintf(buf, sizeof buf, ", %d of them within %.1f m of a mapped obstacle", c.near_obstacles,
                    ch.near_obstacle);
      near = buf;
    }
    std::snprintf(buf, sizeof buf,
                  "[replay] pose %zu: (%.2f, %.2f, %.0f deg): %d %s within %.1f m%s; %d samples in range; "
                  "nobody closer than %.2f m; %s\n",
                  k, c.pose.x, c.pose.y, c.pose.yaw * 180.0 / 3.141592653589793, c.people_in_range,
                  c.people_in_range == 1 ? "person passes" : "people pass", range_max, near.c_str(),
                  c.samples_in_range, c.people_clearance, obs.c_str());
    s += buf;
  }
  if (!ch.chosen.empty() && static_cast<int>(ch.chosen.size()) < ch.requested) {
    std::snprintf(
        buf, sizeof buf,
        "[replay] %zu of the %d poses asked for: every other admissible grid point is within %.1f m "
        "of a chosen pose (poses are kept that far apart so that they see different people)\n",
        ch.chosen.size(), ch.requested, ch.separation);
    s += buf;
  }
  if (ch.chosen.empty()) s += "[replay] no pose satisfies the constraints: give --robot X,Y\n";
  return s;
}

PoseSurroundings pose_surroundings(const sim::Scenario& s, const ReplayPose& pose) {
  PoseSurroundings out;
  const Vec2 c(pose.x, pose.y);
  for (const auto& tr : s.recorded) {
    const sim::TrackSample* prev = nullptr;
    for (const auto& x : tr.samples) {
      if (x.t < 0.0 || x.t > s.duration) continue;
      const double d = prev ? segment_distance(prev->position, x.position, c) : (x.position - c).norm();
      if (d < out.nearest_person_m) {
        out.nearest_person_m = d, out.person_id = tr.id;
        out.person_t = prev && (prev->position - c).norm() < (x.position - c).norm() ? prev->t : x.t;
      }
      prev = &x;
    }
  }
  for (const auto& o : s.obstacles)
    out.nearest_obstacle_m = std::min(out.nearest_obstacle_m, distance_to_obstacle(o, c));
  return out;
}

}  // namespace crowdsight::eval

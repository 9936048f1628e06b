#include "orca.hpp"

#include <algorithm>
#include <cmath>

namespace crowdsight::sim::detail {

namespace {

constexpr double kEps = 1e-9;

double det(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Optimise on line i (within the disc, subject to lines[0, i)): false if infeasible.
bool solve_on_line(const std::vector<OrcaLine>& lines, std::size_t i, double radius, const Vec2& opt,
                   bool direction_opt, Vec2& result) {
  const OrcaLine& L = lines[i];
  const double dot = L.point.dot(L.direction);
  const double disc = dot * dot + radius * radius - L.point.squaredNorm();
  if (disc < 0) return false;  // the line misses the speed disc
  const double sq = std::sqrt(disc);
  double t_lo = -dot - sq, t_hi = -dot + sq;
  for (std::size_t j = 0; j < i; ++j) {
    const OrcaLine& M = lines[j];
    // q = L.point + t L.direction must satisfy det(M.direction, q - M.point) >= 0:
    //   numer + t c >= 0 with numer = det(M.dir, L.point - M.point), c = det(M.dir, L.dir).
    const double numer = det(M.direction, L.point - M.point);
    const double c = det(M.direction, L.direction);
    if (std::fabs(c) <= kEps) {
      if (numer < 0) return false;  // parallel and on the wrong side
      continue;
    }
    // Both bounds computed, one kept: a select instead of an unpredictable branch on c's sign.
    const double t = -numer / c;
    const bool lower = c > 0;
    const double lo = std::max(t_lo, t), hi = std::min(t_hi, t);
    t_lo = lower ? lo : t_lo;
    t_hi = lower ? t_hi : hi;
    if (t_lo > t_hi) return false;
  }
  double t;
  if (direction_opt)
    t = opt.dot(L.direction) > 0 ? t_hi : t_lo;
  else
    t = std::clamp(L.direction.dot(opt - L.point), t_lo, t_hi);
  result = L.point + t * L.direction;
  return true;
}

/// Incremental 2D LP over lines[begin...]: returns the index of the first line that could not be
/// satisfied (lines.size() if all were).
std::size_t solve_2d(const std::vector<OrcaLine>& lines, double radius, const Vec2& opt, bool direction_opt,
                     Vec2& result) {
  if (direction_opt)
    result = opt * radius;  // opt is a unit direction
  else if (opt.squaredNorm() > radius * radius)
    result = opt.normalized() * radius;
  else
    result = opt;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det(lines[i].direction, result - lines[i].point) >= 0) continue;
    const Vec2 keep = result;
    if (!solve_on_line(lines, i, radius, opt, direction_opt, result)) {
      result = keep;
      return i;
    }
  }
  return lines.size();
}

}  // namespace

OrcaLine orca_line(const Vec2& p, const Vec2& v_a, const Vec2& v_b, double r, double tau, double dt) {
  const Vec2 rel_v = v_a - v_b;
  const double dist2 = p.squaredNorm();
  const double r2 = r * r;
  OrcaLine line;
  Vec2 u;
  if (dist2 > r2) {
    const Vec2 w = rel_v - p / tau;  // from the cut-off disc's centre to the relative velocity
    const double w2 = w.squaredNorm();
    const double wp = w.dot(p);
    if (wp < 0 && wp * wp > r2 * w2) {
      // Nearest boundary point on the cut-off arc.
      const double wl = std::sqrt(w2);
      const Vec2 n = w / wl;
      line.direction = Vec2(n.y(), -n.x());
      u = (r / tau - wl) * n;
    } else {
      // Nearest boundary point on a leg: the tangents from the origin to D(p, r).
      const double leg = std::sqrt(dist2 - r2);
      if (det(p, w) > 0)  // left leg: p rotated counter-clockwise by asin(r/|p|)
        line.direction = Vec2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / dist2;
      else  // right leg, reversed so that the permitted side is on the left
        line.direction = -Vec2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / dist2;
      u = rel_v.dot(line.direction) * line.direction - rel_v;
    }
  } else {
    // Overlapping: leave the disc D(p/dt, r/dt) within one step.
    const Vec2 w = rel_v - p / dt;
    const double wl = w.norm();
    const Vec2 n = wl > kEps ? Vec2(w / wl) : Vec2(-p.normalized());
    line.direction = Vec2(n.y(), -n.x());
    u = (r / dt - wl) * n;
  }
  line.point = v_a + 0.5 * u;
  return line;
}

std::size_t orca_solve(const std::vector<OrcaLine>& lines, std::size_t hard, double max_speed,
                       const Vec2& preferred, Vec2& result) {
  const std::size_t fail = solve_2d(lines, max_speed, preferred, false, result);
  if (fail == lines.size()) return fail;
  // Infeasible: minimise the largest violation of the soft lines, keeping the hard ones. For each
  // violated line i (in order), maximise the progress into it subject to the hard lines and to
  // "no worse than line i" bisectors with the soft lines before it.
  double distance = 0.0;
  thread_local std::vector<OrcaLine> proj;  // scratch kept between calls: no allocation per walker
  // The hard lines lead every projected program; solve_2d() does not change them, so they are copied
  // once and each violated line only replaces the bisectors after them.
  proj.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(hard));
  for (std::size_t i = std::max(fail, hard); i < lines.size(); ++i) {
    const OrcaLine& L = lines[i];
    if (det(L.direction, L.point - result) <= distance) continue;
    proj.resize(hard);
    for (std::size_t j = hard; j < i; ++j) {
      const OrcaLine& M = lines[j];
      OrcaLine b;
      const double d = det(L.direction, M.direction);
      if (std::fabs(d) <= kEps) {
        if (L.direction.dot(M.direction) > 0) continue;  // same direction: j is implied
        b.point = 0.5 * (L.point + M.point);
      } else {
        b.point = L.point + (det(M.direction, L.point - M.point) / d) * L.direction;
      }
      b.direction = (M.direction - L.direction).normalized();
      proj.push_back(b);
    }
    const Vec2 keep = result;
    if (solve_2d(proj, max_speed, Vec2(-L.direction.y(), L.direction.x()), true, result) < proj.size())
      result = keep;  // only by rounding: the previous result is feasible for these
    distance = det(L.direction, L.point - result);
  }
  return fail;
}

Vec2 orca_step(const OrcaDef& def, const AgentInput& me, const std::vector<Neighbor>& people,
               const std::vector<ObstaclePoint>& obstacles, std::vector<OrcaLine>& lines) {
  lines.clear();
  for (const ObstaclePoint& o : obstacles) {
    const Vec2 to = o.surface - me.position;
    const double d = to.norm();
    if (d < kEps) continue;
    const Vec2 m = to / d;
    const double limit =
        d > me.radius ? (d - me.radius) / def.time_horizon_obstacle : (d - me.radius) / me.dt;
    if (limit > def.max_speed_factor * me.preferred_speed + 1e-9) continue;  // cannot bind
    OrcaLine line;
    line.direction = Vec2(-m.y(), m.x());
    line.point = limit * m;
    lines.push_back(line);
  }
  const std::size_t hard = lines.size();
  for (const Neighbor& p : people)
    lines.push_back(orca_line(p.position - me.position, me.velocity, p.velocity,
                              me.radius + p.radius + def.personal_space, def.time_horizon, me.dt));
  const Vec2 to = me.target - me.position;
  const double dist = to.norm();
  const double speed = dist > 1e-9 ? std::min(me.preferred_speed, dist / me.dt) : 0.0;
  const Vec2 preferred = dist > 1e-9 ? Vec2(to * (speed / dist)) : Vec2::Zero();
  Vec2 v = preferred;
  orca_solve(lines, hard, def.max_speed_factor * me.preferred_speed, preferred, v);
  const Vec2 dv = v - me.velocity;
  const double max_dv = def.accel_max * me.dt;
  if (dv.squaredNorm() > max_dv * max_dv) v = me.velocity + dv * (max_dv / dv.norm());
  return v;
}

}  // namespace crowdsight::sim::detail

// Episode frame renderer: a map view (left square) and a side panel (title, counts, legend, colour bar).
#include <crowdsight/eval/render_frame.hpp>
#include <crowdsight/sim/atomic_file.hpp>

#include "render_draw.hpp"

#include <Eigen/Eigenvalues>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <stdexcept>

namespace crowdsight::eval {

namespace {

using draw::Align;
using P2 = cv::Point2d;

cv::Scalar bgr(const Rgb& c) {
  return cv::Scalar(c.b, c.g, c.r);
}
const cv::Scalar kWhite(255, 255, 255);

/// World <-> map pixel transform (map-local pixels; y down).
struct View {
  double x0 = 0, y1 = 0;  // world coordinates of the map's top-left pixel
  double k = 100.0;       // px / m
  double ox = 0, oy = 0;  // offset of the map inside the canvas
  P2 px(double x, double y) const { return {(x - x0) * k, (y1 - y) * k}; }
  P2 px(const Eigen::Vector2d& p) const { return px(p.x(), p.y()); }
};

std::vector<P2> shape_points(const sim::ObstacleDef& s, const View& v) {
  std::vector<P2> pts;
  switch (s.type) {
    case sim::ShapeType::Circle:
      return draw::circle_points(v.px(s.center), s.radius * v.k, 64);
    case sim::ShapeType::Box: {
      const double c = std::cos(s.angle), sn = std::sin(s.angle);
      const double hx = s.half_extents.x(), hy = s.half_extents.y();
      const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      for (const auto& q : corners)
        pts.push_back(v.px(s.center.x() + c * q[0] - sn * q[1], s.center.y() + sn * q[0] + c * q[1]));
      return pts;
    }
    case sim::ShapeType::Polygon:
      for (const auto& q : s.vertices) pts.push_back(v.px(q));
      return pts;
  }
  return pts;
}

/// Semi-axes (m, 1 sigma) and world angle (rad) of a 2x2 covariance.
struct Axes {
  double a = 0, b = 0, angle = 0;
};
Axes cov_axes(const Eigen::Matrix2d& cov) {
  const Eigen::Matrix2d sym = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(sym);
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  return {std::sqrt(ev(1)), std::sqrt(ev(0)), std::atan2(major.y(), major.x())};
}

std::vector<P2> diamond(P2 c, double r) {
  return {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
}

/// Text with a white halo, readable over any map content.
void halo_text(cv::Mat& img, const std::string& s, P2 org, double scale, const cv::Scalar& c,
               int thickness = 1, Align align = Align::Left) {
  draw::text(img, s, org, scale, kWhite, thickness + 3, align);
  draw::text(img, s, org, scale, c, thickness, align);
}

double nice_length(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= target) return m * p;
  return 10.0 * p;
}

}  // namespace

Rgb Image::at(int x, int y) const {
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return {bgr[i + 2], bgr[i + 1], bgr[i]};
}

struct FrameRenderer::Impl {
  sim::Scenario scenario;
  std::vector<sim::Obstacle> obstacles;
  RenderDef def;
  View view;
  std::map<int, std::deque<Eigen::Vector2d>> trails;

  void set_view(const predictor::Pose2& robot, int map_w, int map_h) {
    double x0, x1, y0, y1;
    if (def.view_half_size_m > 0) {
      x0 = robot.x - def.view_half_size_m;
      x1 = robot.x + def.view_half_size_m;
      y0 = robot.y - def.view_half_size_m;
      y1 = robot.y + def.view_half_size_m;
    } else {
      const double pad = 0.25;
      x0 = scenario.bounds.min.x() - pad;
      x1 = scenario.bounds.max.x() + pad;
      y0 = scenario.bounds.min.y() - pad;
      y1 = scenario.bounds.max.y() + pad;
    }
    const double k = std::min(map_w / (x1 - x0), map_h / (y1 - y0));
    // Centre the world in the map rectangle.
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    view.k = k;
    view.x0 = cx - map_w / (2.0 * k);
    view.y1 = cy + map_h / (2.0 * k);
  }

  void remember(const sim::Frame& f) {
    for (const auto& p : f.people) {
      auto& tr = trails[p.id];
      tr.push_back(p.position);
      while (static_cast<int>(tr.size()) > std::max(1, def.trail_frames + 1)) tr.pop_front();
    }
  }
  cv::Mat render_map(const sim::Frame& f, std::span<const predictor::Prediction> preds,
                     const predictor::FrameDiagnostics* diag, const NavOverlay* nav, int map_w, int map_h);
  void draw_nav_layer(cv::Mat& m, const predictor::Costmap& layer) const;
  void draw_costmap(cv::Mat& m, std::span<const predictor::Prediction> preds) const;
  void draw_panel(cv::Mat& canvas, int x0, const sim::Frame& f, std::span<const predictor::Prediction> preds,
                  const predictor::FrameDiagnostics* diag, const NavOverlay* nav) const;
  double cost_t(double cost) const {
    const double lo = def.cost_min;
    return hi_lo(cost, lo);
  }
  static double hi_lo(double cost, double lo) { return lo >= 1.0 ? 1.0 : (cost - lo) / (1.0 - lo); }
};

/// Opacity of the costmap layer at value v in [0.02, 1]: clearly visible from low values on (0.3),
/// nearly opaque (0.85) at 1, so the layer reads over the floor and the LiDAR region.
static double costmap_alpha(double v) {
  return std::clamp(0.3 + 0.55 * v, 0.0, 0.85);
}

void FrameRenderer::Impl::draw_costmap(cv::Mat& m, std::span<const predictor::Prediction> preds) const {
  if (preds.empty()) return;
  const double res = std::max(0.01, def.costmap_resolution_m);
  const int gw = std::max(2, static_cast<int>(std::ceil(m.cols / view.k / res)));
  const int gh = std::max(2, static_cast<int>(std::ceil(m.rows / view.k / res)));
  cv::Mat grid(gh, gw, CV_32F, cv::Scalar(0));
  for (const auto& p : preds) {
    const Eigen::Matrix2d& raw = def.ellipse_from_shape ? p.shape : p.cov;
    const Eigen::Matrix2d cov = 0.5 * (raw + raw.transpose());
    if (!(cov.determinant() > 1e-12)) continue;
    const Eigen::Matrix2d inv = cov.inverse();
    const Axes ax = cov_axes(cov);
    const double reach = 3.0 * ax.a;  // 3 sigma
    const int gx0 = std::max(0, static_cast<int>((p.mean.x() - reach - view.x0) / res));
    const int gx1 = std::min(gw - 1, static_cast<int>((p.mean.x() + reach - view.x0) / res) + 1);
    const int gy0 = std::max(0, static_cast<int>((view.y1 - (p.mean.y() + reach)) / res));
    const int gy1 = std::min(gh - 1, static_cast<int>((view.y1 - (p.mean.y() - reach)) / res) + 1);
    for (int gy = gy0; gy <= gy1; ++gy) {
      float* row = grid.ptr<float>(gy);
      for (int gx = gx0; gx <= gx1; ++gx) {
        const Eigen::Vector2d d(view.x0 + (gx + 0.5) * res - p.mean.x(),
                                view.y1 - (gy + 0.5) * res - p.mean.y());
        const double val = p.cost * std::exp(-0.5 * d.dot(inv * d));
        row[gx] = std::max(row[gx], static_cast<float>(val));
      }
    }
  }
  cv::Mat up;
  cv::resize(grid, up,
             cv::Size(static_cast<int>(std::lround(gw * res * view.k)),
                      static_cast<int>(std::lround(gh * res * view.k))),
             0, 0, cv::INTER_LINEAR);
  const int w = std::min(up.cols, m.cols), h = std::min(up.rows, m.rows);
  for (int y = 0; y < h; ++y) {
    const float* u = up.ptr<float>(y);
    cv::Vec3b* px = m.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      const double v = u[x];
      if (v < 0.02) continue;
      const cv::Scalar c = draw::cost_colour(v);
      const double a = costmap_alpha(v);
      for (int ch = 0; ch < 3; ++ch)
        px[x][ch] = static_cast<std::uint8_t>(std::lround(px[x][ch] * (1.0 - a) + c[ch] * a));
    }
  }
}

/// The planner's layer: each cell with a cost blended towards the layer colour, opacity 0.55 x cost / 254.
void FrameRenderer::Impl::draw_nav_layer(cv::Mat& m, const predictor::Costmap& layer) const {
  const auto& d = layer.def;
  const cv::Scalar col = bgr(def.palette.nav_layer);
  for (int row = 0; row < d.height; ++row)
    for (int c = 0; c < d.width; ++c) {
      const std::uint8_t cost = layer.at(c, row);
      if (cost == 0 || cost == predictor::kCostUnknown) continue;
      const double x0 = d.origin_x + c * d.resolution, y0 = d.origin_y + row * d.resolution;
      const P2 a = view.px(x0, y0 + d.resolution), b = view.px(x0 + d.resolution, y0);
      cv::Rect rect(cv::Point(static_cast<int>(std::lround(a.x)), static_cast<int>(std::lround(a.y))),
                    cv::Point(static_cast<int>(std::lround(b.x)), static_cast<int>(std::lround(b.y))));
      rect &= cv::Rect(0, 0, m.cols, m.rows);
      if (rect.empty()) continue;
      const double alpha = 0.55 * std::min(1.0, cost / 254.0);
      cv::Mat roi = m(rect);
      roi = roi * (1.0 - alpha) + col * alpha;
    }
}

cv::Mat FrameRenderer::Impl::render_map(const sim::Frame& f, std::span<const predictor::Prediction> preds,
                                        const predictor::FrameDiagnostics* diag, const NavOverlay* nav,
                                        int map_w, int map_h) {
  const Palette& pal = def.palette;
  set_view(f.robot, map_w, map_h);
  const View& v = view;
  cv::Mat m(map_h, map_w, CV_8UC3, bgr(pal.background));
  // Floor.
  {
    const P2 a = v.px(scenario.bounds.min.x(), scenario.bounds.max.y());
    const P2 b = v.px(scenario.bounds.max.x(), scenario.bounds.min.y());
    draw::fill_poly(m, {a, {b.x, a.y}, b, {a.x, b.y}}, bgr(pal.floor));
  }
  const P2 robot = v.px(f.robot.x, f.robot.y);
  const auto& scan = f.lidar.scan;
  auto ray_end = [&](std::size_t i) {
    const double ang = f.robot.yaw + scan.angle_min + scan.angle_increment * static_cast<double>(i);
    const double r = std::isfinite(scan.ranges[i]) ? scan.ranges[i] : scan.range_max;
    return v.px(f.robot.x + r * std::cos(ang), f.robot.y + r * std::sin(ang));
  };
  // What the LiDAR sees: the polygon of its ray end points.
  if (def.show_visible_region && scan.ranges.size() >= 3) {
    std::vector<P2> poly;
    const bool full =
        std::abs(scan.angle_increment * static_cast<double>(scan.ranges.size())) >= 2 * CV_PI - 1e-6;
    if (!full) poly.push_back(robot);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) poly.push_back(ray_end(i));
    draw::fill_poly(m, poly, bgr(pal.visible));
  }
  // 1 m grid.
  for (double x = std::ceil(scenario.bounds.min.x()); x <= scenario.bounds.max.x() + 1e-9; x += 1.0)
    draw::line(m, v.px(x, scenario.bounds.min.y()), v.px(x, scenario.bounds.max.y()), bgr(pal.grid), 1);
  for (double y = std::ceil(scenario.bounds.min.y()); y <= scenario.bounds.max.y() + 1e-9; y += 1.0)
    draw::line(m, v.px(scenario.bounds.min.x(), y), v.px(scenario.bounds.max.x(), y), bgr(pal.grid), 1);
  if (def.show_rays)
    for (std::size_t i = 0; i < scan.ranges.size(); ++i)
      draw::line(m, robot, ray_end(i), draw::mix(bgr(pal.visible), bgr(pal.lidar_hit), 0.25), 1);
  if (def.show_costmap) draw_costmap(m, preds);
  if (nav && nav->layer) draw_nav_layer(m, *nav->layer);
  // LiDAR range.
  draw::dashed(m, draw::circle_points(robot, scan.range_max * v.k, 180), true,
               draw::mix(bgr(pal.grid), cv::Scalar(0, 0, 0), 0.25), 1, 6, 6);

  // Static obstacles: seen (solid) vs hidden (hatched, dashed outline); walls always solid.
  for (const auto& o : obstacles) {
    const auto pts = shape_points(o.shape, v);
    if (o.boundary) {
      draw::fill_poly(m, pts, bgr(pal.wall));
      continue;
    }
    const bool seen = o.id >= 0 && static_cast<std::size_t>(o.id) < f.obstacle_seen.size()
                          ? static_cast<bool>(f.obstacle_seen[static_cast<std::size_t>(o.id)])
                          : true;
    if (seen) {
      draw::fill_poly(m, pts, bgr(pal.obstacle_seen));
      draw::polyline(m, pts, true, draw::mix(bgr(pal.obstacle_seen), cv::Scalar(0, 0, 0), 0.35), 1);
    } else {
      draw::hatch_poly(m, pts, bgr(pal.obstacle_hidden), bgr(pal.obstacle_hatch), 7.0);
      draw::dashed(m, pts, true, bgr(pal.obstacle_hatch), 2, 8, 5);
    }
  }

  // Trails.
  remember(f);
  for (const auto& p : f.people) {
    const auto& tr = trails[p.id];
    const cv::Scalar col = bgr(p.stationary ? pal.stationary : pal.person);
    for (std::size_t i = 1; i < tr.size(); ++i) {
      const double age = static_cast<double>(tr.size() - 1 - i) / std::max<std::size_t>(1, tr.size() - 1);
      draw::line(m, v.px(tr[i - 1]), v.px(tr[i]), draw::mix(col, kWhite, 0.35 + 0.55 * age), 3);
    }
  }

  // Ray end points on things.
  if (def.show_hits)
    for (std::size_t i = 0; i < scan.ranges.size() && i < f.lidar.hits.size(); ++i)
      if (f.lidar.hits[i].kind != sim::HitKind::None)
        draw::circle(m, ray_end(i), 2.0, bgr(pal.lidar_hit), -1);

  // People.
  for (std::size_t i = 0; i < f.people.size(); ++i) {
    const auto& p = f.people[i];
    const bool tracked = i < f.person_visible.size() && f.person_visible[i];
    const cv::Scalar col = bgr(p.stationary ? pal.stationary : pal.person);
    const P2 c = v.px(p.position);
    const double r = p.radius * v.k;
    if (p.reacting) draw::circle(m, c, r + 5.0, bgr(pal.reacting), 3);
    if (tracked) {
      draw::circle(m, c, r, col, -1);
      draw::circle(m, c, r, draw::mix(col, cv::Scalar(0, 0, 0), 0.4), 1);
    } else {
      draw::blend_poly(m, draw::circle_points(c, r), col, 0.22);
      draw::dashed(m, draw::circle_points(c, r, 40), true, col, 2, 5, 4);
    }
    const double speed = p.velocity.norm();
    if (!p.stationary && speed > 0.05) {
      const Eigen::Vector2d dir = p.velocity / speed;
      const P2 tip = v.px(p.position + dir * (p.radius + 0.12 + 0.25 * std::min(speed, 1.5)));
      cv::arrowedLine(m, draw::fx(c), draw::fx(tip),
                      tracked ? draw::mix(col, cv::Scalar(0, 0, 0), 0.45) : col, 2, cv::LINE_AA, draw::kShift,
                      0.35);
    }
    if (def.show_labels)
      halo_text(m, std::to_string(p.id), {c.x + r + 3, c.y - r - 1}, 0.42,
                draw::mix(col, cv::Scalar(0, 0, 0), 0.5));
  }

  // Navigation: the goal, the path so far and the chosen rollout, over the people, under the robot.
  if (nav) {
    if (scenario.robot.has_goal)
      draw::goal_marker(m, v.px(scenario.robot.goal), std::max(0.15, scenario.robot.goal_tolerance) * v.k,
                        bgr(pal.goal));
    std::vector<P2> path, rollout;
    for (const auto& p : nav->path) path.push_back(v.px(p));
    for (const auto& p : nav->rollout) rollout.push_back(v.px(p.x, p.y));
    if (path.size() >= 2) draw::polyline(m, path, false, bgr(pal.nav_path), 3);
    if (rollout.size() >= 2) draw::polyline(m, rollout, false, bgr(pal.nav_rollout), 4);
  }

  // Robot.
  {
    const double r = scenario.robot.radius * v.k;
    draw::circle(m, robot, r, bgr(pal.robot), -1);
    const double a = -f.robot.yaw;  // image angle
    const P2 tip(robot.x + 0.85 * r * std::cos(a), robot.y + 0.85 * r * std::sin(a));
    const P2 l(robot.x + 0.5 * r * std::cos(a + 2.4), robot.y + 0.5 * r * std::sin(a + 2.4));
    const P2 rr(robot.x + 0.5 * r * std::cos(a - 2.4), robot.y + 0.5 * r * std::sin(a - 2.4));
    draw::fill_poly(m, {tip, l, rr}, kWhite);
  }

  // Raw estimates of this frame: + survived clearing, x cleared.
  if (def.show_estimates && diag) {
    auto kept = [&](const predictor::Estimate& e) {
      return std::any_of(diag->kept.begin(), diag->kept.end(),
                         [&](const predictor::Estimate& k) { return (k.mean - e.mean).norm() < 1e-9; });
    };
    for (const auto& e : diag->raw) {
      const P2 c = v.px(e.mean);
      const double s = 6.0;
      const cv::Scalar col(90, 90, 90);
      if (kept(e)) {
        draw::line(m, {c.x - s, c.y}, {c.x + s, c.y}, col, 2);
        draw::line(m, {c.x, c.y - s}, {c.x, c.y + s}, col, 2);
      } else {
        draw::line(m, {c.x - s, c.y - s}, {c.x + s, c.y + s}, cv::Scalar(160, 160, 160), 2);
        draw::line(m, {c.x - s, c.y + s}, {c.x + s, c.y - s}, cv::Scalar(160, 160, 160), 2);
      }
    }
  }

  // Predictions, low cost first so the most urgent are on top.
  std::vector<std::size_t> order(preds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return preds[a].cost < preds[b].cost; });
  if (def.show_support)
    for (const auto& p : preds)
      for (int id : p.supporting_tracks)
        if (id >= 0 && static_cast<std::size_t>(id) < f.people.size())
          draw::dashed(m, {v.px(p.mean), v.px(f.people[static_cast<std::size_t>(id)].position)}, false,
                       draw::mix(draw::cost_colour(cost_t(p.cost)), kWhite, 0.55), 1, 2, 5);
  for (std::size_t idx : order) {
    const auto& p = preds[idx];
    const cv::Scalar col = draw::cost_colour(cost_t(p.cost));
    const Axes ax = cov_axes(def.ellipse_from_shape ? p.shape : p.cov);
    const P2 c = v.px(p.mean);
    const bool side = p.kind == predictor::EstimateKind::Side;
    for (double nsig : {2.0, 1.0}) {
      const auto pts = draw::ellipse_points(c, std::max(1.5, nsig * ax.a * v.k),
                                            std::max(1.5, nsig * ax.b * v.k), -ax.angle, 90);
      // 2 sigma: a thin outline only, so overlapping predictions stay readable; 1 sigma: filled.
      const bool outer = nsig > 1.5;
      if (!outer) draw::blend_poly(m, pts, col, 0.22);
      const cv::Scalar lc = outer ? draw::mix(col, kWhite, 0.25) : col;
      if (side)
        draw::dashed(m, pts, true, lc, outer ? 1 : 3, outer ? 6 : 10, outer ? 6 : 6);
      else
        draw::polyline(m, pts, true, lc, outer ? 1 : 3);
    }
    if (side) {
      draw::fill_poly(m, diamond(c, 8.5), kWhite);
      draw::fill_poly(m, diamond(c, 6.0), col);
    } else {
      draw::circle(m, c, 6.5, kWhite, -1);
      draw::circle(m, c, 4.5, col, -1);
    }
    if (def.show_labels)
      halo_text(m, draw::fmt(p.cost, 2), {c.x + 9, c.y + 16}, 0.45, draw::mix(col, cv::Scalar(0, 0, 0), 0.3));
  }

  // Time stamp and scale bar.
  draw::text_box(m, "t = " + draw::fmt(f.time, 2) + " s", {18, 44}, 1.0, bgr(pal.text),
                 cv::Scalar(255, 255, 255), 2, 8);
  {
    const double len_m = nice_length(map_w / v.k / 8.0);
    const double len = len_m * v.k;
    const P2 a(24, map_h - 28.0), b(24 + len, map_h - 28.0);
    cv::rectangle(m, cv::Rect(12, map_h - 66, static_cast<int>(len) + 24, 52), kWhite, cv::FILLED);
    draw::line(m, a, b, bgr(pal.text), 4);
    draw::line(m, {a.x, a.y - 7}, {a.x, a.y + 7}, bgr(pal.text), 2);
    draw::line(m, {b.x, b.y - 7}, {b.x, b.y + 7}, bgr(pal.text), 2);
    draw::text(m, draw::fmt(len_m, len_m < 1 ? 1 : 0) + " m", {0.5 * (a.x + b.x), a.y - 12}, 0.6,
               bgr(pal.text), 1, Align::Center);
  }
  cv::rectangle(m, cv::Rect(0, 0, map_w, map_h), draw::mix(bgr(pal.grid), cv::Scalar(0, 0, 0), 0.3), 1);
  return m;
}

void FrameRenderer::Impl::draw_panel(cv::Mat& canvas, int x0, const sim::Frame& f,
                                     std::span<const predictor::Prediction> preds,
                                     const predictor::FrameDiagnostics* diag, const NavOverlay* nav) const {
  const Palette& pal = def.palette;
  const cv::Scalar tc = bgr(pal.text);
  const cv::Scalar muted = draw::mix(tc, kWhite, 0.4);
  const int w = canvas.cols - x0 - 24;
  double y = 64;
  draw::text(canvas, def.title, {static_cast<double>(x0), y}, 1.25, tc, 2, Align::Left, true);
  y += 40;
  if (!def.subtitle.empty()) {
    draw::text(canvas, def.subtitle, {static_cast<double>(x0), y}, 0.7, muted, 1);
    y += 34;
  }
  draw::text(canvas, "t = " + draw::fmt(f.time, 2) + " s    frame " + std::to_string(f.index),
             {static_cast<double>(x0), y}, 0.8, tc, 2);
  y += 30;
  if (nav && !nav->status.empty()) {
    draw::text(canvas, nav->status, {static_cast<double>(x0), y}, 0.62, tc, 1);
    y += 28;
  }
  cv::line(canvas, cv::Point(x0, static_cast<int>(y)), cv::Point(x0 + w, static_cast<int>(y)),
           draw::mix(tc, kWhite, 0.8), 1, cv::LINE_AA);
  y += 40;

  // Counts.
  int tracked = 0, hidden = 0, standing = 0, swerving = 0;
  for (std::size_t i = 0; i < f.people.size(); ++i) {
    const bool vis = i < f.person_visible.size() && f.person_visible[i];
    (vis ? tracked : hidden)++;
    standing += f.people[i].stationary ? 1 : 0;
    swerving += f.people[i].reacting ? 1 : 0;
  }
  int seen = 0, unseen = 0;
  for (const auto& o : obstacles) {
    if (o.boundary) continue;
    const bool s = o.id >= 0 && static_cast<std::size_t>(o.id) < f.obstacle_seen.size()
                       ? static_cast<bool>(f.obstacle_seen[static_cast<std::size_t>(o.id)])
                       : true;
    (s ? seen : unseen)++;
  }
  int front = 0;
  for (const auto& p : preds) front += p.kind == predictor::EstimateKind::Front ? 1 : 0;
  // Not yet corroborated (or no longer supported) obstacles are not predictions, but the costmap (the
  // planner's layer) may draw them.
  std::string held;  // held but not listed
  if (diag && diag->stages.unconfirmed > 0)
    held += ";  " + std::to_string(diag->stages.unconfirmed) + " unconfirmed";
  if (diag && diag->stages.stale > 0)  // held for the costmap, support older than window_s
    held += ";  " + std::to_string(diag->stages.stale) + " without recent support";
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"people", std::to_string(tracked) + " tracked, " + std::to_string(hidden) + " hidden  (" +
                     std::to_string(standing) + " standing, " + std::to_string(swerving) + " swerving)"},
      {"obstacles", std::to_string(seen) + " seen, " + std::to_string(unseen) + " hidden from the LiDAR"},
      {"predictions", std::to_string(preds.size()) + "  (" + std::to_string(front) + " front, " +
                          std::to_string(preds.size() - static_cast<std::size_t>(front)) + " side)" + held},
      {"estimates", diag ? std::to_string(diag->raw.size()) + " this frame, " +
                               std::to_string(diag->kept.size()) + " kept after clearing"
                         : std::string("-")},
  };
  for (const auto& [k, val] : rows) {
    draw::text(canvas, k, {static_cast<double>(x0), y}, 0.62, muted, 1);
    draw::text(canvas, val, {static_cast<double>(x0 + 150), y}, 0.62, tc, 1);
    y += 32;
  }
  y += 16;
  draw::text(canvas, "Legend", {static_cast<double>(x0), y}, 0.75, tc, 2);
  y += 22;

  // Legend: two columns of symbol + label.
  struct Item {
    std::string label;
    int kind;
  };
  std::vector<Item> items = {
      {"obstacle seen by LiDAR", 0},
      {"obstacle hidden", 1},
      {"person, tracked", 2},
      {"person, hidden", 3},
      {"person standing", 4},
      {"swerving (truth)", 5},
      {"robot", 6},
      {"LiDAR visible region", 7},
      {"LiDAR return", 8},
      {"front estimate 1/2 sigma", 9},
      {"side estimate 1/2 sigma", 10},
      {"estimates: + kept, x cleared", 11},
      {"heading, longer = faster", 13},
      {"trail, last " + std::to_string(def.trail_frames) + " frames", 14},
      {"LiDAR range", 21},
  };
  if (def.show_support) items.push_back({"support: prediction - its people", 15});
  if (def.show_labels) items.push_back({"labels: person id, cost", 16});
  if (def.show_costmap) items.push_back({"costmap (cost x Gaussian)", 12});
  if (nav) {
    items.push_back({"robot's path so far", 17});
    items.push_back({nav->rollout.empty() ? "chosen rollout (none now)" : "planner's chosen rollout", 18});
    if (nav->layer) items.push_back({"planner's layer, by cost", 19});
    if (scenario.robot.has_goal) items.push_back({"robot's goal", 20});
  }
  const int col_w = w / 2;
  // Rows of 42 px, closer (down to 32 px) when the colour bar below would not fit.
  const double legend_rows = static_cast<double>((items.size() + 1) / 2);
  const double row_h = std::clamp((canvas.rows - y - 28 - 20 - 110) / legend_rows, 32.0, 42.0);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double cx = x0 + static_cast<double>(i % 2) * col_w + 22;
    const double cy = y + 28 + static_cast<double>(i / 2) * row_h;
    const P2 c(cx, cy - 6);
    const cv::Scalar pc = bgr(pal.person), sc = bgr(pal.stationary), mid = draw::cost_colour(0.6);
    // A 28 x 24 px gradient, colour(u) for u from 0 (left) to 1 (right), framed.
    const auto swatch = [&](const auto& colour) {
      const cv::Rect r(static_cast<int>(cx) - 14, static_cast<int>(cy) - 18, 28, 24);
      for (int k = 0; k < r.width; ++k)
        cv::line(canvas, {r.x + k, r.y}, {r.x + k, r.y + r.height - 1}, colour(k / (r.width - 1.0)), 1);
      cv::rectangle(canvas, r, draw::mix(tc, kWhite, 0.5), 1);
    };
    switch (items[i].kind) {
      case 0:
        cv::rectangle(canvas, cv::Rect(static_cast<int>(cx) - 14, static_cast<int>(cy) - 18, 28, 24),
                      bgr(pal.obstacle_seen), cv::FILLED);
        break;
      case 1: {
        const std::vector<P2> r = {
            {cx - 14, cy - 18}, {cx + 14, cy - 18}, {cx + 14, cy + 6}, {cx - 14, cy + 6}};
        draw::hatch_poly(canvas, r, bgr(pal.obstacle_hidden), bgr(pal.obstacle_hatch), 7.0);
        draw::dashed(canvas, r, true, bgr(pal.obstacle_hatch), 2, 8, 5);
        break;
      }
      case 2:
        draw::circle(canvas, c, 11, pc, -1);
        break;
      case 3:
        draw::blend_poly(canvas, draw::circle_points(c, 11), pc, 0.22);
        draw::dashed(canvas, draw::circle_points(c, 11, 40), true, pc, 2, 5, 4);
        break;
      case 4:
        draw::circle(canvas, c, 11, sc, -1);
        break;
      case 5:
        draw::circle(canvas, c, 11, pc, -1);
        draw::circle(canvas, c, 16, bgr(pal.reacting), 3);
        break;
      case 6:
        draw::circle(canvas, c, 12, bgr(pal.robot), -1);
        break;
      case 7:
        cv::rectangle(canvas, cv::Rect(static_cast<int>(cx) - 14, static_cast<int>(cy) - 18, 28, 24),
                      bgr(pal.visible), cv::FILLED);
        cv::rectangle(canvas, cv::Rect(static_cast<int>(cx) - 14, static_cast<int>(cy) - 18, 28, 24),
                      draw::mix(bgr(pal.visible), cv::Scalar(0, 0, 0), 0.2), 1);
        break;
      case 8:
        for (int k = -2; k <= 2; ++k)
          draw::circle(canvas, {cx + k * 6.0, cy - 6 + k * 1.5}, 2.0, bgr(pal.lidar_hit), -1);
        break;
      case 9:
      case 10: {
        const bool side = items[i].kind == 10;
        for (double s : {2.0, 1.0}) {
          const auto pts = draw::ellipse_points(c, 9.0 * s, 5.0 * s, -0.4, 60);
          const bool outer = s > 1.5;
          if (!outer) draw::blend_poly(canvas, pts, mid, 0.22);
          const cv::Scalar lc = outer ? draw::mix(mid, kWhite, 0.25) : mid;
          if (side)
            draw::dashed(canvas, pts, true, lc, outer ? 1 : 2, outer ? 5 : 7, 5);
          else
            draw::polyline(canvas, pts, true, lc, outer ? 1 : 2);
        }
        if (side)
          draw::fill_poly(canvas, diamond(c, 5.5), mid);
        else
          draw::circle(canvas, c, 4.5, mid, -1);
        break;
      }
      case 11:
        draw::line(canvas, {cx - 16, cy - 6}, {cx - 4, cy - 6}, cv::Scalar(90, 90, 90), 2);
        draw::line(canvas, {cx - 10, cy - 12}, {cx - 10, cy}, cv::Scalar(90, 90, 90), 2);
        draw::line(canvas, {cx + 4, cy - 12}, {cx + 16, cy}, cv::Scalar(160, 160, 160), 2);
        draw::line(canvas, {cx + 4, cy}, {cx + 16, cy - 12}, cv::Scalar(160, 160, 160), 2);
        break;
      case 12:  // a swatch of the layer: low to high value, blended over the floor as in the map
        swatch([&](double u) {
          const double v = 0.1 + 0.9 * u;
          return draw::mix(bgr(pal.floor), draw::cost_colour(v), costmap_alpha(v));
        });
        break;
      case 13: {  // as drawn on a walking person: an arrow from the centre along the velocity
        draw::circle(canvas, {cx - 8, cy - 6}, 8, pc, -1);
        cv::arrowedLine(canvas, draw::fx({cx - 8, cy - 6}), draw::fx({cx + 16, cy - 6}),
                        draw::mix(pc, cv::Scalar(0, 0, 0), 0.45), 2, cv::LINE_AA, draw::kShift, 0.35);
        break;
      }
      case 14: {  // fading towards the past, as on the map
        for (int k = 0; k < 4; ++k)
          draw::line(canvas, {cx - 16 + 8.0 * k, cy - 2 - 2.0 * k}, {cx - 8 + 8.0 * k, cy - 4 - 2.0 * k},
                     draw::mix(pc, kWhite, 0.35 + 0.55 * (3 - k) / 3.0), 3);
        break;
      }
      case 15:
        draw::dashed(canvas, {{cx - 16, cy}, {cx + 16, cy - 12}}, false,
                     draw::mix(draw::cost_colour(0.6), kWhite, 0.55), 1, 2, 5);
        draw::circle(canvas, {cx - 16, cy}, 4.5, mid, -1);
        break;
      case 16:
        halo_text(canvas, "0.62", {cx - 16, cy}, 0.45, draw::mix(mid, cv::Scalar(0, 0, 0), 0.3));
        break;
      case 17:
        draw::polyline(canvas, {{cx - 16, cy}, {cx - 4, cy - 10}, {cx + 8, cy - 4}, {cx + 16, cy - 12}},
                       false, bgr(pal.nav_path), 3);
        break;
      case 18:
        draw::polyline(canvas, {{cx - 16, cy - 2}, {cx, cy - 8}, {cx + 16, cy - 10}}, false,
                       bgr(pal.nav_rollout), 4);
        break;
      case 19:  // low to high cost, blended over the floor as in the map
        swatch(
            [&](double u) { return draw::mix(bgr(pal.floor), bgr(pal.nav_layer), 0.55 * (0.2 + 0.8 * u)); });
        break;
      case 20:
        draw::goal_marker(canvas, c, 11, bgr(pal.goal));
        break;
      case 21:  // as on the map: a dashed circle at range_max
        draw::dashed(canvas, draw::circle_points(c, 12, 40), true,
                     draw::mix(bgr(pal.grid), cv::Scalar(0, 0, 0), 0.25), 1, 6, 6);
        break;
      default:
        break;
    }
    draw::text(canvas, items[i].label, {cx + 30, cy}, 0.55, tc, 1);
  }
  y += 28 + legend_rows * row_h + 20;

  // Colour bar.
  draw::text(canvas, "prediction cost  (1 = occupied now, decays with time to occupancy)",
             {static_cast<double>(x0), y}, 0.58, tc, 1);
  y += 16;
  const int bar_w = w - 20, bar_h = 26;
  const double lo = def.cost_min;
  for (int i = 0; i < bar_w; ++i) {
    const cv::Scalar c = draw::cost_colour(static_cast<double>(i) / (bar_w - 1));
    cv::line(canvas, cv::Point(x0 + i, static_cast<int>(y)), cv::Point(x0 + i, static_cast<int>(y) + bar_h),
             c, 1);
  }
  cv::rectangle(canvas, cv::Rect(x0, static_cast<int>(y), bar_w, bar_h + 1), draw::mix(tc, kWhite, 0.5), 1);
  for (double t = 0; t <= 1.0001; t += 0.25) {
    const double cost = lo + t * (1.0 - lo);
    const double px = x0 + t * (bar_w - 1);
    cv::line(canvas, cv::Point(static_cast<int>(px), static_cast<int>(y) + bar_h),
             cv::Point(static_cast<int>(px), static_cast<int>(y) + bar_h + 7), tc, 1);
    draw::text(canvas, draw::fmt(cost, 2), {px, y + bar_h + 28}, 0.55, tc, 1, Align::Center);
  }
}

FrameRenderer::FrameRenderer(const sim::Scenario& scenario, std::vector<sim::Obstacle> obstacles,
                             RenderDef def)
    : impl_(std::make_unique<Impl>()) {
  impl_->scenario = scenario;
  impl_->obstacles = std::move(obstacles);
  impl_->def = std::move(def);
}
FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

Image FrameRenderer::render(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
                            const predictor::FrameDiagnostics* diagnostics, const NavOverlay* nav) {
  const RenderDef& d = impl_->def;
  if (d.width < 64 || d.height < 64) throw std::invalid_argument("render: image must be at least 64x64 px");
  cv::Mat canvas(d.height, d.width, CV_8UC3, cv::Scalar(250, 250, 250));
  const int margin = std::max(8, d.height / 45);
  int map_w, map_h;
  if (d.show_panel && d.width > d.height * 1.3) {
    map_h = d.height - 2 * margin;
    map_w = map_h;
  } else {
    map_w = d.width - 2 * margin;
    map_h = d.height - 2 * margin;
  }
  cv::Mat map = impl_->render_map(frame, predictions, diagnostics, nav, map_w, map_h);
  map.copyTo(canvas(cv::Rect(margin, margin, map_w, map_h)));
  impl_->view.ox = margin;
  impl_->view.oy = margin;
  if (d.show_panel && d.width > d.height * 1.3)
    impl_->draw_panel(canvas, margin + map_w + 2 * margin, frame, predictions, diagnostics, nav);
  Image img;
  img.width = canvas.cols;
  img.height = canvas.rows;
  img.bgr.assign(canvas.data, canvas.data + canvas.total() * 3);
  return img;
}

std::array<double, 2> FrameRenderer::to_pixel(double x, double y) const {
  const P2 p = impl_->view.px(x, y);
  return {p.x + impl_->view.ox, p.y + impl_->view.oy};
}
double FrameRenderer::pixels_per_metre() const {
  return impl_->view.k;
}
void FrameRenderer::remember(const sim::Frame& frame) {
  impl_->remember(frame);
}
FrameRenderer FrameRenderer::clone() const {
  FrameRenderer r(impl_->scenario, impl_->obstacles, impl_->def);
  *r.impl_ = *impl_;
  return r;
}
void FrameRenderer::clear_trails() {
  impl_->trails.clear();
}
const RenderDef& FrameRenderer::def() const {
  return impl_->def;
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  const cv::Mat m(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", m, buf, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("cannot encode PNG");
  return buf;
}

void write_png(const std::string& path, const Image& image) {
  const auto buf = encode_png(image);
  sim::write_file_atomic(path, std::string(buf.begin(), buf.end()));
}

}  // namespace crowdsight::eval

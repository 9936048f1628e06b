#include "nav_report.hpp"

#include "plot.hpp"
#include "render_draw.hpp"

#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/world.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <string_view>

namespace crowdsight::eval {

namespace fs = std::filesystem;

namespace {

const cv::Scalar kInk = draw::rgb(30, 33, 38);
const std::array<const char*, 4> kVariants{"lidar_only", "predictor", "oracle", "memory"};
constexpr int kN = static_cast<int>(kVariants.size());
const std::array<cv::Scalar, 4> kColours{draw::rgb(120, 120, 120), draw::rgb(40, 110, 200),
                                         draw::rgb(60, 160, 90), draw::rgb(200, 140, 40)};

struct MetricRow {
  const char* key;
  const char* label;
  int decimals;
};
const MetricRow kRows[] = {{"success_rate", "success", 3},
                           {"collision_rate", "collision", 3},
                           {"collision_rate_person", "collision (person)", 3},
                           {"collision_rate_obstacle", "collision (obstacle)", 3},
                           {"timeout_rate", "timeout", 3},
                           {"overlap_rate", "overlap with a person (any speed)", 3},
                           {"loop_rate", "loop (a turn &gt; 300&deg; within 8 s)", 3},
                           {"time_to_goal_s", "time to goal (s)", 3},
                           {"path_length_m", "path length (m)", 3},
                           {"min_person_distance_m", "min gap to a person (m)", 3},
                           {"close_time_s", "time within 0.5 m (s)", 3},
                           {"surprises_per_run", "surprises per run", 3},
                           {"freezing_s", "freezing (s)", 3}};

std::string fmt_opt(std::optional<double> v, int d) {
  return v ? draw::fmt(*v, d) : "&ndash;";
}

std::string encode(plot::Figure& f, const fs::path& path) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", f.mat(), buf, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("cannot encode " + path.string());
  std::string bytes(buf.begin(), buf.end());
  sim::write_file_atomic(path.string(), bytes);
  return bytes;
}

std::pair<std::optional<double>, std::optional<double>> ci(const data::Json& v, const std::string& key) {
  const data::Json* c = v.get("ci95");
  const data::Json* a = c ? c->get(key) : nullptr;
  if (!a || a->arr.size() != 2 || a->arr[0].type != data::Json::Type::Number ||
      a->arr[1].type != data::Json::Type::Number)
    return {std::nullopt, std::nullopt};
  return {a->arr[0].n, a->arr[1].n};
}

std::string bars(const fs::path& dir, const data::Json& nav) {
  const MetricRow panels[] = {{"success_rate", "success rate", 2},
                              {"collision_rate", "collision rate", 2},
                              {"surprises_per_run", "surprises per run", 2},
                              {"time_to_goal_s", "time to goal (s)", 1}};
  const int W = 1800, H = 520;
  plot::Figure f(W, H,
                 "Navigation: mean per variant with 95 % CIs (rates: Wilson; others: bootstrap over seeds)",
                 "grey lidar_only (\"lidar\"), blue predictor, green oracle, orange memory");
  const int pw = (W - 40) / 4;
  for (int k = 0; k < 4; ++k) {
    double ymax = 0.0;
    for (const char* v : kVariants)
      if (const data::Json* j = nav.get(v)) {
        ymax = std::max(ymax, j->number(panels[k].key).value_or(0.0));
        ymax = std::max(ymax, ci(*j, panels[k].key).second.value_or(0.0));
      }
    const bool rate = std::string_view(panels[k].key).ends_with("_rate");  // a share: its axis ends at 1
    const auto yt = rate ? plot::nice_ticks(0, 1, 5) : plot::nice_ticks(0, std::max(ymax * 1.1, 1e-3), 5);
    const plot::Axes a =
        f.axes(cv::Rect(20 + k * pw, f.top(), pw - 10, H - f.top() - 10), -0.5, kN - 0.5, 0, yt.back());
    f.frame(a, "", "", {0, 1, 2, 3}, yt, {"lidar", "predictor", "oracle", "memory"}, panels[k].label);
    for (int i = 0; i < kN; ++i) {
      const data::Json* j = nav.get(kVariants[static_cast<std::size_t>(i)]);
      if (!j) continue;
      const auto m = j->number(panels[k].key);
      if (!m) continue;
      plot::bar(f.mat(), a, i, 0.6, 0, *m, kColours[static_cast<std::size_t>(i)]);
      const auto [lo, hi] = ci(*j, panels[k].key);
      if (lo && hi) {
        draw::line(f.mat(), a.px(i, *lo), a.px(i, *hi), kInk, 2);
        draw::line(f.mat(), a.px(i - 0.1, *lo), a.px(i + 0.1, *lo), kInk, 2);
        draw::line(f.mat(), a.px(i - 0.1, *hi), a.px(i + 0.1, *hi), kInk, 2);
      }
    }
  }
  return encode(f, dir / "plots" / "navigation.png");
}

std::string overlays(const fs::path& dir, const sim::Scenario& sc, std::uint64_t first_seed) {
  const data::Csv paths = data::read_csv((dir / "navigation_paths.csv").string());
  const data::Csv eps = data::read_csv((dir / "navigation.csv").string());
  const int cs = paths.col("seed"), cv_ = paths.col("variant"), cx = paths.col("x"), cy = paths.col("y");
  const int es = eps.col("seed"), ev = eps.col("variant"), esu = eps.col("success"),
            eco = eps.col("collision");
  std::map<std::pair<std::string, std::string>, int> outcome;  // 0 timeout, 1 success, 2 collision
  for (std::size_t r = 0; r < eps.rows.size(); ++r)
    outcome[{eps.str(r, es), eps.str(r, ev)}] = eps.num(r, eco).value_or(0) > 0   ? 2
                                                : eps.num(r, esu).value_or(0) > 0 ? 1
                                                                                  : 0;
  const sim::World world(sc, first_seed);
  const int W = 1800, H = 700;
  plot::Figure f(
      W, H, "Robot paths of every seed, per variant",
      "green: reached the goal, red: collision (path ends at the contact), grey: timeout; obstacles "
      "of seed " +
          std::to_string(first_seed));
  const double wx = sc.bounds.max.x() - sc.bounds.min.x(), wy = sc.bounds.max.y() - sc.bounds.min.y();
  const int pw = W / kN - 20, ph = H - f.top() - 40;
  const double scale = std::min(pw / wx, ph / wy);
  for (int i = 0; i < kN; ++i) {
    const double ox = 10 + i * (W / kN) + 0.5 * (pw - scale * wx),
                 oy = f.top() + 30 + 0.5 * (ph - scale * wy);
    auto px = [&](double x, double y) {
      return cv::Point2d(ox + (x - sc.bounds.min.x()) * scale, oy + (sc.bounds.max.y() - y) * scale);
    };
    draw::text(f.mat(), kVariants[static_cast<std::size_t>(i)], {ox + 0.5 * scale * wx, oy - 10}, 0.8, kInk,
               2, draw::Align::Center);
    draw::polyline(f.mat(),
                   {px(sc.bounds.min.x(), sc.bounds.min.y()), px(sc.bounds.max.x(), sc.bounds.min.y()),
                    px(sc.bounds.max.x(), sc.bounds.max.y()), px(sc.bounds.min.x(), sc.bounds.max.y())},
                   true, kInk, 2);
    for (const auto& o : world.obstacles()) {
      if (o.boundary) continue;
      if (o.shape.type == sim::ShapeType::Circle) {
        draw::circle(f.mat(), px(o.shape.center.x(), o.shape.center.y()), o.shape.radius * scale,
                     draw::rgb(90, 90, 90), -1);
      } else {
        std::vector<cv::Point2d> pts;
        for (const auto& v : o.outline) pts.push_back(px(v.x(), v.y()));
        draw::fill_poly(f.mat(), pts, draw::rgb(90, 90, 90));
      }
    }
    std::map<std::string, std::vector<cv::Point2d>> by_seed;
    for (std::size_t r = 0; r < paths.rows.size(); ++r) {
      if (paths.str(r, cv_) != kVariants[static_cast<std::size_t>(i)]) continue;
      by_seed[paths.str(r, cs)].push_back(px(paths.num(r, cx).value_or(0), paths.num(r, cy).value_or(0)));
    }
    for (const auto& [seed, pts] : by_seed) {
      const int oc = outcome[{seed, kVariants[static_cast<std::size_t>(i)]}];
      const cv::Scalar c = oc == 1   ? draw::rgb(60, 160, 90)
                           : oc == 2 ? draw::rgb(210, 50, 40)
                                     : draw::rgb(150, 150, 150);
      draw::polyline(f.mat(), pts, false, c, 1);
      if (oc == 2 && !pts.empty()) draw::circle(f.mat(), pts.back(), 4, c, -1);
    }
    draw::circle(f.mat(), px(sc.robot.x, sc.robot.y), sc.robot.radius * scale, kInk, 2);
    // The goal as the frames draw it (Palette::goal): a ring of goal_tolerance with a cross.
    draw::goal_marker(f.mat(), px(sc.robot.goal.x(), sc.robot.goal.y()),
                      std::max(0.15, sc.robot.goal_tolerance) * scale, draw::rgb(214, 39, 40));
  }
  return encode(f, dir / "plots" / "navigation_paths.png");
}

}  // namespace

std::string navigation_html(const fs::path& dir, const data::Json& s, const sim::Scenario* scenario,
                            const std::function<std::string(const std::string&, const std::string&)>& img) {
  const data::Json* nav = s.get("navigation");
  if (!nav || !nav->is_object()) return "";
  std::ostringstream h;
  const data::Json* first = nav->get(kVariants[0]);
  const std::optional<double> seeds = first ? first->number("episodes") : std::nullopt;
  h << "<h2>Navigation: does it help a robot navigate?</h2>\n<p>Closed loop, every variant on the same "
    << (seeds ? draw::fmt(*seeds, 0) + " " : std::string()) << "seeds"
    << (s.number("first_seed") && seeds && *seeds > 0
            ? " (" + draw::fmt(*s.number("first_seed"), 0) + "&ndash;" +
                  draw::fmt(*s.number("first_seed") + *seeds - 1, 0) + ")"
            : std::string())
    << " (eval/README.md, Navigation; the numbers of <code>navigation.md</code>). Mean [95 % CI: Wilson "
       "score interval for the rates, percentile bootstrap over seeds for the other means; for the paired "
       "differences Newcombe's paired score interval for the rates and the bootstrap otherwise]. Time to "
       "goal and path length are over the successful episodes only; a cell "
       "over fewer seeds than the run's ends in (n = K); [&ndash;, &ndash;] is no interval: fewer than two "
       "seeds "
       "have a value, or all have the same one.</p>\n";
  h << "<table class=\"abl\"><thead><tr><th>metric</th>";
  for (const char* v : kVariants) h << "<th>" << v << "</th>";
  const std::pair<const char*, const char*> kPaired[] = {
      {"paired_predictor_minus_lidar_only", "predictor &minus; lidar_only (paired)"},
      {"paired_oracle_minus_lidar_only", "oracle &minus; lidar_only (paired)"},
      {"paired_memory_minus_lidar_only", "memory &minus; lidar_only (paired)"},
      {"paired_predictor_minus_memory", "predictor &minus; memory (paired)"}};
  for (const auto& [key, heading] : kPaired) h << "<th>" << heading << "</th>";
  h << "</tr></thead><tbody>\n";
  // A cell over fewer seeds than the run's says how many (as navigation.md does).
  const auto fewer = [&](std::optional<double> n) {
    return n && seeds && *n < *seeds ? " (n = " + draw::fmt(*n, 0) + ")" : std::string();
  };
  for (const auto& r : kRows) {
    if (first && !first->number(r.key) && !first->get(r.key)) continue;  // a summary without this metric
    h << "<tr><td>" << r.label << "</td>";
    for (const char* v : kVariants) {
      const data::Json* j = nav->get(v);
      if (!j) {
        h << "<td>&ndash;</td>";
        continue;
      }
      const auto [lo, hi] = ci(*j, r.key);
      const data::Json* ns = j->get("n");
      h << "<td>" << fmt_opt(j->number(r.key), r.decimals) << " [" << fmt_opt(lo, r.decimals) << ", "
        << fmt_opt(hi, r.decimals) << "]" << fewer(ns ? ns->number(r.key) : std::nullopt) << "</td>";
    }
    for (const auto& [key, heading] : kPaired) {
      const data::Json* paired = nav->get(key);  // a summary.json from before the oracle pair: none
      const data::Json* p = paired ? paired->get(r.key) : nullptr;
      if (p) {
        const data::Json* c = p->get("ci95");
        const bool ok = c && c->arr.size() == 2 && c->arr[0].type == data::Json::Type::Number;
        h << "<td>" << fmt_opt(p->number("mean"), r.decimals) << " ["
          << (ok ? draw::fmt(c->arr[0].n, r.decimals) : "&ndash;") << ", "
          << (ok && c->arr[1].type == data::Json::Type::Number ? draw::fmt(c->arr[1].n, r.decimals)
                                                               : "&ndash;")
          << "]" << fewer(p->number("n")) << "</td>";
      } else {
        h << "<td>&ndash;</td>";
      }
    }
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  fs::create_directories(dir / "plots");
  h << "<figure>" << img(bars(dir, *nav), "navigation metrics with CIs")
    << "<figcaption>Four of the table's rows as bars, each with its 95 % interval: a difference between two "
       "variants whose intervals overlap this much is not resolved by these seeds (the paired columns "
       "above are the sharper test).</figcaption></figure>\n";
  if (scenario && scenario->robot.has_goal && fs::exists(dir / "navigation_paths.csv") &&
      fs::exists(dir / "navigation.csv"))
    h << "<figure>"
      << img(overlays(dir, *scenario, static_cast<std::uint64_t>(s.number("first_seed").value_or(0))),
             "robot paths per variant")
      << "<figcaption>Every episode's path, per variant, over the static obstacles of the first seed "
         "(random obstacles move with the seed). The robot starts at the black ring and drives to the red "
         "ring (its goal tolerance).</figcaption></figure>\n";
  return h.str();
}

}  // namespace crowdsight::eval

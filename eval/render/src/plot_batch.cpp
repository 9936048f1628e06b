// The batch figures: error vs cost scatter, mean error per cost bin, band table beside the paper's,
// lead-time histogram, ablation bars. Inputs are read by header name / JSON key; absent inputs skip
// the plot that needs them.
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/sim/atomic_file.hpp>

#include "plot.hpp"
#include "render_data.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace crowdsight::eval {

namespace fs = std::filesystem;
using plot::Axes;
using plot::Figure;
using plot::LegendItem;
using plot::Marker;

const std::vector<PaperBand>& paper_table1() {
  // occlusion-aware-obstacle-prediction.tex, Table 1 "Prediction Percentages by Distance Range".
  static const std::vector<PaperBand> t = {
      {0.0, 0.5, 0.0, 33.33, 0.0, 66.67},     {0.5, 1.0, 3.03, 83.33, 12.12, 1.52},
      {1.0, 1.5, 22.47, 32.58, 0.0, 44.94},   {1.5, 2.0, 18.56, 35.33, 1.20, 44.91},
      {2.0, 2.5, 16.46, 17.09, 11.71, 54.75}, {2.5, 3.0, 21.43, 5.0, 10.0, 63.57},
  };
  return t;
}

bool is_paper_scenario(const std::string& scenario_name, const std::string& scenario_path) {
  const fs::path p(scenario_path);
  return scenario_name == "paper" ||
         (p.stem() == "paper" && (p.extension() == ".yaml" || p.extension() == ".yml"));
}

namespace {

const std::vector<std::string> kClasses = {"agent", "obstacle", "incorrect", "unseen"};
const cv::Scalar kInk = draw::rgb(30, 33, 38);

void save(const Figure& f, const fs::path& path, std::vector<std::string>& out) {
  std::vector<std::uint8_t> buf;
  Figure& ff = const_cast<Figure&>(f);
  if (!cv::imencode(".png", ff.mat(), buf, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("cannot encode " + path.string());
  sim::write_file_atomic(path.string(), std::string(buf.begin(), buf.end()));
  out.push_back(path.string());
}

std::string with_count(const std::string& label, std::size_t n) {
  return label + "  (n = " + std::to_string(n) + ")";
}

void plot_scatter(const fs::path& dir, const PlotDef& def, std::vector<std::string>& out) {
  const auto csv = data::read_csv((dir / "scatter.csv").string());
  const int ce = csv.col("error"), cc = csv.col("cost"), ck = csv.col("class");
  if (ce < 0 || cc < 0 || ck < 0) throw std::runtime_error("scatter.csv: needs columns error, cost, class");
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> pts;
  std::size_t above = 0, total = 0;
  double ymax = def.scatter_max_error_m;
  if (!(ymax > 0)) {  // fit the data: largest error + 10 %, on a 0.1 m step
    double emax = 0.0;
    for (std::size_t r = 0; r < csv.rows.size(); ++r)
      if (const auto e = csv.num(r, ce); e && std::isfinite(*e)) emax = std::max(emax, *e);
    ymax = std::max(1.5 * def.correct_radius_m, std::ceil(emax * 1.1 * 10.0 - 1e-9) / 10.0);
  }
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto e = csv.num(r, ce), c = csv.num(r, cc);
    if (!e || !c) continue;
    auto& p = pts[csv.str(r, ck)];
    p.first.push_back(*c);
    p.second.push_back(std::min(*e, ymax * 0.995));
    above += *e > ymax ? 1 : 0;
    ++total;
  }
  Figure f(def.width, def.height, "Prediction error vs cost",
           std::to_string(total) +
               " predictions at first confirmation, within 3 m of the robot; classes in the strict reading, "
               "Self its own class" +
               (above ? "; " + std::to_string(above) + " with error > " + draw::fmt(ymax, 1) +
                            " m drawn at the top"
                      : std::string()));
  const Axes a =
      f.axes(cv::Rect(20, f.top(), def.width - 40, def.height - f.top() - 10), 0.0, 1.05, 0.0, ymax);
  f.frame(a, "prediction cost (1 = occupied now)", "prediction error (m)", plot::nice_ticks(0, 1.0, 10),
          plot::nice_ticks(0, ymax, 6));
  // Shade the correct region, then draw classes with the key one (unseen) on top.
  {
    const auto p0 = a.px(a.x0, def.correct_radius_m), p1 = a.px(a.x1, 0.0);
    cv::Mat roi = f.mat()(cv::Rect(cv::Point(a.area.x + 1, static_cast<int>(p0.y)),
                                   cv::Point(a.area.br().x - 1, static_cast<int>(p1.y) - 1)));
    cv::Mat tint(roi.size(), roi.type(), draw::rgb(44, 160, 44));
    cv::addWeighted(tint, 0.05, roi, 0.95, 0, roi);
  }
  std::vector<LegendItem> legend;
  for (const std::string cls : {"incorrect", "obstacle", "agent", "unseen"}) {
    auto it = pts.find(cls);
    if (it == pts.end()) continue;
    plot::scatter(f.mat(), a, it->second.first, it->second.second, plot::class_colour(cls), 5.0, 0.45);
  }
  for (const auto& cls : kClasses) {
    auto it = pts.find(cls);
    legend.push_back({with_count(plot::class_label(cls), it == pts.end() ? 0 : it->second.first.size()),
                      plot::class_colour(cls), Marker::Dot});
  }
  for (const auto& [cls, p] : pts)
    if (std::find(kClasses.begin(), kClasses.end(), cls) == kClasses.end()) {
      plot::scatter(f.mat(), a, p.first, p.second, plot::class_colour(cls), 5.0, 0.45);
      legend.push_back({with_count(cls, p.first.size()), plot::class_colour(cls), Marker::Dot});
    }
  plot::hline(f.mat(), a, def.correct_radius_m, kInk, 2, true);
  draw::text(f.mat(), draw::fmt(def.correct_radius_m, 1) + " m: correct below, incorrect above",
             {a.area.x + 14.0, a.px(0, def.correct_radius_m).y - 10}, 0.6, kInk, 1);
  legend.push_back({draw::fmt(def.correct_radius_m, 1) + " m error margin", kInk, Marker::Dashed});
  std::vector<cv::Point2d> drawn;  // the legend goes where it hides the fewest points
  for (const auto& [cls, p] : pts)
    for (std::size_t i = 0; i < p.first.size() && i < p.second.size(); ++i)
      drawn.push_back(a.px(p.first[i], p.second[i]));
  f.legend_avoiding(a, legend, drawn);
  save(f, dir / "plots" / "scatter.png", out);
}

/// Pixels of a bar from 0 to `height` centred at `xc` (its top edge, its label just above, its inside every
/// 8 px): what a legend should not cover.
void bar_points(const Axes& a, double xc, double width, double height, std::vector<cv::Point2d>& out) {
  const cv::Point2d lo = a.px(xc - width / 2, 0), hi = a.px(xc + width / 2, height);
  for (double x = lo.x; x <= hi.x + 1e-9; x += std::max(1.0, std::min(8.0, hi.x - lo.x)))
    for (double y = hi.y - 14; y <= lo.y; y += 8) out.push_back({x, y});
}

void plot_cost_bins(const fs::path& dir, const PlotDef& def, std::vector<std::string>& out) {
  const auto csv = data::read_csv((dir / "cost_bins.csv").string());
  const int cs = csv.col("sampling"), ck = csv.col("class"), c0 = csv.col("cost_min"),
            c1 = csv.col("cost_max"), cm = csv.col("mean_error_m"), cn = csv.col("count");
  if (ck < 0 || c0 < 0 || cm < 0)
    throw std::runtime_error("cost_bins.csv: needs class, cost_min, mean_error_m");
  struct Bin {
    double lo, hi, err;
    long n;
  };
  std::map<std::string, std::vector<Bin>> bins;
  double ymax = 0.0;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    if (cs >= 0 && csv.str(r, cs) != "first") continue;
    const auto lo = csv.num(r, c0), e = csv.num(r, cm);
    if (!lo || !e) continue;
    const double hi = csv.num(r, c1).value_or(*lo + 0.1);
    bins[csv.str(r, ck)].push_back({*lo, hi, *e, static_cast<long>(csv.num(r, cn).value_or(0))});
    ymax = std::max(ymax, *e);
  }
  Figure f(def.width, def.height, "Mean prediction error per cost bin",
           "mean distance from a prediction to the nearest entity, per class (strict reading, Self its own "
           "class); "
           "bars labelled with their count");
  const auto yt = plot::nice_ticks(0, std::max(0.1, ymax * 1.15), 6);
  const Axes a =
      f.axes(cv::Rect(20, f.top(), def.width - 40, def.height - f.top() - 10), 0.0, 1.0, 0.0, yt.back());
  f.frame(a, "prediction cost bin", "mean error (m)", plot::nice_ticks(0, 1.0, 10), yt);
  std::vector<std::string> present;
  for (const auto& c : kClasses)
    if (bins.count(c)) present.push_back(c);
  for (const auto& [c, v] : bins)
    if (std::find(present.begin(), present.end(), c) == present.end()) present.push_back(c);
  const double group = 0.08;  // of a 0.1 bin
  std::vector<LegendItem> legend;
  std::vector<cv::Point2d> drawn;  // bars and their count labels, for the legend to avoid
  for (std::size_t k = 0; k < present.size(); ++k) {
    const auto& cls = present[k];
    const double w = group / static_cast<double>(present.size());
    for (const auto& b : bins[cls]) {
      const double xc = 0.5 * (b.lo + b.hi) - group / 2 + w * (k + 0.5);
      plot::bar(f.mat(), a, xc, w * 0.92, 0.0, b.err, plot::class_colour(cls));
      bar_points(a, xc, w * 0.92, b.err, drawn);
      if (b.n > 0)
        draw::text(f.mat(), std::to_string(b.n), {a.px(xc, b.err).x, a.px(xc, b.err).y - 6}, 0.38,
                   draw::rgb(90, 96, 106), 1, draw::Align::Center);
    }
    legend.push_back({plot::class_label(cls), plot::class_colour(cls), Marker::Box});
  }
  if (def.correct_radius_m < yt.back()) {
    plot::hline(f.mat(), a, def.correct_radius_m, kInk, 2, true);
    legend.push_back({draw::fmt(def.correct_radius_m, 1) + " m error margin", kInk, Marker::Dashed});
  }
  f.legend_avoiding(a, legend, drawn);
  save(f, dir / "plots" / "cost_bins.png", out);
}

void plot_bands(const fs::path& dir, const data::Json& s, const PlotDef& def, std::vector<std::string>& out) {
  const data::Json* bands = data::paper_reading(s).get("bands");
  if (!bands || bands->type != data::Json::Type::Array) return;
  // The paper's bars only for the paper's scenario (by name or file) where our bands are the paper's
  // (six of 0.5 m up to 3 m; eval: section), as in table.md (eval::paper_comparable).
  bool paper_layout = is_paper_scenario(s.string("scenario_name"), s.string("scenario")) &&
                      bands->arr.size() == paper_table1().size();
  for (std::size_t b = 0; paper_layout && b < bands->arr.size(); ++b)
    paper_layout =
        std::fabs(bands->arr[b].number("min_m").value_or(-1) - paper_table1()[b].min_m) < 1e-6 &&
        std::fabs(bands->arr[b].number("max_m").value_or(-1) - (paper_table1()[b].min_m + 0.5)) < 1e-6;
  // Which reading the bars are: the paper table's (Self excluded, location) unless the summary predates it.
  const std::string reading =
      s.get("paper_table")
          ? "first confirmation, Self excluded, location reading; " +
                (s.number("seeds") ? draw::fmt(*s.number("seeds"), 0) : std::string("?")) + " seeds"
          : "first confirmation, strict reading, Self included";
  Figure f(def.width, def.height,
           paper_layout ? "Predictions by distance from the robot: ours beside the paper's Table 1"
                        : "Predictions by distance from the robot",
           paper_layout ? "share of each class per 0.5 m band (each bar sums to 100 %; " + reading +
                              "); paper bars are lighter"
                        : "share of each class per distance band (each bar sums to 100 %; " + reading + ")");
  const std::size_t nb = paper_layout ? paper_table1().size() : bands->arr.size();
  const Axes a = f.axes(cv::Rect(20, f.top(), def.width - 360, def.height - f.top() - 10), -0.5,
                        static_cast<double>(nb) - 0.5, 0.0, 100.0);
  std::vector<double> xt;
  std::vector<std::string> xl;
  for (std::size_t b = 0; b < nb; ++b) {
    xt.push_back(static_cast<double>(b));
    const double lo = bands->arr[b].number("min_m").value_or(0.5 * b);
    const double hi = bands->arr[b].number("max_m").value_or(lo + 0.5);
    xl.push_back(draw::fmt(lo, 1) + "-" + draw::fmt(hi, 1) + " m");
  }
  f.frame(a, "distance from the robot", "share of predictions (%)", xt, plot::nice_ticks(0, 100, 5), xl);
  const double w = 0.36;
  for (std::size_t b = 0; b < nb; ++b) {
    const double x = static_cast<double>(b);
    // Ours.
    if (b < bands->arr.size()) {
      const auto& j = bands->arr[b];
      double y = 0;
      for (const auto& cls : kClasses) {
        const double v = j.number(cls + "_pct").value_or(0.0);
        plot::bar(f.mat(), a, x - w / 2 - 0.02, w, y, y + v, plot::class_colour(cls), false);
        y += v;
      }
      const auto n = j.number("count").value_or(0);
      draw::text(f.mat(), "ours", {a.px(x - w / 2 - 0.02, 0).x, a.px(0, 100).y - 24}, 0.52, kInk, 1,
                 draw::Align::Center);
      draw::text(f.mat(), "n=" + draw::fmt(n, 0), {a.px(x - w / 2 - 0.02, 0).x, a.px(0, 100).y - 6}, 0.45,
                 draw::rgb(90, 96, 106), 1, draw::Align::Center);
    }
    if (paper_layout && b < paper_table1().size()) {
      const auto& p = paper_table1()[b];
      const double vals[4] = {p.agent, p.obstacle, p.incorrect, p.unseen};
      double y = 0;
      for (int k = 0; k < 4; ++k) {
        plot::bar(f.mat(), a, x + w / 2 + 0.02, w, y, y + vals[k],
                  draw::mix(plot::class_colour(kClasses[static_cast<std::size_t>(k)]),
                            cv::Scalar(255, 255, 255), 0.5),
                  false);
        y += vals[k];
      }
      draw::text(f.mat(), "paper", {a.px(x + w / 2 + 0.02, 0).x, a.px(0, 100).y - 24}, 0.52, kInk, 1,
                 draw::Align::Center);
    }
  }
  // Legend to the right of the axes.
  Axes side = a;
  side.area = cv::Rect(a.area.br().x + 10, a.area.y, 330, a.area.height);
  std::vector<LegendItem> items;
  for (const auto& cls : kClasses)
    items.push_back({plot::class_label(cls) + ", ours", plot::class_colour(cls)});
  if (paper_layout)
    for (const auto& cls : kClasses)
      items.push_back({plot::class_label(cls) + ", paper",
                       draw::mix(plot::class_colour(cls), cv::Scalar(255, 255, 255), 0.5)});
  f.legend(side, items, false, true);
  save(f, dir / "plots" / "bands.png", out);
}

void plot_lead_time(const fs::path& dir, const data::Json& s, const PlotDef& def,
                    std::vector<std::string>& out) {
  struct H {
    double lo, hi, n;
  };
  std::vector<H> hist;
  double median = -1;
  double count = 0, censored = 0;
  if (fs::exists(dir / "lead_times.csv")) {
    const auto csv = data::read_csv((dir / "lead_times.csv").string());
    int c = csv.col("lead_time_s");
    if (c < 0) c = csv.col("lead_time");
    std::vector<double> v;
    for (std::size_t r = 0; r < csv.rows.size(); ++r)
      if (auto x = csv.num(r, c)) v.push_back(*x);
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      median = v[v.size() / 2];
      count = static_cast<double>(v.size());
      const int nb = static_cast<int>(std::floor(v.back() / 0.5)) + 1;
      for (int i = 0; i < nb; ++i) hist.push_back({i * 0.5, (i + 1) * 0.5, 0});
      for (double x : v)
        hist[static_cast<std::size_t>(std::clamp(static_cast<int>(x / 0.5), 0, nb - 1))].n += 1;
    }
  }
  if (hist.empty()) {
    const data::Json* lt = s.get("lead_time_s");
    if (!lt || !lt->is_object()) return;
    median = lt->number("median").value_or(-1);
    count = lt->number("count").value_or(0);
    censored = lt->number("censored").value_or(0);
    const data::Json* h = lt->get("histogram");
    if (h && h->type == data::Json::Type::Array)
      for (const auto& b : h->arr)
        hist.push_back(
            {b.number("min_s").value_or(0), b.number("max_s").value_or(0), b.number("count").value_or(0)});
  }
  // Lump the sparse tail (beyond 99 % of the entities) into one last bar so the body stays readable.
  double tail_from = -1;
  {
    double total = 0, acc = 0;
    for (const auto& b : hist) total += b.n;
    for (std::size_t i = 0; i < hist.size(); ++i) {
      acc += hist[i].n;
      if (acc >= 0.99 * total && i + 2 < hist.size()) {
        double rest = 0;
        for (std::size_t k = i + 1; k < hist.size(); ++k) rest += hist[k].n;
        tail_from = hist[i + 1].lo;
        hist.resize(i + 2);
        hist.back().n = rest;
        break;
      }
    }
  }
  double xmax = 1.0, ymax = 1.0;
  for (const auto& b : hist) {
    xmax = std::max(xmax, b.hi);
    ymax = std::max(ymax, b.n);
  }
  Figure f(def.width, def.height,
           "Lead time: how long before the LiDAR first sees a hidden entity it was predicted",
           draw::fmt(count, 0) + " hidden obstacles/people predicted within 0.4 m before first sight" +
               (censored > 0 ? ", " + draw::fmt(censored, 0) + " never seen by the LiDAR (censored)"
                             : std::string()));
  const auto yt = plot::nice_ticks(0, ymax * 1.1, 6);
  const Axes a =
      f.axes(cv::Rect(20, f.top(), def.width - 40, def.height - f.top() - 10), 0.0, xmax, 0.0, yt.back());
  f.frame(a, "lead time (s)", "hidden entities", plot::nice_ticks(0, xmax, 10), yt);
  std::vector<cv::Point2d> drawn;  // bars and labels, for the legend to avoid
  for (const auto& b : hist) {
    plot::bar(f.mat(), a, 0.5 * (b.lo + b.hi), (b.hi - b.lo) * 0.94, 0, b.n, plot::class_colour("unseen"));
    bar_points(a, 0.5 * (b.lo + b.hi), (b.hi - b.lo) * 0.94, b.n, drawn);
  }
  if (tail_from >= 0 && !hist.empty()) {
    const auto& b = hist.back();
    const auto p = a.px(0.5 * (b.lo + b.hi), b.n);
    draw::text(f.mat(), ">= " + draw::fmt(tail_from, 1) + " s: " + draw::fmt(b.n, 0), {p.x, p.y - 10}, 0.55,
               kInk, 1, draw::Align::Center);
  }
  std::vector<LegendItem> legend = {{"lead time, 0.5 s bins", plot::class_colour("unseen"), Marker::Box}};
  if (median >= 0) {
    const auto p0 = a.px(median, 0), p1 = a.px(median, yt.back());
    draw::dashed(f.mat(), {p0, p1}, false, kInk, 2, 12, 8);
    draw::text(f.mat(), "median " + draw::fmt(median, 2) + " s", {p1.x + 10, p1.y + 28}, 0.65, kInk, 1);
    for (double dx = 0; dx <= 160; dx += 8) drawn.push_back({p1.x + 10 + dx, p1.y + 20});  // the label
    legend.push_back({"median", kInk, Marker::Dashed});
  }
  if (hist.empty())
    draw::text(f.mat(), "no hidden entity was predicted before first sight",
               {a.area.x + a.area.width / 2.0, a.area.y + a.area.height / 2.0}, 0.8, kInk, 1,
               draw::Align::Center);
  f.legend_avoiding(a, legend, drawn);
  save(f, dir / "plots" / "lead_time.png", out);
}

void plot_ablations(const fs::path& dir, const data::Json& s, const PlotDef& def,
                    std::vector<std::string>& out) {
  const data::Json* ab = s.get("ablations");
  if (!ab || !ab->is_object() || ab->obj.empty()) return;
  struct Row {
    std::string name;
    double incorrect, recall, unseen, ap = NAN;
  };
  std::vector<Row> rows;
  // The full predictor is the batch's headline; ablations.* are the variants.
  // Shares in the paper table's reading (Self excluded, location reading) when the summary has them.
  if (!ab->get("full")) {
    const data::Json& t = data::paper_reading(s);
    rows.push_back({"full", t.number("incorrect_pct").value_or(NAN), s.number("hidden_recall").value_or(NAN),
                    t.number("unseen_pct").value_or(NAN)});
  }
  for (const auto& [name, j] : ab->obj) {
    // The reaction oracles bound the method, they ablate nothing (hidden recall 1 by construction,
    // eval/README 10): the report's occupancy table has them.
    if (name.rfind("reaction_oracle", 0) == 0) continue;
    const bool paper = j.number("paper_incorrect_pct").has_value();
    rows.push_back({name, j.number(paper ? "paper_incorrect_pct" : "incorrect_pct").value_or(NAN),
                    j.number("hidden_recall").value_or(NAN),
                    j.number(paper ? "paper_unseen_pct" : "unseen_pct").value_or(NAN)});
  }
  // Hidden-space AP (eval/README.md section 10), the comparison across variants that a variant cannot win
  // by predicting little or everywhere (unlike an incorrect share alone or an unmatched recall).
  const data::Json* occ = s.get("occupancy");
  for (auto& r : rows)
    if (const data::Json* o = occ ? occ->get(r.name) : nullptr) r.ap = o->number("ap").value_or(NAN);
  const data::Json* prior = occ ? occ->get("prior") : nullptr;
  const double prior_ap = prior ? prior->number("ap").value_or(NAN) : NAN;
  Figure f(def.width, def.height, "Ablations: what each stage contributes",
           "same seeds and frames; incorrect: first confirmation, Self excluded; AP: occupancy of the hidden "
           "space; lidar_only = the LiDAR memory");
  const int half = (def.width - 40) / 2;
  const int n = static_cast<int>(rows.size());
  auto panel = [&](int x, const std::string& title, const std::string& ylabel, double ymax, auto get,
                   const cv::Scalar& col, int decimals) {
    const auto yt = plot::nice_ticks(0, ymax, 5);
    const Axes a = f.axes(cv::Rect(x, f.top() + 10, half, def.height - f.top() - 10 - 60), -0.6, n - 0.4, 0.0,
                          yt.back());
    std::vector<double> xt;
    std::vector<std::string> xl;
    for (int i = 0; i < n; ++i) {
      xt.push_back(i);
      xl.push_back("");
    }
    f.frame(a, "", ylabel, xt, yt, xl, title);
    for (int i = 0; i < n; ++i) {
      const double v = get(rows[static_cast<std::size_t>(i)]);
      const auto base = a.px(i, 0);
      // Variant names, rotated would be nicer; two lines of small text fit 7 variants.
      draw::text(f.mat(), rows[static_cast<std::size_t>(i)].name, {base.x, base.y + 58.0 + (i % 2) * 22.0},
                 0.5, kInk, 1, draw::Align::Center);
      if (!std::isfinite(v)) {
        draw::text(f.mat(), "n/a", {base.x, base.y - 10}, 0.5, kInk, 1, draw::Align::Center);
        continue;
      }
      const cv::Scalar c = i == 0 ? col : draw::mix(col, cv::Scalar(255, 255, 255), 0.35);
      plot::bar(f.mat(), a, i, 0.62, 0, v, c);
      draw::text(f.mat(), draw::fmt(v, decimals), {base.x, a.px(i, v).y - 8}, 0.55, kInk, 1,
                 draw::Align::Center);
    }
  };
  double imax = 1, amax = 0.01;
  for (const auto& r : rows) {
    if (std::isfinite(r.incorrect)) imax = std::max(imax, r.incorrect * 1.15);
    if (std::isfinite(r.ap)) amax = std::max(amax, r.ap * 1.15);
  }
  panel(
      20, "Incorrect predictions (error > 0.4 m)", "incorrect (%)", imax,
      [](const Row& r) { return r.incorrect; }, plot::class_colour("incorrect"), 1);
  panel(
      20 + half,
      "Hidden-space AP" +
          (std::isfinite(prior_ap) ? " (dashed: the prior, " + draw::fmt(prior_ap, 3) + ")" : std::string()),
      "average precision", std::min(1.0, amax), [](const Row& r) { return r.ap; },
      plot::class_colour("unseen"), 3);
  if (std::isfinite(prior_ap)) {  // the base rate: what a constant guess scores
    const Axes a = f.axes(cv::Rect(20 + half, f.top() + 10, half, def.height - f.top() - 10 - 60), -0.6,
                          n - 0.4, 0.0, plot::nice_ticks(0, std::min(1.0, amax), 5).back());
    plot::hline(f.mat(), a, prior_ap, kInk, 2, true);
  }
  save(f, dir / "plots" / "ablations.png", out);
}

}  // namespace

std::vector<std::string> write_batch_plots(const std::string& dir_s, const PlotDef& def) {
  const fs::path dir(dir_s);
  const bool any = fs::exists(dir / "summary.json") || fs::exists(dir / "scatter.csv") ||
                   fs::exists(dir / "cost_bins.csv");
  if (!any) throw std::runtime_error(dir_s + ": no batch outputs (summary.json, scatter.csv, cost_bins.csv)");
  fs::create_directories(dir / "plots");
  std::vector<std::string> out;
  // A plot whose input is gone is removed, not left from an earlier run for the report to embed.
  const auto drop = [&](const char* png) {
    std::error_code ec;
    fs::remove(dir / "plots" / png, ec);
  };
  if (fs::exists(dir / "scatter.csv"))
    plot_scatter(dir, def, out);
  else
    drop("scatter.png");
  if (fs::exists(dir / "cost_bins.csv"))
    plot_cost_bins(dir, def, out);
  else
    drop("cost_bins.png");
  if (fs::exists(dir / "summary.json")) {
    const auto s = data::read_json((dir / "summary.json").string());
    plot_bands(dir, s, def, out);
    plot_lead_time(dir, s, def, out);
    plot_ablations(dir, s, def, out);
  }
  return out;
}

}  // namespace crowdsight::eval

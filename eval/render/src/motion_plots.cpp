#include <crowdsight/eval/motion_plots.hpp>
#include <crowdsight/sim/atomic_file.hpp>

#include "plot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>

namespace crowdsight::eval {

namespace fs = std::filesystem;

namespace {

struct Range {
  double lo, hi;
  int bins;
};
const Range kRanges[] = {{0.0, 2.5, 50}, {0.0, 90.0, 45}, {0.0, 4.0, 40}, {0.0, 3.0, 30}};

const cv::Scalar kColours[] = {{200, 110, 30}, {40, 140, 240}, {60, 170, 60},
                               {160, 60, 160}, {40, 40, 200},  {120, 120, 120}};

void polyline(cv::Mat& img, const plot::Axes& a, const Range& r, const std::vector<double>& h,
              const cv::Scalar& c, int thickness) {
  const double w = (r.hi - r.lo) / r.bins;
  std::vector<cv::Point> pts;
  for (std::size_t b = 0; b < h.size(); ++b) {
    const double x0 = r.lo + w * static_cast<double>(b), x1 = x0 + w, y = h[b] / w;  // density
    const cv::Point2d p0 = a.px(x0, y), p1 = a.px(x1, y);
    pts.emplace_back(cvRound(p0.x), cvRound(p0.y));
    pts.emplace_back(cvRound(p1.x), cvRound(p1.y));
  }
  cv::polylines(img, pts, false, c, thickness, cv::LINE_AA);
}

}  // namespace

std::vector<std::string> write_walker_plots(const std::string& dir, const WalkerCheckResult& r,
                                            const std::string& table_md) {
  std::vector<std::string> out;
  fs::create_directories(fs::path(dir) / "plots");
  const auto& metrics = motion_metrics();
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>crowdsight walkers</title>"
      "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}img{width:100%}"
      "pre{background:#f4f4f4;padding:8px;overflow:auto}</style></head><body>"
      "<h1>Walkers against recorded people (" +
      r.dataset_name + ")</h1><pre>";
  for (const char c : table_md)
    html += c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  html += "</pre>";
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    const Range& rg = kRanges[k];
    std::vector<std::vector<double>> hs;
    hs.push_back(histogram(metric_samples(r.real, k), rg.lo, rg.hi, rg.bins));
    for (const auto& row : r.rows)
      hs.push_back(histogram(metric_samples(row.samples, k), rg.lo, rg.hi, rg.bins));
    double ymax = 0;
    const double w = (rg.hi - rg.lo) / rg.bins;
    for (const auto& h : hs)
      for (double v : h) ymax = std::max(ymax, v / w);
    ymax = ymax > 0 ? ymax * 1.1 : 1.0;
    plot::Figure f(1600, 900, std::string("Distribution of ") + metrics[k].label,
                   "black: " + r.dataset_name + " (recorded); colours: simulated scenario/model");
    const auto yt = plot::nice_ticks(0, ymax, 6);
    const plot::Axes a =
        f.axes(cv::Rect(20, f.top(), 1560, 900 - f.top() - 10), rg.lo, rg.hi, 0.0, std::max(ymax, yt.back()));
    f.frame(a, std::string(metrics[k].label) + " (" + metrics[k].unit + ")",
            std::string("density (1/") + metrics[k].unit + ")", plot::nice_ticks(rg.lo, rg.hi, 10), yt);
    std::vector<plot::LegendItem> legend{
        {r.dataset_name + " (n=" + std::to_string(metric_samples(r.real, k).size()) + ")",
         cv::Scalar(0, 0, 0), plot::Marker::Line}};
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      const cv::Scalar c = kColours[i % (sizeof kColours / sizeof kColours[0])];
      polyline(f.mat(), a, rg, hs[i + 1], c, 3);
      legend.push_back(
          {r.rows[i].scenario + " / " + r.rows[i].model + " (KS " +
               [&] {
                 char b[16];
                 std::snprintf(b, sizeof b, "%.2f",
                               ks_statistic(metric_samples(r.rows[i].samples, k), metric_samples(r.real, k)));
                 return std::string(b);
               }() +
               ")",
           c, plot::Marker::Line});
    }
    polyline(f.mat(), a, rg, hs[0], cv::Scalar(0, 0, 0), 4);
    f.legend(a, legend, true, true);
    const fs::path png = fs::path(dir) / "plots" / (std::string("walkers_") + metrics[k].key + ".png");
    std::vector<unsigned char> buf;
    cv::imencode(".png", f.mat(), buf, {cv::IMWRITE_PNG_COMPRESSION, 6});
    sim::write_file_atomic(png.string(), std::string(buf.begin(), buf.end()));
    out.push_back(png.string());
    html += "<h2>" + std::string(metrics[k].label) + "</h2><img src=\"plots/walkers_" + metrics[k].key +
            ".png\">";
  }
  html += "</body></html>\n";
  sim::write_file_atomic((fs::path(dir) / "report.html").string(), html);
  return out;
}

}  // namespace crowdsight::eval

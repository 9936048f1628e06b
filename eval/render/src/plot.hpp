// A small OpenCV plotting module for the batch figures: a figure with a title, axes with nice ticks,
// grid, axis labels with units, scatter/bars/lines and a legend. Deterministic pixels.
#pragma once

#include "render_draw.hpp"

#include <string>
#include <vector>

namespace crowdsight::eval::plot {

/// Tick positions covering [lo, hi] with a 1/2/5 x 10^k step, about n of them.
std::vector<double> nice_ticks(double lo, double hi, int n = 6);
/// Decimals needed to print ticks of this step.
int tick_decimals(double step);

struct Axes {
  cv::Rect area;  ///< plot area in pixels (inside the axis lines)
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  cv::Point2d px(double x, double y) const {
    return {area.x + (x - x0) / (x1 - x0) * area.width, area.y + (y1 - y) / (y1 - y0) * area.height};
  }
};

enum class Marker { Dot, Box, Line, Dashed };
struct LegendItem {
  std::string label;
  cv::Scalar colour;
  Marker marker = Marker::Box;
};

/// A white figure with a title (and optional subtitle) at the top.
class Figure {
 public:
  Figure(int width, int height, const std::string& title, const std::string& subtitle = "");
  cv::Mat& mat() { return img_; }
  /// Axes occupying `outer` (pixels, including room for tick labels and axis labels).
  Axes axes(cv::Rect outer, double x0, double x1, double y0, double y1) const;
  /// Axis lines, grid, numeric ticks and labels. Pass custom x tick labels to label categories.
  void frame(const Axes& a, const std::string& xlabel, const std::string& ylabel,
             const std::vector<double>& xticks, const std::vector<double>& yticks,
             const std::vector<std::string>& xtick_labels = {}, const std::string& panel_title = "");
  void legend(const Axes& a, const std::vector<LegendItem>& items, bool right = true, bool top = true);
  /// The legend in the corner of the axes where its box covers the fewest of `avoid` (pixels: the data
  /// drawn); ties go top right, top left, bottom right, bottom left.
  void legend_avoiding(const Axes& a, const std::vector<LegendItem>& items,
                       const std::vector<cv::Point2d>& avoid);
  /// Free space below the title.
  int top() const { return top_; }

 private:
  cv::Mat img_;
  int top_ = 0;
};

/// Translucent dots (radius px) accumulated in one pass: overlapping points darken.
void scatter(cv::Mat& img, const Axes& a, const std::vector<double>& xs, const std::vector<double>& ys,
             const cv::Scalar& colour, double radius, double alpha);
void bar(cv::Mat& img, const Axes& a, double xc, double width, double ybot, double ytop,
         const cv::Scalar& colour, bool outline = true);
void hline(cv::Mat& img, const Axes& a, double y, const cv::Scalar& colour, int thickness, bool dashed);

/// The colour of a prediction class, by name (agent, obstacle, incorrect, unseen; others grey).
cv::Scalar class_colour(const std::string& cls);
/// "unseen" -> "Unseen (occluded)" etc.
std::string class_label(const std::string& cls);

}  // namespace crowdsight::eval::plot

// Internal drawing helpers shared by the episode renderer and the plots: sub-pixel anti-aliased
// primitives, dashed lines, translucent fills restricted to their bounding box, text with a halo,
// and the cost colour ramp. Everything is deterministic (no randomness, no threads).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace crowdsight::eval::draw {

/// Fixed-point bits used for every cv drawing call (1/16 px precision).
inline constexpr int kShift = 4;
inline constexpr double kScale = 16.0;

inline cv::Point fx(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

/// BGR from 8-bit RGB, so palettes read like every colour picker.
inline cv::Scalar rgb(int r, int g, int b) {
  return cv::Scalar(b, g, r);
}

/// Mix `a` towards `b` by t in [0, 1].
cv::Scalar mix(const cv::Scalar& a, const cv::Scalar& b, double t);

/// The cost ramp: t in [0, 1] (0 = lowest cost) -> colour (light orange .. dark red).
cv::Scalar cost_colour(double t);

void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness);
void circle(cv::Mat& img, cv::Point2d c, double r, const cv::Scalar& col, int thickness);  // -1 = filled
void polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed, const cv::Scalar& c,
              int thickness);
void fill_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& c);
/// Dashed polyline: `dash` px on, `gap` px off, measured along the path.
void dashed(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed, const cv::Scalar& c,
            int thickness, double dash = 10.0, double gap = 7.0);
/// Translucent fill of a polygon: only the polygon's bounding box is blended.
void blend_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& c, double alpha);
/// Polygon filled with diagonal hatching lines (spacing px) over a base colour.
void hatch_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& base,
                const cv::Scalar& hatch, double spacing);

/// The robot's goal as every figure draws it: a ring of radius r (px) with a cross, on a white halo.
void goal_marker(cv::Mat& img, cv::Point2d c, double r, const cv::Scalar& col);

/// Ellipse outline points for centre c (px), semi-axes a, b (px) and rotation `angle` (rad, image frame).
std::vector<cv::Point2d> ellipse_points(cv::Point2d c, double a, double b, double angle, int n = 72);
/// Circle outline points.
std::vector<cv::Point2d> circle_points(cv::Point2d c, double r, int n = 48);

enum class Align { Left, Center, Right };
/// Text with its baseline at `org.y`; returns the text's size. Hershey simplex (or duplex when bold).
cv::Size text(cv::Mat& img, const std::string& s, cv::Point2d org, double scale, const cv::Scalar& c,
              int thickness = 1, Align align = Align::Left, bool bold = false);
cv::Size text_size(const std::string& s, double scale, int thickness = 1, bool bold = false);
/// Text drawn over a filled box (padding px) for legibility over busy maps.
void text_box(cv::Mat& img, const std::string& s, cv::Point2d org, double scale, const cv::Scalar& c,
              const cv::Scalar& bg, int thickness = 1, int pad = 6, bool bold = false);
/// Text rotated by 90 degrees counter-clockwise, centred on `centre` (y axis labels).
void text_vertical(cv::Mat& img, const std::string& s, cv::Point2d centre, double scale, const cv::Scalar& c,
                   int thickness = 1);

/// Format with a fixed number of decimals.
std::string fmt(double v, int decimals);

}  // namespace crowdsight::eval::draw

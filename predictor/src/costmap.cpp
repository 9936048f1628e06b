#include <crowdsight/predictor/costmap.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace crowdsight::predictor {

std::uint8_t value_to_cost(double v, double lethal_value) {
  if (!(v > 0.0)) return kCostFree;  // also NaN
  if (v >= lethal_value) return kCostLethal;
  return static_cast<std::uint8_t>(std::clamp(std::lround(v * 252.0), 0L, 252L));
}

void rasterize_into(std::span<const Prediction> predictions, const CostmapDef& def, Costmap& map) {
  if (def.width <= 0 || def.height <= 0 || !(def.resolution > 0.0) || !std::isfinite(def.origin_x) ||
      !std::isfinite(def.origin_y))
    throw std::invalid_argument("costmap: width, height and resolution must be positive, origin finite");
  map.def = def;
  const auto n = static_cast<std::size_t>(def.width) * static_cast<std::size_t>(def.height);
  map.cells.assign(n, def.fill);
  // value_to_cost is monotone, so the cost of the max value is the max of the costs: write bytes
  // directly. A cell keeps `fill` until a prediction first reaches it.
  thread_local std::vector<char> touched;
  touched.assign(n, 0);
  for (const Prediction& p : predictions) {
    if (!p.mean.allFinite() || !p.cov.allFinite() || !std::isfinite(p.cost)) continue;
    const Eigen::Matrix2d cov = 0.5 * (p.cov + p.cov.transpose());
    const Eigen::LLT<Eigen::Matrix2d> llt(cov);
    if (llt.info() != Eigen::Success) continue;
    const Eigen::Matrix2d info = llt.solve(Eigen::Matrix2d::Identity());
    // Axis-aligned bounding box of the cutoff ellipse: half-extent k * sqrt(cov_ii).
    const double k = def.cutoff_sigma;
    const double hx = k * std::sqrt(cov(0, 0)), hy = k * std::sqrt(cov(1, 1));
    // Clamp in double before converting: a far-away or huge prediction must not overflow int.
    const double fc0 = std::floor((p.mean.x() - hx - def.origin_x) / def.resolution);
    const double fc1 = std::floor((p.mean.x() + hx - def.origin_x) / def.resolution);
    const double fr0 = std::floor((p.mean.y() - hy - def.origin_y) / def.resolution);
    const double fr1 = std::floor((p.mean.y() + hy - def.origin_y) / def.resolution);
    if (!(fc1 >= 0.0 && fr1 >= 0.0 && fc0 < def.width && fr0 < def.height)) continue;  // also NaN
    const int c0 = static_cast<int>(std::max(fc0, 0.0));
    const int c1 = static_cast<int>(std::min(fc1, def.width - 1.0));
    const int r0 = static_cast<int>(std::max(fr0, 0.0));
    const int r1 = static_cast<int>(std::min(fr1, def.height - 1.0));
    const double cost = std::clamp(p.cost, 0.0, 1.0);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Eigen::Vector2d centre(def.origin_x + (c + 0.5) * def.resolution,
                                     def.origin_y + (r + 0.5) * def.resolution);
        const Eigen::Vector2d d = centre - p.mean;
        const double m2 = d.dot(info * d);
        if (m2 > k * k) continue;
        const std::size_t i =
            static_cast<std::size_t>(r) * static_cast<std::size_t>(def.width) + static_cast<std::size_t>(c);
        const std::uint8_t v = value_to_cost(cost * std::exp(-0.5 * m2), def.lethal_value);
        map.cells[i] = touched[i] ? std::max(map.cells[i], v) : v;
        touched[i] = 1;
      }
    }
  }
}

Costmap rasterize(std::span<const Prediction> predictions, const CostmapDef& def) {
  Costmap map;
  rasterize_into(predictions, def, map);
  return map;
}

namespace {

void write_atomically(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("costmap: cannot open " + tmp.string() + " for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw std::runtime_error("costmap: failed writing " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("costmap: cannot rename into " + path.string());
  }
}

}  // namespace

void write_map_server(const Costmap& map, const std::string& base) {
  const CostmapDef& d = map.def;
  if (map.cells.size() != static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height) ||
      d.width <= 0)
    throw std::runtime_error("costmap: cells do not match width x height");
  const std::filesystem::path pgm = base + ".pgm", yaml = base + ".yaml";
  std::string img = "P5\n" + std::to_string(d.width) + " " + std::to_string(d.height) + "\n255\n";
  const std::size_t header = img.size();
  img.resize(header + map.cells.size());
  for (int r = 0; r < d.height; ++r) {  // PGM's first row is the top (highest y)
    const auto src = map.cells.begin() + static_cast<std::ptrdiff_t>(r) * d.width;
    std::copy(src, src + d.width,
              img.begin() + static_cast<std::ptrdiff_t>(header) +
                  static_cast<std::ptrdiff_t>(d.height - 1 - r) * d.width);
  }
  std::ostringstream y;
  y << std::setprecision(10);
  y << "image: " << pgm.filename().string() << "\n"
    << "mode: raw\n"
    << "resolution: " << d.resolution << "\n"
    << "origin: [" << d.origin_x << ", " << d.origin_y << ", 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  write_atomically(pgm, img);
  write_atomically(yaml, y.str());
}

}  // namespace crowdsight::predictor

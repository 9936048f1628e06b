#include <crowdsight/predictor/costmap.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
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

double support_confidence(const Prediction& p, const CostmapDef& def) {
  if (!def.support_confidence) return 1.0;
  const double people = static_cast<double>(std::max<std::size_t>(p.supporting_tracks.size(), 1));
  const double frames = static_cast<double>(std::max(p.support_frames, 1));
  const double w = std::isfinite(def.single_support_wrong) ? def.single_support_wrong : 0.0;
  return std::clamp(1.0 - w / std::max(people, std::sqrt(frames)), 0.0, 1.0);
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
    if (!p.confirmed && !def.include_unconfirmed) continue;
    const double es = std::isfinite(def.error_sigma_m) ? std::max(def.error_sigma_m, 0.0) : 0.0;
    Eigen::Matrix2d cov = 0.5 * (p.cov + p.cov.transpose()) + es * es * Eigen::Matrix2d::Identity();
    if (def.draw_spread && p.spread.allFinite()) cov += 0.5 * (p.spread + p.spread.transpose());
    const Eigen::LLT<Eigen::Matrix2d> llt(cov);
    if (llt.info() != Eigen::Success) continue;
    const Eigen::Matrix2d info = llt.solve(Eigen::Matrix2d::Identity());
    // Axis-aligned bounding box of the cutoff ellipse: half-extent k * sqrt(cov_ii).
    const double k = def.cutoff_sigma;
    const double fp = std::isfinite(def.footprint_radius_m) ? std::max(def.footprint_radius_m, 0.0) : 0.0;
    const double hx = fp + k * std::sqrt(cov(0, 0)), hy = fp + k * std::sqrt(cov(1, 1));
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
    const double cost = std::clamp(p.cost, 0.0, 1.0) * support_confidence(p, def);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Eigen::Vector2d centre(def.origin_x + (c + 0.5) * def.resolution,
                                     def.origin_y + (r + 0.5) * def.resolution);
        Eigen::Vector2d d = centre - p.mean;
        if (fp > 0.0) {
          const double len = d.norm();
          d *= len > fp ? 1.0 - fp / len : 0.0;
        }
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

std::int8_t cost_to_occupancy(std::uint8_t cost) {
  if (cost == kCostUnknown) return -1;
  if (cost == kCostLethal) return 100;
  return static_cast<std::int8_t>(std::min(99L, std::lround(cost * 100.0 / 253.0)));
}

namespace {

/// nav2_map_server's reading of a grey level p (negate: 0).
int map_server_value(int p, const MapServerEncoding& enc, bool scale) {
  const double occ = (255.0 - p) / 255.0;
  if (enc.occupied_thresh < occ) return 100;
  if (occ < enc.free_thresh) return 0;
  if (!scale) return -1;
  return static_cast<int>(
      std::rint((occ - enc.free_thresh) / (enc.occupied_thresh - enc.free_thresh) * 100.0));
}

}  // namespace

std::uint8_t occupancy_to_pixel(int occupancy, const MapServerEncoding& enc) {
  const bool scale = std::string(enc.mode) == "scale";
  const int want = occupancy < 0 ? -1 : !scale ? (occupancy >= 50 ? 100 : 0) : std::min(occupancy, 100);
  if (!scale && want < 0) return 205;
  if (!scale) return want == 100 ? 0 : 254;
  // The grey level nearest to the linear inverse that map_server reads back as `want`.
  const double occ = enc.free_thresh + want / 100.0 * (enc.occupied_thresh - enc.free_thresh);
  const int guess = static_cast<int>(std::lround(255.0 * (1.0 - occ)));
  for (int d = 0; d < 256; ++d)
    for (int p : {guess - d, guess + d})
      if (p >= 0 && p <= 255 && map_server_value(p, enc, true) == want) return static_cast<std::uint8_t>(p);
  return static_cast<std::uint8_t>(std::clamp(guess, 0, 255));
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
  const bool unknown = std::find(map.cells.begin(), map.cells.end(), kCostUnknown) != map.cells.end();
  const MapServerEncoding& enc = unknown ? kMapServerTrinary : kMapServerScale;
  std::array<std::uint8_t, 256> grey{};
  for (int c = 0; c < 256; ++c)
    grey[static_cast<std::size_t>(c)] =
        occupancy_to_pixel(cost_to_occupancy(static_cast<std::uint8_t>(c)), enc);
  std::string img = "P5\n" + std::to_string(d.width) + " " + std::to_string(d.height) + "\n255\n";
  const std::size_t header = img.size();
  img.resize(header + map.cells.size());
  for (int r = 0; r < d.height; ++r) {  // PGM's first row is the top (highest y)
    const auto src = map.cells.begin() + static_cast<std::ptrdiff_t>(r) * d.width;
    std::transform(src, src + d.width,
                   img.begin() + static_cast<std::ptrdiff_t>(header) +
                       static_cast<std::ptrdiff_t>(d.height - 1 - r) * d.width,
                   [&grey](std::uint8_t c) { return static_cast<char>(grey[c]); });
  }
  std::ostringstream y;
  y << std::setprecision(10);
  y << "image: " << pgm.filename().string() << "\n"
    << "mode: " << enc.mode << "\n"
    << "resolution: " << d.resolution << "\n"
    << "origin: [" << d.origin_x << ", " << d.origin_y << ", 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << enc.occupied_thresh << "\n"
    << "free_thresh: " << enc.free_thresh << "\n";
  write_atomically(pgm, img);
  write_atomically(yaml, y.str());
}

}  // namespace crowdsight::predictor

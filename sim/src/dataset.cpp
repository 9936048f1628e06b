#include <crowdsight/sim/csv.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace crowdsight::sim {

namespace {

std::ifstream open_or_throw(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(
        Diagnostic{path, 0, "",
                   std::filesystem::exists(path, ec) ? "not a regular file" : "no such file (" + what + ")"});
  std::ifstream in(path);
  if (!in) throw InputError(Diagnostic{path, 0, "", "cannot open file for reading"});
  return in;
}

bool parse_double(const std::string& s, double& out) {
  const std::string t = trim(s);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(out);
}

std::string fmt_num(double v, int prec = 3) {
  std::ostringstream ss;
  ss.precision(prec);
  ss << v;
  return ss.str();
}

/// Sort samples, reject duplicate times.
void finish_tracks(std::map<int, RecordedTrack>& by_id, const std::string& file,
                   std::vector<RecordedTrack>& out) {
  std::vector<Diagnostic> problems;
  for (auto& [id, tr] : by_id) {
    std::stable_sort(tr.samples.begin(), tr.samples.end(),
                     [](const TrackSample& a, const TrackSample& b) { return a.t < b.t; });
    for (std::size_t i = 1; i < tr.samples.size(); ++i)
      if (tr.samples[i].t == tr.samples[i - 1].t) {
        // The stable sort keeps file order among equal times: sample i is the later line.
        problems.push_back({file, tr.samples[i].line, "t",
                            "id " + std::to_string(id) +
                                " has a second sample at t = " + fmt_num(tr.samples[i].t, 9) +
                                " (the first is on line " + std::to_string(tr.samples[i - 1].line) + ")"});
        break;
      }
    out.push_back(std::move(tr));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

}  // namespace

// ------------------------------------------------------------------------------------------------
Homography::Homography() : h_(Eigen::Matrix3d::Identity()), inv_(Eigen::Matrix3d::Identity()) {}

Homography::Homography(const Eigen::Matrix3d& image_to_world) : h_(image_to_world) {
  Eigen::FullPivLU<Eigen::Matrix3d> lu(h_);
  if (!lu.isInvertible() || !h_.allFinite()) throw std::invalid_argument("homography is singular");
  inv_ = lu.inverse();
}

Vec2 Homography::to_world(double row, double col) const {
  const Eigen::Vector3d p = h_ * Eigen::Vector3d(row, col, 1.0);
  return p.head<2>() / p.z();
}

Vec2 Homography::to_image(const Vec2& world) const {
  const Eigen::Vector3d p = inv_ * Eigen::Vector3d(world.x(), world.y(), 1.0);
  return p.head<2>() / p.z();
}

Homography read_homography(const std::string& path) {
  auto in = open_or_throw(path, "the ewap homography H.txt");
  Eigen::Matrix3d h;
  std::string line;
  int lineno = 0, row = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      double d = 0;
      if (!parse_double(tok, d))
        throw InputError(Diagnostic{path, lineno, "", "not a number: '" + tok + "'"});
      v.push_back(d);
    }
    if (v.size() != 3)
      throw InputError(
          Diagnostic{path, lineno, "", "expected 3 numbers per row, got " + std::to_string(v.size())});
    if (row >= 3) throw InputError(Diagnostic{path, lineno, "", "expected 3 rows, got more"});
    h.row(row++) << v[0], v[1], v[2];
  }
  if (row != 3) throw InputError(Diagnostic{path, lineno, "", "expected 3 rows, got " + std::to_string(row)});
  try {
    return Homography(h);
  } catch (const std::invalid_argument&) {
    throw InputError(Diagnostic{path, 0, "", "the homography is singular"});
  }
}

std::vector<RecordedTrack> read_ewap_obsmat(const std::string& path, double frame_rate) {
  if (!(frame_rate > 0)) throw std::invalid_argument("frame_rate must be > 0");
  auto in = open_or_throw(path, "the ewap annotation obsmat.txt");
  std::map<int, RecordedTrack> by_id;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::istringstream ss(t);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      double d = 0;
      if (!parse_double(tok, d))
        throw InputError(
            Diagnostic{path, lineno, "", "not a number: '" + tok + "' (expected frame id x z y vx vz vy)"});
      v.push_back(d);
    }
    if (v.size() != 8)
      throw InputError(Diagnostic{
          path, lineno, "", "expected 8 numbers (frame id x z y vx vz vy), got " + std::to_string(v.size())});
    if (v[1] != std::floor(v[1]) || std::fabs(v[1]) > 1e9)
      throw InputError(Diagnostic{path, lineno, "", "pedestrian id must be an integer"});
    const int id = static_cast<int>(v[1]);
    auto& tr = by_id[id];
    tr.id = id;
    tr.samples.push_back({v[0] / frame_rate, Vec2(v[2], v[4]), Vec2(v[5], v[7]), lineno});
  }
  std::vector<RecordedTrack> out;
  finish_tracks(by_id, path, out);
  if (out.empty()) throw InputError(Diagnostic{path, 0, "", "no samples in the file"});
  return out;
}

FrameRateFit fit_frame_rate(const std::vector<RecordedTrack>& tracks) {
  constexpr double kMinSpeed = 0.2;  // m/s: standing people's velocity columns are mostly noise
  double saa = 0.0, sab = 0.0;
  std::vector<double> ratio;  // b / a per sample
  for (const auto& tr : tracks)
    for (std::size_t i = 1; i + 1 < tr.samples.size(); ++i) {
      const auto& p = tr.samples[i - 1];
      const auto& q = tr.samples[i + 1];
      const double speed = tr.samples[i].velocity.norm(), df = q.t - p.t;
      if (speed < kMinSpeed || !(df > 0)) continue;
      const double a = speed * df, b = (q.position - p.position).norm();
      saa += a * a;
      sab += a * b;
      ratio.push_back(b / a);
    }
  FrameRateFit f;
  f.pairs = static_cast<std::int64_t>(ratio.size());
  if (ratio.empty() || !(sab > 0)) return f;
  f.rate = saa / sab;
  auto mid = ratio.begin() + static_cast<std::ptrdiff_t>(ratio.size() / 2);
  std::nth_element(ratio.begin(), mid, ratio.end());
  f.median_ratio = *mid * f.rate;
  return f;
}

std::vector<RecordedTrack> read_tracks_csv(const std::string& path) {
  auto in = open_or_throw(path, "tracks CSV t,id,x,y[,vx,vy]");
  std::string line;
  int lineno = 0;
  std::map<std::string, std::size_t> col;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    names = split_csv_header(t);
    col = header_columns(names, path, lineno);
    break;
  }
  if (!col.count("t") && col.count("time")) col["t"] = col["time"];  // `crowdsight run` writes time
  for (const char* need : {"t", "id", "x", "y"})
    if (!col.count(need))
      throw InputError(Diagnostic{path, lineno, "",
                                  std::string("header lacks column '") + need +
                                      "' (expected t,id,x,y[,vx,vy]; " + header_found(names) + ")"});
  const bool has_v = col.count("vx") && col.count("vy");
  if (col.count("vx") != col.count("vy"))
    throw InputError(Diagnostic{path, lineno, "", "give both vx and vy, or neither"});
  std::size_t needed = std::max({col["t"], col["id"], col["x"], col["y"]});
  if (has_v) needed = std::max({needed, col["vx"], col["vy"]});
  std::map<int, RecordedTrack> by_id;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = split_csv(t);
    if (f.size() <= needed)
      throw InputError(Diagnostic{
          path, lineno, "",
          "expected at least " + std::to_string(needed + 1) + " columns, got " + std::to_string(f.size())});
    auto num = [&](const char* name) {
      double d = 0;
      if (!parse_double(f[col[name]], d))
        throw InputError(Diagnostic{path, lineno, name, "not a finite number: '" + f[col[name]] + "'"});
      return d;
    };
    TrackSample s;
    s.t = num("t");
    const double idd = num("id");
    if (idd != std::floor(idd) || std::fabs(idd) > 1e9)
      throw InputError(Diagnostic{path, lineno, "id", "expected an integer, got '" + f[col["id"]] + "'"});
    s.position = {num("x"), num("y")};
    if (has_v) s.velocity = {num("vx"), num("vy")};
    const int id = static_cast<int>(idd);
    auto& tr = by_id[id];
    tr.id = id;
    s.line = lineno;
    tr.samples.push_back(s);
  }
  std::vector<RecordedTrack> out;
  finish_tracks(by_id, path, out);
  if (!has_v)
    for (auto& tr : out) fill_velocities(tr);
  return out;
}

void fill_velocities(RecordedTrack& track) {
  auto& s = track.samples;
  const std::size_t n = s.size();
  if (n < 2) {
    for (auto& x : s) x.velocity = Vec2::Zero();
    return;
  }
  std::vector<Vec2> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v[i] = (s[b].position - s[a].position) / (s[b].t - s[a].t);
  }
  for (std::size_t i = 0; i < n; ++i) s[i].velocity = v[i];
}

bool sample_track(const RecordedTrack& track, double t, Vec2& position, Vec2& velocity) {
  const auto& s = track.samples;
  if (s.empty() || t < s.front().t || t > s.back().t) return false;
  auto it = std::upper_bound(s.begin(), s.end(), t, [](double v, const TrackSample& x) { return v < x.t; });
  if (it == s.end()) {
    position = s.back().position;
    velocity = s.back().velocity;
    return true;
  }
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double u = (t - a.t) / (b.t - a.t);
  position = a.position + u * (b.position - a.position);
  velocity = a.velocity + u * (b.velocity - a.velocity);
  return true;
}

// ------------------------------------------------------------------------------------------------
namespace {

/// Occupancy per block of block_px x block_px pixels (any pixel > threshold), row-major br x bc.
std::vector<std::uint8_t> occupied_blocks(const GrayImage& image, const MapImportDef& def, int& br, int& bc) {
  const int k = std::max(def.block_px, 1);
  br = (image.rows + k - 1) / k, bc = (image.cols + k - 1) / k;
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(br) * bc, 0);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      if (image.pixels[static_cast<std::size_t>(r) * image.cols + c] > def.threshold)
        occ[static_cast<std::size_t>(r / k) * bc + c / k] = 1;
  return occ;
}

}  // namespace

std::vector<int> label_components(const GrayImage& image, const MapImportDef& def, int& count) {
  int br = 0, bc = 0;
  const auto occ = occupied_blocks(image, def, br, bc);
  std::vector<int> label(occ.size(), -1);
  std::vector<std::size_t> stack;
  count = 0;
  for (std::size_t start = 0; start < occ.size(); ++start) {
    if (!occ[start] || label[start] >= 0) continue;
    label[start] = count;
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int r = static_cast<int>(i) / bc, c = static_cast<int>(i) % bc;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= br || cc >= bc) continue;
          const std::size_t j = static_cast<std::size_t>(rr) * bc + cc;
          if (occ[j] && label[j] < 0) label[j] = count, stack.push_back(j);
        }
    }
    ++count;
  }
  return label;
}

std::vector<PixelRect> merge_occupied(const GrayImage& image, const MapImportDef& def) {
  const int k = std::max(def.block_px, 1);
  int br = 0, bc = 0;
  const auto occ = occupied_blocks(image, def, br, bc);
  // Open rectangles keyed by their column run [c0, c1) in block units.
  struct Open {
    int c0, c1, r0;
  };
  std::vector<Open> open, next;
  std::vector<PixelRect> out;
  auto close = [&](const Open& o, int r_end) {
    const int row = o.r0 * k, col = o.c0 * k;
    out.push_back({row, col, std::min(r_end * k, image.rows) - row, std::min(o.c1 * k, image.cols) - col});
  };
  for (int r = 0; r <= br; ++r) {
    next.clear();
    std::size_t j = 0;  // runs in `open` are sorted by c0 and disjoint
    int c = 0;
    while (r < br && c < bc) {
      if (!occ[static_cast<std::size_t>(r) * bc + c]) {
        ++c;
        continue;
      }
      int e = c;
      while (e < bc && occ[static_cast<std::size_t>(r) * bc + e]) ++e;
      while (j < open.size() && open[j].c0 < c) close(open[j++], r);
      if (j < open.size() && open[j].c0 == c && open[j].c1 == e)
        next.push_back(open[j++]);
      else
        next.push_back({c, e, r});
      c = e;
    }
    while (j < open.size()) close(open[j++], r);
    std::swap(open, next);
  }
  return out;
}

std::vector<ObstacleDef> obstacles_from_image(const GrayImage& image, const Homography& h,
                                              const MapImportDef& def) {
  int components = 0;
  const auto label = label_components(image, def, components);
  const int k = std::max(def.block_px, 1), bc = (image.cols + k - 1) / k;
  std::vector<ObstacleDef> out;
  for (const auto& rc : merge_occupied(image, def)) {
    const double r0 = rc.row - 0.5, r1 = rc.row + rc.rows - 0.5, c0 = rc.col - 0.5,
                 c1 = rc.col + rc.cols - 0.5;
    ObstacleDef o;
    o.type = ShapeType::Polygon;
    o.vertices = {h.to_world(r0, c0), h.to_world(r0, c1), h.to_world(r1, c1), h.to_world(r1, c0)};
    double area2 = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec2& a = o.vertices[i];
      const Vec2& b = o.vertices[(i + 1) % 4];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    if (area2 < 0) std::reverse(o.vertices.begin(), o.vertices.end());
    o.center = Vec2::Zero();
    for (const auto& v : o.vertices) o.center += v / 4.0;
    // A rectangle is one connected run of blocks, so all of it lies in one component.
    o.group = label[static_cast<std::size_t>(rc.row / k) * bc + rc.col / k];
    out.push_back(std::move(o));
  }
  // The parts of a component are consecutive (sim::Obstacle::entity).
  std::stable_sort(out.begin(), out.end(),
                   [](const ObstacleDef& a, const ObstacleDef& b) { return a.group < b.group; });
  return out;
}

MapLevels map_levels(const GrayImage& image) {
  std::array<std::int64_t, 256> hist{};
  for (const auto p : image.pixels) ++hist[p];
  MapLevels m;
  std::int64_t first = -1, second = -1;
  for (int v = 0; v < 256; ++v) {
    if (hist[v] == 0) continue;
    ++m.levels;
    if (first < 0 || hist[v] > hist[first])
      second = first, first = v;
    else if (second < 0 || hist[v] > hist[second])
      second = v;
  }
  const auto total = static_cast<double>(std::max<std::size_t>(image.pixels.size(), 1));
  std::int64_t top2 = 0;
  if (first >= 0) top2 += hist[first], m.low = m.high = static_cast<int>(first);
  if (second >= 0)
    top2 += hist[second], m.low = static_cast<int>(std::min(first, second)),
                          m.high = static_cast<int>(std::max(first, second));
  m.other_fraction = 1.0 - static_cast<double>(top2) / total;
  return m;
}

std::string dataset_map_path(const DatasetDef& def) {
  if (def.format != DatasetFormat::Ewap || def.map == "none") return "";
  if (!def.map.empty()) return def.map;
  return (std::filesystem::path(def.path) / "map.png").string();
}

namespace {

/// The ewap tracks at the rate given (DatasetDef::frame_rate) or fitted from the velocity columns;
/// refuses a given rate at which displacement and velocity disagree by more than 10 %.
std::vector<RecordedTrack> read_ewap_tracks(DatasetDef& d, const std::string& obsmat) {
  auto tracks = read_ewap_obsmat(obsmat, 1.0);  // t = frame number
  const FrameRateFit fit = fit_frame_rate(tracks);
  double rate = d.frame_rate;
  const std::string file = std::filesystem::path(obsmat).filename().string();
  if (!(rate > 0)) {
    if (fit.pairs == 0)
      throw InputError(Diagnostic{obsmat, 0, "frame_rate",
                                  "cannot infer the frame rate: the velocity columns are zero (or everyone "
                                  "stands still); give it with --frame-rate or dataset.frame_rate"});
    rate = fit.rate;
    // Video rates are whole numbers: 14.93 fitted from noisy velocities means 15.
    if (std::fabs(std::round(rate) / rate - 1.0) <= 0.01) rate = std::round(rate);
    d.notes.push_back(file + ": frame rate " + fmt_num(rate, 4) + " Hz, fitted from the velocity columns (" +
                      std::to_string(fit.pairs) + " sample pairs; give --frame-rate to override)");
  } else if (fit.pairs > 0) {
    const double ratio = rate / fit.rate;  // displacement speed / velocity-column speed at `rate`
    if (std::fabs(ratio - 1.0) > kFrameRateTolerance)
      throw InputError(Diagnostic{obsmat, 0, "frame_rate",
                                  "at " + fmt_num(rate, 4) + " Hz people move at " + fmt_num(ratio) +
                                      " x the speed of the file's velocity columns, which fit " +
                                      fmt_num(fit.rate, 4) + " Hz (frames per second); use --frame-rate " +
                                      fmt_num(std::round(fit.rate * 10) / 10, 4) +
                                      " (or dataset.frame_rate), or omit it to use the fitted rate"});
    d.notes.push_back(file + ": frame rate " + fmt_num(rate, 4) + " Hz as given (the velocity columns fit " +
                      fmt_num(fit.rate, 4) + " Hz)");
  }
  for (auto& tr : tracks)
    for (auto& x : tr.samples) x.t /= rate;
  if (fit.pairs == 0) {
    for (auto& tr : tracks) fill_velocities(tr);
    d.notes.push_back(file + ": frame rate " + fmt_num(rate, 4) +
                      " Hz as given; the velocity columns are unusable, velocities from finite differences");
  } else if (std::fabs(fit.median_ratio * rate / fit.rate - 1.0) > kFrameRateTolerance) {
    d.notes.push_back("warning: " + file + ": at " + fmt_num(rate, 4) +
                      " Hz the median sample pair moves at " + fmt_num(fit.median_ratio * rate / fit.rate) +
                      " x its velocity columns (more than 10 % apart): are the velocities smoothed?");
  }
  d.frame_rate_used = rate;
  return tracks;
}

}  // namespace

void load_dataset(Scenario& s, const GrayImage* map) {
  DatasetDef& d = s.dataset;
  if (d.format == DatasetFormat::None || d.resolved) return;
  std::vector<RecordedTrack> tracks;
  if (d.format == DatasetFormat::Ewap) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d.path, ec))
      throw InputError(Diagnostic{s.path.empty() ? d.path : s.path, d.line, "dataset.path",
                                  "ewap dataset directory '" + d.path + "' does not exist"});
    const auto dir = std::filesystem::path(d.path);
    tracks = read_ewap_tracks(d, (dir / "obsmat.txt").string());
    if (map) {
      const Homography h = read_homography((dir / "H.txt").string());
      if (d.map_threshold < 0) {  // no threshold given: only a two-level map has an obvious one
        const MapLevels lv = map_levels(*map);
        if (lv.other_fraction > kMapOtherLevelsMax)
          throw InputError(Diagnostic{dataset_map_path(d), 0, "map",
                                      "not a two-level obstacle map: " + std::to_string(lv.levels) +
                                          " grey levels, " + fmt_num(100.0 * lv.other_fraction) +
                                          " % of the pixels outside the two commonest (" +
                                          std::to_string(lv.low) + " and " + std::to_string(lv.high) +
                                          ") — a photograph? Give dataset.map_threshold (pixels above it are "
                                          "obstacles) to use it anyway"});
      }
      auto obs = obstacles_from_image(*map, h, {d.map_threshold < 0 ? 127 : d.map_threshold, d.map_block_px});
      for (auto& o : obs) o.line = d.line;
      s.obstacles.insert(s.obstacles.end(), obs.begin(), obs.end());
    }
  } else {
    tracks = read_tracks_csv(d.path);
  }
  double t0 = d.start;
  if (t0 < 0) {
    t0 = 1e300;
    for (const auto& tr : tracks) t0 = std::min(t0, tr.samples.front().t);
  }
  double t_end = 0.0;
  for (auto& tr : tracks) {
    tr.radius = d.person_radius;
    for (auto& x : tr.samples) x.t -= t0;
    t_end = std::max(t_end, tr.samples.back().t);
  }
  // Tracks that end before t = 0 never appear.
  std::erase_if(tracks, [](const RecordedTrack& tr) { return tr.samples.back().t < 0.0; });
  s.recorded = std::move(tracks);
  if (d.whole_recording) s.duration = std::max(t_end, s.dt);
  if (d.auto_bounds) {
    Vec2 lo(s.robot.x, s.robot.y), hi = lo;
    auto grow = [&](const Vec2& p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    };
    for (const auto& tr : s.recorded)
      for (const auto& x : tr.samples) grow(x.position);
    for (const auto& o : s.obstacles) {
      if (o.type == ShapeType::Polygon)
        for (const auto& v : o.vertices) grow(v);
      else {
        const double r = o.type == ShapeType::Circle ? o.radius : o.half_extents.norm();
        grow(o.center - Vec2(r, r));
        grow(o.center + Vec2(r, r));
      }
    }
    s.bounds.min = lo - Vec2(1.0, 1.0);
    s.bounds.max = hi + Vec2(1.0, 1.0);
    s.bounds.walls = false;
  }
  d.resolved = true;
  auto ds = validate_scenario(s);
  if (!ds.empty()) throw InputError(std::move(ds));
}

void load_dataset(Scenario& s) {
  if (s.dataset.format == DatasetFormat::None || s.dataset.resolved) return;
  const std::string map_path = dataset_map_path(s.dataset);
  std::error_code ec;
  if (map_path.empty() || (s.dataset.map.empty() && !std::filesystem::exists(map_path, ec))) {
    load_dataset(s, nullptr);
    return;
  }
  const GrayImage img = read_png_gray(map_path);
  load_dataset(s, &img);
}

}  // namespace crowdsight::sim

// Stages 6 and 7: cost, expiry, costmap rasterisation and the map_server writer.
#include <crowdsight/predictor/cost.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/kalman_fusion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace crowdsight::predictor;

TEST(Cost, WorkedValues) {
  PredictorDef def;                                                      // horizon 3 s, decay 2 s, floor 0.1
  EXPECT_DOUBLE_EQ(occupancy_cost(10.0, 10.0, def), 1.0);                // immediate
  EXPECT_NEAR(occupancy_cost(11.5, 10.0, def), 1.0 - 0.9 * 0.5, 1e-12);  // 1.5 s ahead: 0.55
  EXPECT_NEAR(occupancy_cost(13.0, 10.0, def), 0.1, 1e-12);              // horizon
  EXPECT_NEAR(occupancy_cost(50.0, 10.0, def), 0.1, 1e-12);              // saturates at cost_min
  EXPECT_NEAR(occupancy_cost(9.0, 10.0, def), 0.55, 1e-12);              // occupied 1 s ago
  EXPECT_NEAR(occupancy_cost(0.0, 10.0, def), 0.1, 1e-12);               // long-known static
  def.enable_decay = false;
  EXPECT_DOUBLE_EQ(occupancy_cost(50.0, 10.0, def), 1.0);
}

TEST(Cost, MonotoneInTimeToOccupancyAndAge) {
  PredictorDef def;
  double prev = 2.0;
  for (double tau = 0.0; tau <= 6.0; tau += 0.05) {
    const double c = occupancy_cost(tau, 0.0, def);
    EXPECT_LE(c, prev);
    EXPECT_GE(c, def.cost_min);
    EXPECT_LE(c, 1.0);
    prev = c;
  }
  prev = 2.0;
  for (double age = 0.0; age <= 6.0; age += 0.05) {
    const double c = occupancy_cost(-age, 0.0, def);
    EXPECT_LE(c, prev);
    prev = c;
  }
}

TEST(Cost, ExpiryAfterRetention) {
  PredictorDef def;                             // retention 3 s
  def.single_support_window_retention = false;  // one person's front obstacle would expire after window_s
  def.retain_until_cleared = false;             // v2 holds it until the LiDAR sees its place (next test)
  Fusion f;
  Estimate e;
  e.mean = {1, 1};
  e.cov << 0.3, 0.15, 0.15, 0.3;
  e.timestamp = 0.0;
  e.source_track = 1;
  std::vector<Estimate> v = {e};
  f.correct(v, 0.0, def);
  for (int i = 1; i <= 29; ++i) {
    f.predict(0.1 * i, 0.1, def);
    ASSERT_EQ(f.decay(0.1 * i, def), 0u) << i;
    ASSERT_EQ(f.predictions().size(), 1u) << i;
  }
  EXPECT_EQ(f.decay(3.0, def), 0u);  // exactly retention_s after the last support: still alive
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_NEAR(f.predictions()[0].cost, 0.1, 1e-9);  // aged 3 s > cost_decay_s
  EXPECT_EQ(f.decay(3.05, def), 1u);  // the count of what it dropped (FrameDiagnostics::expired)
  EXPECT_TRUE(f.predictions().empty());
  // Without decay: kept forever, cost 1, but still capped.
  def.enable_decay = false;
  def.max_predictions = 2;
  Fusion g;
  for (int i = 0; i < 5; ++i) {
    e.mean = {3.0 * i, 0};
    v = {e};
    g.correct(v, i, def);
    EXPECT_EQ(g.decay(i, def), i < 2 ? 0u : 1u) << i;  // the cap drops the oldest support, one a frame
  }
  ASSERT_EQ(g.predictions().size(), 2u);
  EXPECT_EQ(g.predictions()[0].id, 4u);  // the most recently supported survive
  EXPECT_DOUBLE_EQ(g.predictions()[1].cost, 1.0);
}

// v2's retain_until_cleared: no age drops a side obstacle; its cost floors at cost_min; one person's front
// obstacle still goes a window after its support (single_support_window_retention); the cap still holds.
TEST(Cost, RetainUntilClearedIgnoresAge) {
  PredictorDef def;
  ASSERT_TRUE(def.retain_until_cleared);
  Estimate side;
  side.mean = {1, 1};
  side.cov = 0.1 * Eigen::Matrix2d::Identity();
  side.kind = EstimateKind::Side;
  side.source_track = 1;
  Estimate front = side;
  front.mean = {4, 1};
  front.kind = EstimateKind::Front;
  Fusion f;
  std::vector<Estimate> v = {side, front};
  f.correct(v, 0.0, def);
  ASSERT_EQ(f.predictions().size(), 2u);
  EXPECT_EQ(f.decay(1.05, def), 1u);  // the front obstacle: 1.05 s > window_s
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_EQ(f.predictions()[0].kind, EstimateKind::Side);
  EXPECT_EQ(f.decay(1e4, def), 0u);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_NEAR(f.predictions()[0].cost, def.cost_min, 1e-12);
  EXPECT_FALSE(is_expired(f.predictions()[0], 1e9, def));
  def.retain_until_cleared = false;
  EXPECT_TRUE(is_expired(f.predictions()[0], 1e4, def));
  // The cap still drops the oldest support.
  def.retain_until_cleared = true;
  def.max_predictions = 1;
  side.mean = {8, 1};
  v = {side};
  f.correct(v, 2e4, def);
  ASSERT_EQ(f.predictions().size(), 2u);
  EXPECT_EQ(f.decay(2e4, def), 1u);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_NEAR(f.predictions()[0].mean.x(), 8.0, 1e-9);
}

TEST(Costmap, ValueToNav2Cost) {
  EXPECT_EQ(value_to_cost(0.0, 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(-1.0, 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(std::nan(""), 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(0.5, 0.95), 126);
  EXPECT_EQ(value_to_cost(0.949, 0.95), 239);
  EXPECT_EQ(value_to_cost(0.95, 0.95), kCostLethal);
}

// World <-> cell: cell k holds [origin + k res, origin + (k + 1) res); off the grid (and NaN) is refused;
// centre_on puts a point at the grid's centre.
TEST(Costmap, WorldPointsFindTheirCells) {
  Costmap m;
  m.def.resolution = 0.1;
  m.def.width = 20;
  m.def.height = 10;
  m.def.origin_x = 1.0;
  m.def.origin_y = -0.5;
  m.cells.assign(200, kCostFree);
  m.cells[4 * 20 + 5] = 77;  // cell (5, 4): x in [1.5, 1.6), y in [-0.1, 0.0)
  int col = -1, row = -1;
  ASSERT_TRUE(m.cell_of(1.55, -0.05, col, row));
  EXPECT_EQ(col, 5);
  EXPECT_EQ(row, 4);
  EXPECT_EQ(m.cost_at(1.55, -0.05), 77);
  EXPECT_EQ(m.cost_at(1.0, -0.5), kCostFree);    // the lower-left corner belongs to cell (0, 0)
  EXPECT_EQ(m.cost_at(3.0, 0.0), kCostUnknown);  // x = origin + width * res: just off the grid
  EXPECT_EQ(m.cost_at(0.99, 0.0, 9), 9);
  EXPECT_FALSE(m.cell_of(std::nan(""), 0.0, col, row));
  EXPECT_EQ(col, 5);  // untouched
  m.def.centre_on(10.0, 20.0);
  EXPECT_DOUBLE_EQ(m.def.origin_x, 9.0);
  EXPECT_DOUBLE_EQ(m.def.origin_y, 19.5);
  ASSERT_TRUE(m.cell_of(10.0, 20.0, col, row));
  EXPECT_EQ(col, 10);
  EXPECT_EQ(row, 5);
}

TEST(Costmap, RasterisesGaussianMassTimesCost) {
  CostmapDef def;
  def.footprint_radius_m = 0.0;    // the point Gaussian (the footprint disc: predictor_v2_test)
  def.error_sigma_m = 0.0;         // the filter covariance alone
  def.support_confidence = false;  // full cost (the confidence law: SupportConfidence* below)
  def.resolution = 0.1;
  def.width = 20;
  def.height = 10;
  def.origin_x = 0.0;
  def.origin_y = 0.0;
  Prediction p;
  p.mean = {0.55, 0.45};                       // centre of cell (5, 4)
  p.cov = 0.01 * Eigen::Matrix2d::Identity();  // sigma 0.1 m = 1 cell
  p.cost = 1.0;
  Prediction q = p;
  q.mean = {1.55, 0.45};  // cell (15, 4)
  q.cost = 0.5;
  Prediction broken = p;
  broken.cov << 1, 2, 2, 1;  // not positive definite: skipped
  Prediction far = p;
  far.mean = {1e300, -1e300};  // far outside the grid: skipped without overflow
  std::vector<Prediction> v = {p, q, broken, far};
  const Costmap m = rasterize(v, def);
  ASSERT_EQ(m.cells.size(), 200u);
  EXPECT_EQ(m.at(5, 4), kCostLethal);  // peak value 1
  EXPECT_EQ(m.at(6, 4), 153);          // 1 sigma: exp(-0.5) * 252
  EXPECT_EQ(m.at(5, 6), 34);           // 2 sigma: exp(-2) * 252
  EXPECT_EQ(m.at(9, 4), kCostFree);    // 4 sigma: beyond the cutoff
  EXPECT_EQ(m.at(15, 4), 126);         // cost 0.5 at its peak
  EXPECT_EQ(m.at(16, 4), 76);          // 0.5 * exp(-0.5) * 252 = 76.4
  Prediction huge = p;                 // covers the whole grid with a nearly flat Gaussian of cost 0.5
  huge.cov = 1e200 * Eigen::Matrix2d::Identity();
  huge.cost = 0.5;
  std::vector<Prediction> hv = {huge};
  const Costmap flat = rasterize(hv, def);
  EXPECT_EQ(flat.at(0, 0), 126);
  EXPECT_EQ(flat.at(19, 9), 126);
  def.fill = kCostUnknown;
  EXPECT_EQ(rasterize(v, def).at(0, 0), kCostUnknown);
  def.resolution = 0.0;
  EXPECT_THROW(rasterize(v, def), std::invalid_argument);
}

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An independent map_server reader (nav2_map_server map_io.cpp rules): reads <base>.yaml's mode,
/// negate and thresholds, and the P5 <base>.pgm; returns the OccupancyGrid data (row 0 = lowest y).
struct LoadedMap {
  std::string mode;
  int width = 0, height = 0;
  std::vector<int> data;
};
LoadedMap map_server_load(const std::string& base) {
  std::istringstream y(slurp(base + ".yaml"));
  std::map<std::string, std::string> kv;
  for (std::string line; std::getline(y, line);) {
    const auto c = line.find(':');
    if (c == std::string::npos) continue;
    std::string v = line.substr(c + 1);
    v.erase(0, v.find_first_not_of(' '));
    kv[line.substr(0, c)] = v;
  }
  LoadedMap m;
  m.mode = kv["mode"];
  const bool negate = kv["negate"] == "1";
  const double occ_th = std::stod(kv["occupied_thresh"]), free_th = std::stod(kv["free_thresh"]);
  std::istringstream pgm(slurp(base + ".pgm"));
  std::string magic;
  int maxval = 0;
  pgm >> magic >> m.width >> m.height >> maxval;
  pgm.get();
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(maxval, 255);
  m.data.assign(static_cast<std::size_t>(m.width * m.height), -2);
  for (int row = 0; row < m.height; ++row)  // the image's top row is the map's highest y
    for (int col = 0; col < m.width; ++col) {
      const int p = pgm.get();
      const double shade = p / 255.0;
      const double occ = negate ? shade : 1.0 - shade;
      int v = -1;
      if (occ_th < occ)
        v = 100;
      else if (occ < free_th)
        v = 0;
      else if (m.mode == "scale")
        v = static_cast<int>(std::rint((occ - free_th) / (occ_th - free_th) * 100.0));
      else if (m.mode == "raw")
        v = p <= 100 ? p : -1;
      m.data[static_cast<std::size_t>((m.height - 1 - row) * m.width + col)] = v;
    }
  return m;
}

}  // namespace

TEST(Costmap, SupportConfidenceByHand) {
  // confidence = 1 - 0.25 / max(people, sqrt(frames)) (CostmapDef defaults: on, single_support_wrong 0.25).
  CostmapDef def;
  Prediction p;  // no supporting tracks listed, one frame: counts as one person, one frame
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 0.75);
  p.supporting_tracks = {1, 2, 3};
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 1.0 - 0.25 / 3.0);
  p.supporting_tracks = {7};
  p.support_frames = 4;  // one person seen reacting in 4 frames: n_eff = sqrt(4) = 2
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 0.875);
  p.supporting_tracks = {1, 2};
  p.support_frames = 9;  // max(2, 3) = 3
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 1.0 - 0.25 / 3.0);
  def.single_support_wrong = 0.5;
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 1.0 - 0.5 / 3.0);
  def.single_support_wrong = 4.0;  // 1 - 4 / 3 < 0: clamped at 0
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 0.0);
  def.support_confidence = false;
  EXPECT_DOUBLE_EQ(support_confidence(p, def), 1.0);
}

TEST(Costmap, ConfidenceScalesTheCostAndUnconfirmedObstaclesAreDrawnOnlyWhenAsked) {
  CostmapDef def;  // 0.2 m disc: the cell at the mean is inside it, Gaussian value 1
  def.resolution = 0.1;
  def.width = def.height = 10;
  def.origin_x = def.origin_y = -0.5;
  Prediction p;
  p.mean = {0.05, 0.05};  // centre of cell (5, 5)
  p.cov = 0.0025 * Eigen::Matrix2d::Identity();
  p.cost = 1.0;
  p.supporting_tracks = {4};
  EXPECT_EQ(rasterize(std::vector{p}, def).at(5, 5), 189);  // 0.75 * 252 = 189
  p.supporting_tracks = {1, 2, 3, 4};
  EXPECT_EQ(rasterize(std::vector{p}, def).at(5, 5), 236);  // 0.9375 * 252 = 236.25
  p.supporting_tracks = {4};
  p.confirmed = false;
  EXPECT_EQ(rasterize(std::vector{p}, def).at(5, 5), 189);  // drawn at its confidence (default)
  def.include_unconfirmed = false;
  EXPECT_EQ(rasterize(std::vector{p}, def).at(5, 5), kCostFree);  // skipped
  p.confirmed = true;
  def.support_confidence = false;
  EXPECT_EQ(rasterize(std::vector{p}, def).at(5, 5), kCostLethal);  // pre-v2: full cost
}

TEST(Costmap, OccupancyOfCostValues) {
  EXPECT_EQ(cost_to_occupancy(kCostFree), 0);
  EXPECT_EQ(cost_to_occupancy(kCostLethal), 100);
  EXPECT_EQ(cost_to_occupancy(kCostUnknown), -1);
  EXPECT_EQ(cost_to_occupancy(126), 50);  // 126 * 100 / 253 = 49.8
  EXPECT_EQ(cost_to_occupancy(252), 99);  // only lethal is 100 (nav2's static layer: lethal)
  for (int c = 1; c <= 253; ++c) {
    EXPECT_GE(cost_to_occupancy(static_cast<std::uint8_t>(c)),
              cost_to_occupancy(static_cast<std::uint8_t>(c - 1)));
    // nav2 static layer (trinary_costmap false): cost = occupancy / 100 * 253, so about the cost again.
    EXPECT_NEAR(cost_to_occupancy(static_cast<std::uint8_t>(c)) * 253.0 / 100.0, c, c <= 250 ? 1.3 : 2.6)
        << c;  // 251..253 capped at 99
  }
}

TEST(Costmap, MapServerRoundTripScale) {
  // One cell per cost 0..254, 255 x 1 cells; plus a 2-row map to check the row order.
  CostmapDef def;
  def.resolution = 0.5;
  def.width = 255;
  def.height = 2;
  def.origin_x = -1.0;
  def.origin_y = 2.0;
  Costmap m;
  m.def = def;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 255; ++c) m.cells.push_back(static_cast<std::uint8_t>(r == 0 ? c : 254 - c));
  const auto dir = std::filesystem::path(CROWDSIGHT_BINARY_DIR) / "predictor_costmap_test";
  std::filesystem::create_directories(dir);
  write_map_server(m, (dir / "map").string());
  const LoadedMap got = map_server_load((dir / "map").string());
  EXPECT_EQ(got.mode, "scale");
  ASSERT_EQ(got.width, 255);
  ASSERT_EQ(got.height, 2);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 255; ++c) {
      const std::uint8_t cost = m.at(c, r);
      EXPECT_EQ(got.data[static_cast<std::size_t>(r * 255 + c)], cost_to_occupancy(cost))
          << "cost " << int(cost) << " at " << c << "," << r;
    }
  // High cost is dark: lethal black, free white, grey levels decrease with cost.
  const std::string px = slurp(dir / "map.pgm").substr(std::string("P5\n255 2\n255\n").size());
  ASSERT_EQ(px.size(), 510u);
  const auto bottom = [&](int col) { return static_cast<unsigned char>(px[255 + col]); };  // row 0 = 2nd line
  EXPECT_EQ(bottom(0), 255);
  EXPECT_EQ(bottom(254), 0);
  for (int c = 1; c < 255; ++c) EXPECT_LE(bottom(c), bottom(c - 1));
  const std::string y = slurp(dir / "map.yaml");
  for (const char* key : {"image: map.pgm\n", "mode: scale\n", "resolution: 0.5\n", "origin: [-1, 2, 0.0]\n",
                          "negate: 0\n", "occupied_thresh: 0.999\n", "free_thresh: 0.001\n"})
    EXPECT_NE(y.find(key), std::string::npos) << key;
  EXPECT_FALSE(std::filesystem::exists(dir / "map.pgm.tmp"));
  EXPECT_THROW(write_map_server(m, (dir / "no_such_dir" / "map").string()), std::runtime_error);
  m.cells.pop_back();
  EXPECT_THROW(write_map_server(m, (dir / "map").string()), std::runtime_error);
}

TEST(Costmap, MapServerRoundTripUnknownCellsUseTrinary) {
  CostmapDef def;
  def.resolution = 0.1;
  def.width = 4;
  def.height = 1;
  Costmap m;
  m.def = def;
  m.cells = {kCostUnknown, 0, 200, kCostLethal};
  const auto dir = std::filesystem::path(CROWDSIGHT_BINARY_DIR) / "predictor_costmap_test";
  std::filesystem::create_directories(dir);
  write_map_server(m, (dir / "unk").string());
  const LoadedMap got = map_server_load((dir / "unk").string());
  EXPECT_EQ(got.mode, "trinary");
  EXPECT_EQ(got.data, (std::vector<int>{-1, 0, 100, 100}));  // 200 -> occupancy 79 >= 50: occupied
}

// Stages 6 and 7: cost, expiry, costmap rasterisation and the map_server writer.
#include <crowdsight/predictor/cost.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/kalman_fusion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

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
  PredictorDef def;  // retention 3 s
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
    f.decay(0.1 * i, def);
    ASSERT_EQ(f.predictions().size(), 1u) << i;
  }
  f.decay(3.0, def);  // exactly retention_s after the last support: still alive
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_NEAR(f.predictions()[0].cost, 0.1, 1e-9);  // aged 3 s > cost_decay_s
  f.decay(3.05, def);
  EXPECT_TRUE(f.predictions().empty());
  // Without decay: kept forever, cost 1, but still capped.
  def.enable_decay = false;
  def.max_predictions = 2;
  Fusion g;
  for (int i = 0; i < 5; ++i) {
    e.mean = {3.0 * i, 0};
    v = {e};
    g.correct(v, i, def);
    g.decay(i, def);
  }
  ASSERT_EQ(g.predictions().size(), 2u);
  EXPECT_EQ(g.predictions()[0].id, 4u);  // the most recently supported survive
  EXPECT_DOUBLE_EQ(g.predictions()[1].cost, 1.0);
}

TEST(Costmap, ValueToNav2Cost) {
  EXPECT_EQ(value_to_cost(0.0, 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(-1.0, 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(std::nan(""), 0.95), kCostFree);
  EXPECT_EQ(value_to_cost(0.5, 0.95), 126);
  EXPECT_EQ(value_to_cost(0.949, 0.95), 239);
  EXPECT_EQ(value_to_cost(0.95, 0.95), kCostLethal);
}

TEST(Costmap, RasterisesGaussianMassTimesCost) {
  CostmapDef def;
  def.footprint_radius_m = 0.0;  // the point Gaussian (the footprint disc: predictor_v2_test)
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

TEST(Costmap, WritesMapServerPair) {
  CostmapDef def;
  def.resolution = 0.5;
  def.width = 3;
  def.height = 2;
  def.origin_x = -1.0;
  def.origin_y = 2.0;
  Costmap m;
  m.def = def;
  m.cells = {0, 1, 2, 253, 254, 255};  // row 0 (low y) = 0 1 2, row 1 = 253 254 255
  const auto dir = std::filesystem::path(CROWDSIGHT_BINARY_DIR) / "predictor_costmap_test";
  std::filesystem::create_directories(dir);
  write_map_server(m, (dir / "map").string());
  std::ifstream pgm(dir / "map.pgm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(pgm)), std::istreambuf_iterator<char>());
  const std::string header = "P5\n3 2\n255\n";
  ASSERT_EQ(bytes.size(), header.size() + 6);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  const std::string px = bytes.substr(header.size());
  EXPECT_EQ(static_cast<unsigned char>(px[0]), 253);  // top row first = highest y
  EXPECT_EQ(static_cast<unsigned char>(px[2]), 255);
  EXPECT_EQ(static_cast<unsigned char>(px[3]), 0);
  EXPECT_EQ(static_cast<unsigned char>(px[5]), 2);
  std::ifstream yaml(dir / "map.yaml");
  std::stringstream ys;
  ys << yaml.rdbuf();
  const std::string y = ys.str();
  for (const char* key : {"image: map.pgm\n", "mode: raw\n", "resolution: 0.5\n", "origin: [-1, 2, 0.0]\n",
                          "negate: 0\n", "occupied_thresh: ", "free_thresh: "})
    EXPECT_NE(y.find(key), std::string::npos) << key;
  EXPECT_FALSE(std::filesystem::exists(dir / "map.pgm.tmp"));
  EXPECT_THROW(write_map_server(m, (dir / "no_such_dir" / "map").string()), std::runtime_error);
  m.cells.pop_back();
  EXPECT_THROW(write_map_server(m, (dir / "map").string()), std::runtime_error);
}

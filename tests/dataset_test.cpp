// Dataset import: ewap (obsmat/H/map.png) and CSV tracks, the homography, map -> obstacles, and the
// `dataset:` scenario section. The ewap data is a tiny synthetic sequence written by the test.
#include <crowdsight/eval/dataset_map.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "cli_util.hpp"  // temp_dir

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace crowdsight;
using sim::Vec2;

namespace {

// world x = 0.05 col - 1, y = 10 - 0.05 row, with a small perspective term so that dividing by w matters.
Eigen::Matrix3d test_h() {
  Eigen::Matrix3d h;
  h << 0.0, 0.05, -1.0,  //
      -0.05, 0.0, 10.0,  //
      2e-4, 1e-4, 1.0;
  return h;
}

bool inside(const sim::ObstacleDef& o, const Vec2& p) {
  const auto& v = o.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i], d = p - v[i];
    if (e.x() * d.y() - e.y() * d.x() < 0) return false;
  }
  return true;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// A 200x200 map with a wall at rows 90..99, cols 40..159 (255), one anti-aliased pixel below the
/// threshold (100 at (20, 20)) and one above (200 at (30, 30)); two people walking past the wall.
fs::path make_ewap(const std::string& name) {
  const fs::path dir = test::temp_dir("dataset_test_" + name);
  cv::Mat map(200, 200, CV_8UC1, cv::Scalar(0));
  map(cv::Rect(40, 90, 120, 10)).setTo(255);
  map.at<std::uint8_t>(20, 20) = 100;
  map.at<std::uint8_t>(30, 30) = 200;
  cv::imwrite((dir / "map.png").string(), map);
  const auto h = test_h();
  std::ofstream hf(dir / "H.txt");
  for (int r = 0; r < 3; ++r) hf << h(r, 0) << " " << h(r, 1) << " " << h(r, 2) << "\n";
  std::ofstream ob(dir / "obsmat.txt");
  // person 7: frames 60..120 step 6 (t = 4.0 .. 8.0 s at 15 fps), x from 0 to 4 at y = 6.5, 1 m/s
  for (int k = 0; k <= 10; ++k) ob << 60 + 6 * k << " 7 " << 0.4 * k << " 0 6.5 1 0 0\n";
  // person 3: frames 90..120, walking down in x = 2
  for (int k = 0; k <= 5; ++k) ob << 90 + 6 * k << " 3 2 0 " << 9.0 - 0.4 * k << " 0 0 -1\n";
  return dir;
}

}  // namespace

TEST(Homography, RoundTripAndKnownValue) {
  const sim::Homography h(test_h());
  // Hand computed: (row 100, col 40): x' = 2 - 1 = 1, y' = 10 - 5 = 5, w = 1 + 0.02 + 0.004 = 1.024.
  const Vec2 w = h.to_world(100, 40);
  EXPECT_NEAR(w.x(), 1.0 / 1.024, 1e-12);
  EXPECT_NEAR(w.y(), 5.0 / 1.024, 1e-12);
  for (double r : {0.0, 17.5, 199.0})
    for (double c : {0.0, 63.25, 199.0}) {
      const Vec2 img = h.to_image(h.to_world(r, c));
      EXPECT_NEAR(img.x(), r, 1e-9);
      EXPECT_NEAR(img.y(), c, 1e-9);
    }
  EXPECT_THROW(sim::Homography(Eigen::Matrix3d::Zero()), std::invalid_argument);
}

TEST(Ewap, ReadsHomographyAndObsmat) {
  const auto dir = make_ewap("read");
  const auto h = sim::read_homography((dir / "H.txt").string());
  EXPECT_NEAR((h.matrix() - test_h()).norm(), 0.0, 1e-12);
  const auto tracks = sim::read_ewap_obsmat((dir / "obsmat.txt").string(), 15.0);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 3);  // sorted by id
  EXPECT_EQ(tracks[1].id, 7);
  ASSERT_EQ(tracks[1].samples.size(), 11u);
  EXPECT_NEAR(tracks[1].samples[0].t, 4.0, 1e-12);  // frame 60 / 15
  EXPECT_NEAR(tracks[1].samples[10].t, 8.0, 1e-12);
  EXPECT_NEAR(tracks[1].samples[3].position.x(), 1.2, 1e-12);
  EXPECT_NEAR(tracks[1].samples[3].position.y(), 6.5, 1e-12);  // pos_y is column 5, not pos_z
  EXPECT_NEAR(tracks[0].samples[0].velocity.y(), -1.0, 1e-12);
}

TEST(Ewap, ErrorsNameFileAndLine) {
  const auto dir = make_ewap("errors");
  write(dir / "obsmat.txt", "60 1 0 0 1 0 0 0\n66 1 0.4 0 1 0 0\n");
  try {
    sim::read_ewap_obsmat((dir / "obsmat.txt").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obsmat.txt:2: expected 8 numbers"), std::string::npos) << e.what();
  }
  write(dir / "obsmat.txt", "60 1 0 0 1 0 0 x\n");
  EXPECT_THROW(sim::read_ewap_obsmat((dir / "obsmat.txt").string()), sim::InputError);
  write(dir / "H.txt", "1 0 0\n0 1\n0 0 1\n");
  try {
    sim::read_homography((dir / "H.txt").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("H.txt:2:"), std::string::npos) << e.what();
  }
  fs::remove(dir / "H.txt");
  try {
    sim::read_homography((dir / "H.txt").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("H.txt: no such file"), std::string::npos) << e.what();
  }
}

TEST(MapImport, MergedRectanglesCoverExactlyTheOccupiedBlocks) {
  sim::GrayImage img;
  img.rows = 37;
  img.cols = 41;
  img.pixels.assign(static_cast<std::size_t>(img.rows) * img.cols, 0);
  std::uint64_t x = 12345;
  for (auto& p : img.pixels) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    p = (x >> 60) < 5 ? 255 : ((x >> 56) & 1 ? 120 : 0);  // some occupied, some just below threshold
  }
  for (int block : {1, 2, 3}) {
    const sim::MapImportDef def{127, block};
    const auto rects = sim::merge_occupied(img, def);
    std::vector<int> cover(img.pixels.size(), 0);
    for (const auto& r : rects)
      for (int i = r.row; i < r.row + r.rows; ++i)
        for (int j = r.col; j < r.col + r.cols; ++j) ++cover[static_cast<std::size_t>(i) * img.cols + j];
    for (int i = 0; i < img.rows; ++i)
      for (int j = 0; j < img.cols; ++j) {
        bool block_occ = false;
        for (int a = (i / block) * block; a < std::min((i / block + 1) * block, img.rows); ++a)
          for (int b = (j / block) * block; b < std::min((j / block + 1) * block, img.cols); ++b)
            block_occ |= img.pixels[static_cast<std::size_t>(a) * img.cols + b] > 127;
        ASSERT_EQ(cover[static_cast<std::size_t>(i) * img.cols + j], block_occ ? 1 : 0)
            << "pixel " << i << "," << j << " block " << block;
      }
  }
}

TEST(MapImport, KnownPixelLandsAtItsWorldPoint) {
  const auto dir = make_ewap("map");
  const auto img = eval::read_gray_image((dir / "map.png").string());
  ASSERT_EQ(img.rows, 200);
  ASSERT_EQ(img.cols, 200);
  const sim::Homography h(test_h());
  const auto obs = sim::obstacles_from_image(img, h, {127, 1});
  // The wall is one rectangle, the 200 pixel another; the 100 pixel is below the threshold.
  ASSERT_EQ(obs.size(), 2u);
  auto hit = [&](double r, double c) {
    int n = 0;
    for (const auto& o : obs) n += inside(o, h.to_world(r, c));
    return n;
  };
  EXPECT_EQ(hit(95, 100), 1);      // inside the wall
  EXPECT_EQ(hit(90, 40), 1);       // its corner pixel centre
  EXPECT_EQ(hit(99.4, 159.4), 1);  // just inside the far corner pixel
  EXPECT_EQ(hit(99.6, 100), 0);    // just below the wall's last row
  EXPECT_EQ(hit(30, 30), 1);
  EXPECT_EQ(hit(20, 20), 0);
  EXPECT_EQ(hit(50, 100), 0);
  // Hand computed world point of pixel (95, 100): x' = 5 - 1 = 4, y' = 10 - 4.75 = 5.25, w = 1.029.
  const Vec2 p = h.to_world(95, 100);
  EXPECT_NEAR(p.x(), 4.0 / 1.029, 1e-12);
  EXPECT_NEAR(p.y(), 5.25 / 1.029, 1e-12);
}

TEST(MapImport, LibpngReaderMatchesOpenCv) {
  const auto dir = make_ewap("png");
  cv::Mat colour(37, 53, CV_8UC3, cv::Scalar(0, 0, 0));  // every filter type shows up on noise
  cv::randu(colour, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::imwrite((dir / "colour.png").string(), colour);
  for (const fs::path& p : {dir / "map.png", dir / "colour.png"}) {
    const auto a = sim::read_png_gray(p.string());
    ASSERT_EQ(a.rows, p.filename() == "map.png" ? 200 : 37);
    cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    if (m.channels() == 3) {  // the reader takes the max channel
      std::vector<cv::Mat> ch;
      cv::split(m, ch);
      m = cv::max(cv::max(ch[0], ch[1]), ch[2]);
    }
    ASSERT_EQ(a.cols, m.cols);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c)
        ASSERT_EQ(a.pixels[static_cast<std::size_t>(r) * a.cols + c], m.at<std::uint8_t>(r, c))
            << p << " " << r << "," << c;
  }
  // libpng reads what the hand-written decoder could not: 16-bit samples (two-level 0 / 65535 -> 0 / 255).
  cv::Mat deep(20, 30, CV_16UC1, cv::Scalar(0));
  deep(cv::Rect(5, 5, 10, 4)).setTo(65535);
  cv::imwrite((dir / "deep.png").string(), deep);
  const auto d16 = sim::read_png_gray((dir / "deep.png").string());
  ASSERT_EQ(d16.rows, 20);
  EXPECT_EQ(d16.pixels[6 * 30 + 7], 255);
  EXPECT_EQ(d16.pixels[0], 0);
  std::ofstream(dir / "fake.png") << "not a png";
  EXPECT_THROW(sim::read_png_gray((dir / "fake.png").string()), sim::InputError);
  std::ofstream(dir / "truncated.png") << read_bytes(dir / "map.png").substr(0, 60);
  try {
    sim::read_png_gray((dir / "truncated.png").string());
    FAIL() << "a truncated PNG was accepted";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.png: "), std::string::npos) << e.what();
  }
  const std::string eth = std::string(CROWDSIGHT_SHARED_DIR) + "/data/real/eth/map.png";
  if (fs::exists(eth)) {
    const auto a = sim::read_png_gray(eth);
    const auto b = eval::read_gray_image(eth);
    EXPECT_EQ(a.rows, 480);
    EXPECT_EQ(a.cols, 640);
    EXPECT_EQ(a.pixels, b.pixels);
  }
}

TEST(CsvTracks, FiniteDifferenceVelocitiesAndInterpolation) {
  const fs::path dir = test::temp_dir("dataset_test_csv");
  write(dir / "tracks.csv", "# comment\nid,t,x,y,extra\n5,0.0,0,0,a\n5,0.5,1,0,b\n5,1.5,1,2,c\n9,2,3,3,d\n");
  const auto tracks = sim::read_tracks_csv((dir / "tracks.csv").string());
  ASSERT_EQ(tracks.size(), 2u);
  const auto& s = tracks[0].samples;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[0].velocity.x(), 2.0, 1e-12);        // (1 - 0) / 0.5
  EXPECT_NEAR(s[1].velocity.x(), 1.0 / 1.5, 1e-12);  // central: (1 - 0) / 1.5
  EXPECT_NEAR(s[1].velocity.y(), 2.0 / 1.5, 1e-12);
  EXPECT_NEAR(s[2].velocity.y(), 2.0, 1e-12);  // (2 - 0) / 1.0
  EXPECT_EQ(tracks[1].samples[0].velocity, Vec2::Zero());
  Vec2 p, v;
  ASSERT_TRUE(sim::sample_track(tracks[0], 1.0, p, v));
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_FALSE(sim::sample_track(tracks[0], -0.01, p, v));
  EXPECT_FALSE(sim::sample_track(tracks[0], 1.51, p, v));
  ASSERT_TRUE(sim::sample_track(tracks[0], 1.5, p, v));
  EXPECT_NEAR(p.y(), 2.0, 1e-12);

  write(dir / "bad.csv", "t,id,x,y\n0,1,0,0\n0.4,1,nan,0\n");
  try {
    sim::read_tracks_csv((dir / "bad.csv").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: x: not a finite number"), std::string::npos) << e.what();
  }
  write(dir / "bad.csv", "t,id,x\n");
  EXPECT_THROW(sim::read_tracks_csv((dir / "bad.csv").string()), sim::InputError);
}

TEST(DatasetScenario, EwapSectionLoadsTracksMapBoundsAndDuration) {
  const auto dir = make_ewap("scenario");
  write(dir / "replay.yaml",
        "dataset: {format: ewap, path: ., map_block_px: 1}\nrobot: {pose: [2, 3, 90]}\n"
        "lidar: {range_max: 4}\n");
  sim::Scenario s = sim::load_scenario((dir / "replay.yaml").string());
  EXPECT_EQ(s.dataset.format, sim::DatasetFormat::Ewap);
  EXPECT_TRUE(s.dataset.auto_bounds);
  EXPECT_TRUE(s.dataset.whole_recording);
  EXPECT_TRUE(s.dataset.resolved);  // the loader loads the dataset
  EXPECT_TRUE(fs::equivalent(s.dataset.path, dir));
  eval::resolve_dataset(s);  // no-op once resolved
  EXPECT_TRUE(s.dataset.resolved);
  ASSERT_EQ(s.recorded.size(), 2u);
  EXPECT_NEAR(s.recorded[1].samples.front().t, 0.0, 1e-12);  // starts at the first sample (t = 4 s)
  EXPECT_NEAR(s.recorded[0].samples.front().t, 2.0, 1e-12);  // frame 90 -> 6 s -> 2 s
  EXPECT_NEAR(s.duration, 4.0, 1e-12);
  EXPECT_EQ(s.obstacles.size(), 2u);
  EXPECT_FALSE(s.bounds.walls);
  EXPECT_LE(s.bounds.min.x(), -1.0);  // x = 0 track minus 1 m margin
  EXPECT_GE(s.bounds.max.y(), 10.0);  // y = 9 track plus 1 m

  // The robot inside the wall is caught after the map is loaded.
  const Vec2 wall = sim::Homography(test_h()).to_world(95, 100);
  write(dir / "inside.yaml", "dataset: {format: ewap, path: ., map_block_px: 1}\nrobot: {pose: [" +
                                 std::to_string(wall.x()) + ", " + std::to_string(wall.y()) + "]}\n");
  EXPECT_THROW(sim::load_scenario((dir / "inside.yaml").string()), sim::InputError);

  write(dir / "typo.yaml", "dataset: {format: ewap, path: ., mapp: x.png}\n");
  try {
    sim::load_scenario((dir / "typo.yaml").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("typo.yaml:1: dataset.mapp: unknown key (did you mean 'map'?)"),
              std::string::npos)
        << e.what();
  }
  write(dir / "nodir.yaml", "dataset: {format: ewap, path: missing}\n");
  const auto nd = sim::check_scenario_file((dir / "nodir.yaml").string());
  ASSERT_EQ(nd.size(), 1u);
  EXPECT_NE(nd[0].str().find("nodir.yaml:1: dataset.path: ewap dataset directory"), std::string::npos)
      << nd[0].str();
}

TEST(DatasetScenario, CsvSectionWithObstaclesInTheYaml) {
  const fs::path dir = test::temp_dir("dataset_test_csvscen");
  write(dir / "t.csv", "t,id,x,y\n10,1,0,0\n10.4,1,0.4,0\n10.8,1,0.8,0.1\n");
  write(dir / "s.yaml",
        "dataset: {format: csv, path: t.csv, start: 10}\nduration: 0.5\nworld: {min: [-3, -3], max: [3, 3]}\n"
        "obstacles:\n  - box: {center: [1, 1], size: [0.5, 0.5]}\n");
  sim::Scenario s = eval::load_scenario_resolved((dir / "s.yaml").string());
  ASSERT_EQ(s.recorded.size(), 1u);
  EXPECT_NEAR(s.recorded[0].samples[2].t, 0.8, 1e-9);
  EXPECT_NEAR(s.recorded[0].samples[1].velocity.x(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.duration, 0.5);
  EXPECT_TRUE(s.bounds.walls);
  EXPECT_EQ(s.obstacles.size(), 1u);
}

TEST(PredictorParams, ReadsOnlyThePredictorSection) {
  const fs::path dir = test::temp_dir("dataset_test_params");
  write(dir / "p.yaml", "predictor:\n  window_s: 2.5\n  gate_radius_m: 0.7\n");
  const auto d = eval::load_predictor_params((dir / "p.yaml").string());
  EXPECT_DOUBLE_EQ(d.window_s, 2.5);
  EXPECT_DOUBLE_EQ(d.gate_radius_m, 0.7);
  EXPECT_DOUBLE_EQ(d.retention_s, predictor::PredictorDef{}.retention_s);
  write(dir / "bad.yaml", "predictor:\n  window_s: 2.5\n  gate_radius: 0.7\n");
  try {
    eval::load_predictor_params((dir / "bad.yaml").string());
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:3: predictor.gate_radius: unknown key"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(eval::load_predictor_params((dir / "none.yaml").string()), sim::InputError);
}

// Episode rendering: pixels at known places, determinism, PNG frames and the video read back.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/render_frame.hpp>
#include <crowdsight/eval/render_video.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace cs = crowdsight;
namespace fs = std::filesystem;
using cs::eval::Rgb;

namespace {

fs::path out_dir(const std::string& name) {
  const fs::path p = fs::path(CROWDSIGHT_BINARY_DIR) / "test-output" / "report" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// A 10 x 10 m world: a box the LiDAR sees at (1.5, 0), a circle hidden behind it at (3.5, 0) (out of
/// range as well), boundary walls, a walking person, a standing one, and a person hidden behind the box.
struct Hand {
  cs::sim::Scenario scenario;
  std::vector<cs::sim::Obstacle> obstacles;

  Hand() {
    scenario.name = "hand";
    scenario.lidar.rays = 360;
    scenario.lidar.range_max = 3.0;
    cs::sim::Obstacle box;
    box.id = 0;
    box.shape.type = cs::sim::ShapeType::Box;
    box.shape.center = {1.5, 0.0};
    box.shape.half_extents = {0.3, 0.5};
    obstacles.push_back(box);
    cs::sim::Obstacle circ;
    circ.id = 1;
    circ.shape.type = cs::sim::ShapeType::Circle;
    circ.shape.center = {3.5, 0.0};
    circ.shape.radius = 0.4;
    obstacles.push_back(circ);
    cs::sim::Obstacle wall;
    wall.id = 2;
    wall.boundary = true;
    wall.shape.type = cs::sim::ShapeType::Box;
    wall.shape.center = {0.0, 5.05};
    wall.shape.half_extents = {5.1, 0.05};
    obstacles.push_back(wall);
  }

  /// Ray-cast against the box and the people (circles), analytically.
  cs::sim::Frame frame(int index) const {
    cs::sim::Frame f;
    f.index = index;
    f.time = 0.1 * index;
    const double t = f.time;
    auto person = [](int id, cs::sim::Vec2 p, cs::sim::Vec2 v, bool stationary) {
      cs::sim::PersonState s;
      s.id = id;
      s.position = p;
      s.velocity = v;
      s.stationary = stationary;
      s.preferred_speed = stationary ? 0.0 : 1.0;
      return s;
    };
    f.people = {person(0, {-1.0 + 0.5 * t, 1.2}, {0.5, 0.0}, false), person(1, {0.0, -1.5}, {0.0, 0.0}, true),
                person(2, {2.4, 0.1}, {0.0, 0.8}, false)};
    f.people[0].reacting = index % 2 == 1;
    auto& s = f.lidar.scan;
    s.angle_min = -M_PI;
    s.angle_increment = 2 * M_PI / 360;
    s.range_max = 3.0;
    s.ranges.assign(360, 3.0f);
    f.lidar.hits.assign(360, {});
    f.person_hits.assign(3, 0);
    for (int i = 0; i < 360; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const cs::sim::Vec2 d(std::cos(a), std::sin(a));
      double best = 3.0;
      cs::sim::RayHit hit;
      // Slab test against the axis-aligned box [1.2, 1.8] x [-0.5, 0.5].
      double t0 = 0, t1 = 1e9;
      bool ok = true;
      const double lo[2] = {1.2, -0.5}, hi[2] = {1.8, 0.5};
      for (int k = 0; k < 2; ++k) {
        if (std::abs(d(k)) < 1e-12) {
          if (0 < lo[k] || 0 > hi[k]) ok = false;
          continue;
        }
        double a0 = lo[k] / d(k), a1 = hi[k] / d(k);
        if (a0 > a1) std::swap(a0, a1);
        t0 = std::max(t0, a0);
        t1 = std::min(t1, a1);
      }
      if (ok && t0 <= t1 && t0 < best) {
        best = t0;
        hit = {cs::sim::HitKind::Obstacle, 0};
      }
      for (const auto& p : f.people) {
        const double b = d.dot(p.position), c = p.position.squaredNorm() - p.radius * p.radius,
                     disc = b * b - c;
        if (disc < 0) continue;
        const double r = b - std::sqrt(disc);
        if (r > 0 && r < best) {
          best = r;
          hit = {cs::sim::HitKind::Person, p.id};
        }
      }
      s.ranges[static_cast<std::size_t>(i)] = static_cast<float>(best);
      f.lidar.hits[static_cast<std::size_t>(i)] = hit;
      if (hit.kind == cs::sim::HitKind::Person) ++f.person_hits[static_cast<std::size_t>(hit.id)];
    }
    for (int h : f.person_hits) f.person_visible.push_back(h >= 2);
    f.obstacle_seen = {true, false, true};
    return f;
  }

  std::vector<cs::predictor::Prediction> predictions(double t) const {
    cs::predictor::Prediction front;
    front.id = 1;
    front.mean = {3.3, 0.2};
    front.shape << 0.09, 0.03, 0.03, 0.05;
    front.cov = front.shape;
    front.cost = 0.9;
    front.timestamp = t + 0.3;
    front.supporting_tracks = {2};
    cs::predictor::Prediction side = front;
    side.id = 2;
    side.mean = {-2.0, -2.5};
    side.kind = cs::predictor::EstimateKind::Side;
    side.cost = 0.2;
    side.supporting_tracks = {0};
    return {front, side};
  }
};

}  // namespace

TEST(ReportRender, HandFrameHasKnownPixels) {
  Hand h;
  cs::eval::FrameRenderer r(h.scenario, h.obstacles);
  const auto f = h.frame(3);
  const auto preds = h.predictions(f.time);
  const auto img = r.render(f, preds);
  ASSERT_EQ(img.width, 1920);
  ASSERT_EQ(img.height, 1080);
  ASSERT_EQ(img.bgr.size(), 1920u * 1080u * 3u);
  const cs::eval::Palette pal;
  // The seen box's centre has the seen-obstacle colour.
  const auto box = r.to_pixel(1.5, 0.0);
  EXPECT_EQ(img.at(static_cast<int>(box[0]), static_cast<int>(box[1])), pal.obstacle_seen);
  // The hidden circle is drawn in the hidden colours (base or hatching), never the seen colour.
  int hidden_px = 0, total = 0;
  for (int dy = -5; dy <= 5; ++dy)
    for (int dx = -5; dx <= 5; ++dx) {
      const auto c = r.to_pixel(3.55, -0.25);  // clear of the front prediction's ellipses
      const Rgb px = img.at(static_cast<int>(c[0]) + dx, static_cast<int>(c[1]) + dy);
      ++total;
      hidden_px += px == pal.obstacle_hidden || px == pal.obstacle_hatch ? 1 : 0;
    }
  EXPECT_GT(hidden_px, total / 2);
  // A boundary wall pixel.
  const auto wall = r.to_pixel(0.0, 5.05);
  EXPECT_EQ(img.at(static_cast<int>(wall[0]), static_cast<int>(std::lround(wall[1]))), pal.wall);
  // Floor the LiDAR does not reach (beyond 3 m) vs the visible region next to the robot.
  const auto floor = r.to_pixel(-4.3, 3.7);
  EXPECT_EQ(img.at(static_cast<int>(floor[0]), static_cast<int>(floor[1])), pal.floor);
  const auto vis = r.to_pixel(-0.55, -0.75);
  EXPECT_EQ(img.at(static_cast<int>(vis[0]), static_cast<int>(vis[1])), pal.visible);
  // The standing person is tracked (filled with the standing colour).
  const auto st = r.to_pixel(0.0, -1.5);
  EXPECT_EQ(img.at(static_cast<int>(st[0]), static_cast<int>(st[1])), pal.stationary);
  // The robot body beside its heading triangle.
  const auto rb = r.to_pixel(0.0, 0.17);
  EXPECT_EQ(img.at(static_cast<int>(rb[0]), static_cast<int>(rb[1])), pal.robot);
  // 10.5 m of world fit the 1032 px map square.
  EXPECT_NEAR(r.pixels_per_metre(), 1032.0 / 10.5, 1e-6);
  cs::eval::write_png((out_dir("hand") / "hand.png").string(), img);
}

TEST(ReportRender, SameInputSamePixels) {
  Hand h;
  cs::eval::RenderDef def;
  def.show_costmap = true;
  cs::eval::FrameRenderer a(h.scenario, h.obstacles, def), b(h.scenario, h.obstacles, def);
  for (int i = 0; i < 5; ++i) {
    const auto f = h.frame(i);
    const auto preds = h.predictions(f.time);
    const auto ia = a.render(f, preds), ib = b.render(f, preds);
    ASSERT_TRUE(ia == ib) << "frame " << i;
  }
  // The costmap layer changes pixels under the predictions, not elsewhere.
  cs::eval::FrameRenderer c(h.scenario, h.obstacles);
  const auto f = h.frame(0);
  const auto preds = h.predictions(f.time);
  const auto with = cs::eval::FrameRenderer(h.scenario, h.obstacles, def).render(f, preds);
  const auto without = c.render(f, preds);
  EXPECT_FALSE(with == without);
  const auto far = c.to_pixel(-4.3, 3.7);
  EXPECT_EQ(with.at(static_cast<int>(far[0]), static_cast<int>(far[1])),
            without.at(static_cast<int>(far[0]), static_cast<int>(far[1])));
}

TEST(ReportRender, NavOverlayIsDrawnIntoTheMapAndExplainedInTheLegend) {
  Hand h;
  h.scenario.robot.has_goal = true;
  h.scenario.robot.goal = {-3.5, 3.5};
  h.scenario.robot.goal_tolerance = 0.3;
  cs::eval::NavOverlay nav;
  nav.path = {{-4.5, -3.6}, {-3.5, -3.6}};
  for (double x : {3.5, 4.0, 4.5}) {
    cs::predictor::Pose2 p;
    p.x = x, p.y = -3.6;
    nav.rollout.push_back(p);
  }
  cs::predictor::Costmap layer;
  layer.def.resolution = 0.1;
  layer.def.width = layer.def.height = 5;
  layer.def.origin_x = -4.5;
  layer.def.origin_y = 3.0;
  layer.cells.assign(25, cs::predictor::kCostFree);
  layer.cells[2 * 5 + 2] = 254;  // the cell centred on (-4.25, 3.25)
  nav.layer = layer;
  const auto f = h.frame(3);
  const auto preds = h.predictions(f.time);
  cs::eval::FrameRenderer a(h.scenario, h.obstacles), b(h.scenario, h.obstacles);
  const auto with = a.render(f, preds, nullptr, &nav), without = b.render(f, preds);
  const cs::eval::Palette pal;
  auto at = [&](const cs::eval::Image& img, double x, double y) {
    const auto q = a.to_pixel(x, y);
    return img.at(static_cast<int>(std::lround(q[0])), static_cast<int>(std::lround(q[1])));
  };
  // All four places are bare floor beyond the LiDAR's reach without the overlay.
  for (const auto& [x, y] : {std::pair{-3.2, 3.5}, {-3.8, -3.6}, {3.8, -3.6}, {-4.25, 3.25}})
    EXPECT_EQ(at(without, x, y), pal.floor) << x << " " << y;
  EXPECT_EQ(at(with, -3.2, 3.5), pal.goal);  // the goal's ring, radius goal_tolerance
  EXPECT_EQ(at(with, -3.8, -3.6), pal.nav_path);
  EXPECT_EQ(at(with, 3.8, -3.6), pal.nav_rollout);
  // The lethal layer cell: floor blended 0.55 towards the layer colour, 255 * 0.45 + 200 * 0.55 = 225 etc.
  const Rgb cell = at(with, -4.25, 3.25);
  EXPECT_NEAR(cell.r, 225, 1);
  EXPECT_NEAR(cell.g, 115, 1);
  EXPECT_NEAR(cell.b, 225, 1);
  // The legend gains the navigation entries (the panel differs), and they fit above the colour bar: the
  // panel's last rows are still background.
  int panel_diff = 0;
  for (int y = 0; y < with.height; ++y)
    for (int x = 1100; x < with.width; ++x) panel_diff += with.at(x, y) == without.at(x, y) ? 0 : 1;
  EXPECT_GT(panel_diff, 500);
  for (int x = 1100; x < with.width; ++x) EXPECT_EQ(with.at(x, with.height - 3), (Rgb{250, 250, 250})) << x;
  // Through the recorder: the same pixels as the renderer's.
  const fs::path dir = out_dir("nav_overlay");
  cs::eval::RecordDef def;
  def.out_dir = dir.string();
  def.frames = true;
  {
    cs::eval::EpisodeRecorder rec(h.scenario, h.obstacles, def);
    for (int i = 0; i < 3; ++i) {
      const auto fi = h.frame(i);
      rec.add(fi, h.predictions(fi.time));
    }
    rec.set_nav_overlay(nav);
    rec.add(f, preds);
    rec.finish();
  }
  const cv::Mat png = cv::imread((dir / "frames" / "frame_000003.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(png.empty());
  cs::eval::FrameRenderer c(h.scenario, h.obstacles);
  for (int i = 0; i < 3; ++i) c.remember(h.frame(i));
  const auto direct = c.render(f, preds, nullptr, &nav);
  ASSERT_EQ(png.cols, direct.width);
  EXPECT_TRUE(std::equal(direct.bgr.begin(), direct.bgr.end(), png.data));
}

TEST(ReportRender, PngFramesAndVideoReadBack) {
  Hand h;
  const fs::path dir = out_dir("video");
  cs::eval::RecordDef def;
  def.out_dir = dir.string();
  def.video = true;
  def.frames = true;
  def.render.width = 960;
  def.render.height = 540;
  {
    cs::eval::EpisodeRecorder rec(h.scenario, h.obstacles, def);
    for (int i = 0; i < 12; ++i) {
      const auto f = h.frame(i);
      rec.add(f, h.predictions(f.time));
    }
    rec.finish();
    EXPECT_EQ(rec.frames_recorded(), 12);
    ASSERT_FALSE(rec.video_path().empty());
    if (!rec.message().empty()) std::cout << rec.message() << "\n";
  }
  const fs::path video = fs::exists(dir / "episode.mp4") ? dir / "episode.mp4" : dir / "episode.avi";
  ASSERT_TRUE(fs::exists(video));
  cv::VideoCapture cap(video.string());
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  cv::Mat m;
  while (cap.read(m)) {
    EXPECT_EQ(m.cols, 960);
    EXPECT_EQ(m.rows, 540);
    ++n;
  }
  EXPECT_EQ(n, 12);
  const cv::Mat png = cv::imread((dir / "frames" / "frame_000011.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 960);
  EXPECT_EQ(png.rows, 540);
}

TEST(ReportRender, SimulatedEpisodeRendersDeterministically) {
  const std::string file = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";
  auto experiment = cs::eval::load_experiment(file);
  auto& scenario = experiment.scenario;
  scenario.duration = 3.0;
  auto render = [&] {
    cs::sim::Episode ep(scenario, 7);
    cs::predictor::Predictor pred(experiment.predictor);
    cs::eval::FrameRenderer r(scenario, ep.world().obstacles());
    cs::sim::Frame f;
    cs::eval::Image last;
    int frames = 0;
    while (ep.next(f)) {
      const auto& p = pred.update(f.time, f.robot, f.tracks, f.lidar.scan);
      last = r.render(f, p, &pred.diagnostics());
      ++frames;
    }
    EXPECT_EQ(frames, 30);  // t = 0 .. 2.9 s at 10 Hz
    return last;
  };
  const auto a = render(), b = render();
  ASSERT_EQ(a.width, 1920);
  EXPECT_TRUE(a == b);
  cs::eval::write_png((out_dir("episode") / "paper_seed7.png").string(), a);
}

// The recorder draws buffered frames in parallel (TBB) from renderer copies: every PNG must equal the
// one a single renderer draws frame by frame, trails included (stride 2: skipped frames still feed them).
TEST(ReportRender, ParallelRecorderMatchesSerialRendering) {
  const std::string file = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml";
  auto experiment = cs::eval::load_experiment(file);
  auto& scenario = experiment.scenario;
  scenario.duration = 4.0;
  const fs::path dir = out_dir("parallel");
  cs::eval::RecordDef def;
  def.predictor = experiment.predictor;
  def.out_dir = dir.string();
  def.frames = true;
  def.stride = 2;
  def.render.width = 960;
  def.render.height = 540;
  def.render.show_costmap = true;
  std::vector<cs::eval::Image> serial;
  {
    cs::sim::Episode ep(scenario, 5);
    cs::predictor::Predictor pred(experiment.predictor);
    cs::eval::FrameRenderer r(scenario, ep.world().obstacles(), def.render);
    cs::eval::EpisodeRecorder rec(scenario, ep.world().obstacles(), def);
    cs::sim::Frame f;
    int i = 0;
    while (ep.next(f)) {
      const auto& p = pred.update(f.time, f.robot, f.tracks, f.lidar.scan);
      const auto img = r.render(f, p, &pred.diagnostics());
      if (i++ % 2 == 0) serial.push_back(img);
      rec.add(f, p, &pred.diagnostics());
    }
    rec.finish();
    EXPECT_EQ(rec.frames_recorded(), 20);
  }
  ASSERT_EQ(serial.size(), 20u);
  for (std::size_t k = 0; k < serial.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06zu.png", 2 * k);
    std::ifstream in(dir / "frames" / name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto want = cs::eval::encode_png(serial[k]);
    EXPECT_EQ(bytes, std::string(want.begin(), want.end())) << name;
  }
}

// The --costmap layer is visible: with it, pixels under a prediction change clearly, and the panel
// gains a legend entry.
TEST(ReportRender, CostmapLayerIsVisibleAndInTheLegend) {
  Hand h;
  const auto f = h.frame(5);
  const auto preds = h.predictions(f.time);
  ASSERT_FALSE(preds.empty());
  cs::eval::RenderDef on, off;
  on.show_costmap = true;
  cs::eval::FrameRenderer a(h.scenario, h.obstacles, on), b(h.scenario, h.obstacles, off);
  const auto with = a.render(f, preds), without = b.render(f, preds);
  // Largest colour change near a prediction's mean: the layer must move some pixel clearly.
  // preds[1] is the low-cost (0.2) side prediction in open floor; the old layer (alpha 0.55 * 1.4 v)
  // moved it by ~30, the current one (0.3 + 0.55 v) by ~80.
  const auto c = a.to_pixel(preds[1].mean.x() + 0.12, preds[1].mean.y() - 0.12);
  int best = 0;
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx) {
      const Rgb p = with.at(static_cast<int>(c[0]) + dx, static_cast<int>(c[1]) + dy);
      const Rgb q = without.at(static_cast<int>(c[0]) + dx, static_cast<int>(c[1]) + dy);
      best = std::max(best, std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b));
    }
  EXPECT_GT(best, 60);
  // The panel (right of the map) differs only by the legend entry: some panel pixel changes.
  int panel_diff = 0;
  for (int y = 0; y < with.height; y += 2)
    for (int x = with.height; x < with.width; x += 2) panel_diff += with.at(x, y) == without.at(x, y) ? 0 : 1;
  EXPECT_GT(panel_diff, 50);
}

// Recordings the project was never tuned on (issue 14): frame rates read from the velocity columns,
// automatic robot poses, connected-component maps, photo maps refused, messages naming the user's
// input, the UCY form (no map). Every recording here is small and synthetic, written by the test.
#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/eval/replay.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "dataset_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace fs = std::filesystem;
using namespace crowdsight;
using sim::Vec2;
using test::read;
using test::run;

namespace {

struct Walker {
  Vec2 start, velocity;  // m, m/s
  double t0;             // s
};

/// People walking straight lines: person k from (-4 + 0.5 k, -3 + 0.3 k) heading (cos a, sin a) with
/// a = 0.7 k rad at 1.0 + 0.1 k m/s, starting at 1.5 k s, for 8 s.
std::vector<Walker> walkers(int n = 6) {
  std::vector<Walker> w;
  for (int k = 0; k < n; ++k) {
    const double a = 0.7 * k, v = 1.0 + 0.1 * k;
    w.push_back({Vec2(-4.0 + 0.5 * k, -3.0 + 0.3 * k), v * Vec2(std::cos(a), std::sin(a)), 1.5 * k});
  }
  return w;
}

/// An ewap obsmat of `people` recorded at `fps` frames per second, annotated every `step` frames, with
/// velocity columns as ewap writes them (central differences, here exact for straight lines).
/// `H.txt` maps 20 px per metre around the origin; no map unless written by the caller.
fs::path write_ewap(const std::string& name, double fps, int step, const std::vector<Walker>& people) {
  const fs::path dir = test::new_ewap_dir("crowdsight_replay_datasets_" + name, 10);
  std::ofstream ob(dir / "obsmat.txt");
  for (std::size_t k = 0; k < people.size(); ++k) {
    const auto& w = people[k];
    const int f0 = static_cast<int>(std::lround(w.t0 * fps / step)) * step;
    for (int f = f0; f <= f0 + static_cast<int>(8.0 * fps); f += step) {
      const Vec2 p = w.start + w.velocity * ((f - f0) / fps);
      test::obsmat_row(ob, f, static_cast<int>(k) + 1, p.x(), p.y(), w.velocity.x(), w.velocity.y());
    }
  }
  return dir;
}

/// Replay `s` and compare each present person's speed over consecutive LiDAR frames with the speed of
/// its velocity columns. Returns the largest relative difference of the mean speeds.
double replayed_speed_error(const sim::Scenario& s, const std::vector<Walker>& people) {
  sim::Episode ep(s, 0);
  sim::Frame f, prev;
  bool have_prev = false;
  std::vector<double> dist(people.size(), 0.0), time(people.size(), 0.0);
  while (ep.next(f)) {
    if (have_prev)
      for (std::size_t i = 0; i < people.size(); ++i)
        if (f.people[i].present && prev.people[i].present) {
          dist[i] += (f.people[i].position - prev.people[i].position).norm();
          time[i] += f.time - prev.time;
        }
    prev = f;
    have_prev = true;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < people.size(); ++i) {
    EXPECT_GT(time[i], 4.0) << "person " << i << " replayed for too short a time";
    worst = std::max(worst, std::fabs(dist[i] / time[i] / people[i].velocity.norm() - 1.0));
  }
  return worst;
}

sim::Scenario load(const fs::path& dir, const std::string& extra = "") {
  return sim::parse_scenario("dataset: {format: ewap, path: " + dir.string() + extra + "}\n",
                             (dir / "s.yaml").string());
}

}  // namespace

// ---- 1. frame rate ---------------------------------------------------------------------------------

TEST(FrameRate, FitRecoversTheRateOfBothRecordingForms) {
  const auto people = walkers();
  // seq_eth style: 15 fps numbering, one annotation every 6 frames (0.4 s)
  const auto eth = write_ewap("fit15", 15.0, 6, people);
  const auto f15 = sim::fit_frame_rate(sim::read_ewap_obsmat((eth / "obsmat.txt").string(), 1.0));
  EXPECT_NEAR(f15.rate, 15.0, 1e-3);  // the file has 6 significant digits
  EXPECT_NEAR(f15.median_ratio, 1.0, 1e-4);
  EXPECT_EQ(f15.pairs, 6 * 19);  // 21 samples per person, 19 inner ones
  // hotel / UCY style: 25 fps video annotated every 10 frames
  const auto ucy = write_ewap("fit25", 25.0, 10, people);
  const auto f25 = sim::fit_frame_rate(sim::read_ewap_obsmat((ucy / "obsmat.txt").string(), 1.0));
  EXPECT_NEAR(f25.rate, 25.0, 1e-3);
}

TEST(FrameRate, ReplayedSpeedEqualsTheFilesVelocityAt15And25Fps) {
  const auto people = walkers();
  for (const auto& [name, fps, step] : {std::tuple{"speed15", 15.0, 6}, std::tuple{"speed25", 25.0, 10}}) {
    const auto dir = write_ewap(name, fps, step, people);
    const sim::Scenario s = load(dir);
    EXPECT_DOUBLE_EQ(s.dataset.frame_rate_used, fps) << name;
    ASSERT_FALSE(s.dataset.notes.empty());
    EXPECT_NE(s.dataset.notes[0].find("fitted from the velocity columns"), std::string::npos)
        << s.dataset.notes[0];
    EXPECT_LT(replayed_speed_error(s, people), 0.02) << name;
  }
}

TEST(FrameRate, AWrongGivenRateIsRefusedNamingTheFile) {
  const auto people = walkers();
  const auto dir = write_ewap("wrong", 25.0, 10, people);
  // The old fixed t = frame / 15 on a 25 fps recording: people would move at 0.6 x their speed.
  try {
    load(dir, ", frame_rate: 15");
    FAIL() << "a frame rate 40 % off the velocity columns was accepted";
  } catch (const sim::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("obsmat.txt: frame_rate: at 15 Hz people move at 0.6 x"), std::string::npos) << m;
    EXPECT_NE(m.find("fit 25 Hz"), std::string::npos) << m;
  }
  // Within 10 %: accepted as given (24 Hz for a 25 fps file is 4 % off).
  const sim::Scenario s = load(dir, ", frame_rate: 24");
  EXPECT_DOUBLE_EQ(s.dataset.frame_rate_used, 24.0);

  // The CLI: --frame-rate overrides, a wrong one exits 2 naming obsmat.txt, a right one runs.
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(run("replay " + dir.string() + " --frame-rate 15 --robot 0,5 --no-ablations --out " +
                    (dir / "o1").string(),
                log),
            2)
      << read(log);
  EXPECT_NE(read(log).find("obsmat.txt: frame_rate: at 15 Hz"), std::string::npos) << read(log);
  EXPECT_FALSE(fs::exists(dir / "o1" / "summary.json"));
  ASSERT_EQ(run("replay " + dir.string() + " --frame-rate 25 --robot 0,5 --no-ablations --out " +
                    (dir / "o2").string(),
                log),
            0)
      << read(log);
  EXPECT_NE(read(log).find("frame rate 25 Hz as given"), std::string::npos) << read(log);
  // A tracks CSV has times, not frame numbers: --frame-rate is refused there.
  std::ofstream(dir / "t.csv") << "t,id,x,y\n0,1,0,0\n0.4,1,0.5,0\n";
  EXPECT_EQ(run("replay " + (dir / "t.csv").string() + " --frame-rate 25 --robot 0,3 --out " +
                    (dir / "o3").string(),
                log),
            2);
  EXPECT_NE(read(log).find("--frame-rate: is for ewap recordings"), std::string::npos) << read(log);
}

TEST(FrameRate, ZeroVelocityColumnsNeedAGivenRate) {
  const auto dir = write_ewap("zerov", 25.0, 10, walkers(2));
  std::stringstream zeroed;
  std::istringstream in(read(dir / "obsmat.txt"));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double v[8];
    for (double& x : v) ls >> x;
    zeroed << v[0] << ' ' << v[1] << ' ' << v[2] << " 0 " << v[4] << " 0 0 0\n";
  }
  std::ofstream(dir / "obsmat.txt") << zeroed.str();
  try {
    load(dir);
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obsmat.txt: frame_rate: cannot infer the frame rate"),
              std::string::npos)
        << e.what();
  }
  const sim::Scenario s = load(dir, ", frame_rate: 25");
  EXPECT_NEAR(s.recorded[0].samples[3].velocity.norm(), 1.0, 1e-9);  // finite differences
}

// ---- 2. robot poses --------------------------------------------------------------------------------

namespace {

/// A stream of 8 people along y = 0 (x from -5, 1.2 m/s, one every 2 s) past a 0.5 x 1 m block at
/// x in [1, 1.5], y in [0.6, 1.6] (map.png through H: 20 px per metre).
fs::path write_stream_with_block(const std::string& name, bool with_map = true) {
  std::vector<Walker> w;
  for (int k = 0; k < 8; ++k) w.push_back({Vec2(-5.0, 0.0), Vec2(1.2, 0.0), 2.0 * k});
  const auto dir = write_ewap(name, 25.0, 10, w);
  if (with_map) {
    cv::Mat map(400, 400, CV_8UC1, cv::Scalar(0));
    map(cv::Range(168, 188), cv::Range(220, 230))
        .setTo(255);  // rows = (10 - y) / 0.05, cols = (x + 10) / 0.05
    test::write_map(dir, map);
  }
  return dir;
}

/// Nearest approach of any track to c over the scenario's duration (segments between samples).
double min_track_distance(const sim::Scenario& s, const Vec2& c) {
  double best = 1e300;
  for (const auto& tr : s.recorded)
    for (std::size_t i = 0; i < tr.samples.size(); ++i) {
      if (tr.samples[i].t > s.duration || (i > 0 && tr.samples[i - 1].t > s.duration)) continue;
      const Vec2 a = tr.samples[i].position, b = tr.samples[i ? i - 1 : 0].position;
      for (int k = 0; k <= 20; ++k) best = std::min(best, (a + (b - a) * (k / 20.0) - c).norm());
    }
  return best;
}

}  // namespace

TEST(ReplayPoses, ChosenNearTheObstacleThePeoplePassAndOutOfTheirWay) {
  const auto dir = write_stream_with_block("poses");
  const sim::Scenario s = load(dir);
  ASSERT_FALSE(s.obstacles.empty());
  const auto ch = eval::choose_poses(s, {.count = 2});
  ASSERT_EQ(ch.chosen.size(), 2u);
  EXPECT_TRUE(ch.map);
  EXPECT_GT(ch.walked_through, 0) << "grid points on the stream must be rejected";
  EXPECT_NEAR(ch.required_clearance, 0.25 + 0.2 + 0.1, 1e-12);
  for (const auto& c : ch.chosen)
    EXPECT_GT(min_track_distance(s, Vec2(c.pose.x, c.pose.y)), ch.required_clearance)
        << "someone walks through the robot at " << c.pose.x << "," << c.pose.y;
  // The best pose sees all 8 people pass next to the block, which is in LiDAR range.
  const auto& best = ch.chosen[0];
  EXPECT_EQ(best.near_obstacles, 8);
  EXPECT_EQ(best.people_in_range, 8);
  EXPECT_LT(best.obstacle_clearance, 3.0);
  // Chosen poses are at least the LiDAR range apart.
  EXPECT_GE(std::hypot(ch.chosen[1].pose.x - best.pose.x, ch.chosen[1].pose.y - best.pose.y), 3.0);
  const std::string why = eval::describe_pose_choice(ch, 3.0);
  EXPECT_NE(why.find("pose 0: "), std::string::npos) << why;
  EXPECT_NE(why.find("8 people pass within 3.0 m, 8 of them within 1.0 m of a mapped obstacle"),
            std::string::npos)
      << why;

  // The CLI chooses --poses N of them and prints why; poses.csv lists them.
  const fs::path log = dir / "log.txt";
  ASSERT_EQ(run("replay " + dir.string() + " --poses 2 --no-ablations --out " + (dir / "out").string(), log),
            0)
      << read(log);
  const std::string text = read(log);
  EXPECT_NE(text.find("poses chosen from"), std::string::npos) << text;
  EXPECT_NE(text.find("pose 1: "), std::string::npos) << text;
  const std::string poses = read(dir / "out" / "poses.csv");
  EXPECT_EQ(std::count(poses.begin(), poses.end(), '\n'), 3) << poses;
  char row[64];
  std::snprintf(row, sizeof row, "0,%.3f,%.3f,", best.pose.x, best.pose.y);
  EXPECT_NE(poses.find(row), std::string::npos) << poses << " lacks " << row;
  EXPECT_NE(run("replay " + dir.string() + " --poses 2 --robot 0,3 --out " + (dir / "o2").string(), log), 0);
}

TEST(ReplayPoses, NothingScoredIsSaidSo) {
  const auto dir = write_stream_with_block("nothing");
  const fs::path log = dir / "log.txt";
  // 3.1 m from the stream: its people's discs reach 2.9 m, inside the LiDAR's 3 m, but nothing is predicted
  // there. 3.5 m away nobody is in range, and the pose is refused (replay_test).
  ASSERT_EQ(
      run("replay " + dir.string() + " --robot -4,-3.1 --no-ablations --out " + (dir / "out").string(), log),
      0)
      << read(log);
  EXPECT_NE(run("replay " + dir.string() + " --robot -4,-3.5 --no-ablations --out " + (dir / "o3").string(),
                dir / "log3.txt"),
            0);
  EXPECT_NE(read(dir / "log3.txt").find("no recorded person comes within the LiDAR's 3 m"), std::string::npos)
      << read(dir / "log3.txt");
  const std::string text = read(log);
  EXPECT_NE(text.find("nothing scored"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.000 (0/0)"), std::string::npos) << text;
}

// ---- 3. map import: one obstacle per connected component ------------------------------------------

namespace {

/// A 400 x 400 map (20 px per metre, H as write_ewap): a filled disc of radius 0.6 m centred at
/// (2, 2) — many strips — an L of two bars touching at a corner diagonal, and a separate square.
cv::Mat component_map() {
  cv::Mat map(400, 400, CV_8UC1, cv::Scalar(0));
  cv::circle(map, cv::Point(240, 160), 12, cv::Scalar(255),
             cv::FILLED);                                    // col = (x + 10) 20, row = (10 - y) 20
  map(cv::Range(300, 304), cv::Range(100, 130)).setTo(255);  // horizontal bar
  map(cv::Range(304, 330), cv::Range(130, 134)).setTo(255);  // vertical bar, touching diagonally
  map(cv::Range(50, 60), cv::Range(50, 60)).setTo(255);      // a square
  return map;
}

sim::GrayImage to_gray(const cv::Mat& m) {
  sim::GrayImage g;
  g.rows = m.rows, g.cols = m.cols;
  g.pixels.assign(m.datastart, m.dataend);
  return g;
}

}  // namespace

TEST(MapComponents, EachConnectedComponentIsOneGroupOfConsecutiveConvexParts) {
  const auto img = to_gray(component_map());
  int count = 0;
  const sim::MapImportDef def{127, 1};
  const auto label = sim::label_components(img, def, count);
  EXPECT_EQ(count, 3);
  const sim::Homography h((Eigen::Matrix3d() << 0, 0.05, -10, -0.05, 0, 10, 0, 0, 1).finished());
  const auto parts = sim::obstacles_from_image(img, h, def);
  EXPECT_GT(parts.size(), 10u) << "the disc alone is many strips";
  std::vector<int> seen_groups;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    ASSERT_GE(parts[i].group, 0);
    if (i == 0 || parts[i].group != parts[i - 1].group) {
      EXPECT_EQ(std::count(seen_groups.begin(), seen_groups.end(), parts[i].group), 0)
          << "group not consecutive";
      seen_groups.push_back(parts[i].group);
    }
    EXPECT_EQ(parts[i].vertices.size(), 4u);  // convex quads for Box2D
  }
  EXPECT_EQ(seen_groups.size(), 3u);
}

TEST(MapComponents, ScoredAsOneObstacleSeenWhenAnyPartIsAndAtTheNearestPart) {
  const auto dir = write_ewap("components", 25.0, 10, walkers(2));
  test::write_map(dir, component_map());
  sim::Scenario s = load(dir, ", map_block_px: 1");
  ASSERT_GT(s.obstacles.size(), 10u);
  s.robot.x = 2.0, s.robot.y = 0.6;  // 0.8 m south of the disc's surface: sees its south face only
  s.duration = 1.0;
  sim::Episode ep(s, 0);
  const auto& obs = ep.world().obstacles();
  // World: entity = first part of the group.
  int disc = -1;
  for (const auto& o : obs)
    if (eval::distance_to_obstacle(o.shape, Vec2(2.0, 2.0)) == 0.0) disc = o.entity_id();
  ASSERT_GE(disc, 0);
  std::vector<int> disc_parts;
  for (const auto& o : obs)
    if (o.entity_id() == disc) disc_parts.push_back(o.id);
  ASSERT_GT(disc_parts.size(), 5u);
  EXPECT_EQ(disc_parts.front(), disc);
  sim::Frame f;
  ASSERT_TRUE(ep.next(f));
  // Only the south strips are hit by rays, yet every part of the disc counts as seen.
  int hit_parts = 0;
  for (int id : disc_parts)
    hit_parts += std::any_of(f.lidar.hits.begin(), f.lidar.hits.end(), [&](const sim::RayHit& r) {
      return r.kind == sim::HitKind::Obstacle && r.id == id;
    });
  EXPECT_GT(hit_parts, 0);
  EXPECT_LT(hit_parts, static_cast<int>(disc_parts.size())) << "the north strips should be hidden";
  for (int id : disc_parts) EXPECT_TRUE(f.obstacle_seen[static_cast<std::size_t>(id)]) << "part " << id;
  EXPECT_FALSE(eval::entity_hidden(f, {eval::EntityKind::Obstacle, disc}));
  // A point at the disc's north side: nearest entity is the disc (its first part's id), distance to the
  // nearest part (0 inside the disc).
  const eval::EvalDef def;
  const auto n = eval::nearest_entity(f, obs, Vec2(2.0, 2.5), def);
  EXPECT_EQ(n.entity.kind, eval::EntityKind::Obstacle);
  EXPECT_EQ(n.entity.id, disc);
  EXPECT_EQ(n.distance, 0.0);
  EXPECT_NEAR(eval::distance_to_entity(f, obs, {eval::EntityKind::Obstacle, disc}, Vec2(2.0, 3.0), def), 0.4,
              0.06);

  // Hidden-space occupancy (eval/README.md): the disc is one entity, known when it is seen, even in a
  // frame whose seen flag is on its first part only (the entity's flag): its hidden north cells are
  // not Static positives. With the entity unseen they are.
  const auto disc_static_cells = [&](const sim::Frame& fr) {
    eval::HiddenGrid grid(def);
    grid.build(fr, obs);
    const auto& w = grid.window();
    int count = 0;
    for (const auto& c : grid.cells()) {
      const Vec2 p{w.origin_x + (c.index % w.width + 0.5) * w.resolution,
                   w.origin_y + (c.index / w.width + 0.5) * w.resolution};
      if (c.truth == eval::CellTruth::Static && (p - Vec2(2.0, 2.0)).norm() < 0.6) ++count;
    }
    return count;
  };
  sim::Frame g = f;
  for (int id : disc_parts) g.obstacle_seen[static_cast<std::size_t>(id)] = id == disc;
  EXPECT_EQ(disc_static_cells(g), 0);
  g.obstacle_seen[static_cast<std::size_t>(disc)] = false;
  EXPECT_GT(disc_static_cells(g), 10);
  // The peak score of the entity looks near every part, not only the first, on the evaluated cells only
  // (eval/README.md 11): here in frame g, where the whole disc is unseen.
  const auto peak_with_one_cell_at = [&](const sim::Frame& fr, Vec2 p) {
    eval::HiddenGrid grid(def);
    grid.build(fr, obs);
    const auto& w = grid.window();
    std::vector<std::uint8_t> scores(static_cast<std::size_t>(w.width) * w.height, 0);
    const int q = static_cast<int>(std::floor((p.x() - w.origin_x) / w.resolution));
    const int r = static_cast<int>(std::floor((p.y() - w.origin_y) / w.resolution));
    scores[static_cast<std::size_t>(r * w.width + q)] = 200;
    return static_cast<int>(grid.peak(scores, fr, obs, {eval::EntityKind::Obstacle, disc}));
  };
  EXPECT_EQ(peak_with_one_cell_at(g, Vec2(2.02, 2.72)), 200);  // 0.1-0.2 m north of the disc, in its shadow
  EXPECT_EQ(peak_with_one_cell_at(g, Vec2(2.02, 1.52)), 200);  // inside its south edge, behind the return
  EXPECT_EQ(peak_with_one_cell_at(g, Vec2(2.02, 3.52)), 0);    // about 0.9 m away
  EXPECT_EQ(peak_with_one_cell_at(g, Vec2(2.02, 1.28)), 0);    // south of it, in front: visible, no budget
}

TEST(MapComponents, APhotographIsRefusedUnlessAThresholdIsGiven) {
  const auto dir = write_ewap("photo", 25.0, 10, walkers(2));
  cv::Mat photo(120, 160, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(photo, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(photo, photo, cv::Size(5, 5), 0);  // smooth like a picture, not noise
  test::write_map(dir, photo);
  try {
    load(dir);
    FAIL() << "a photograph was accepted as an obstacle map";
  } catch (const sim::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("map.png: map: not a two-level obstacle map"), std::string::npos) << m;
    EXPECT_NE(m.find("map_threshold"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(load(dir, ", map_threshold: 200"));
  // A two-level map with a few anti-aliased pixels (as seq_eth's) is fine without a threshold.
  cv::Mat map = component_map();
  map.at<std::uint8_t>(10, 10) = 133;
  test::write_map(dir, map);
  EXPECT_NO_THROW(load(dir));
}

// ---- 4. messages name what the user gave ----------------------------------------------------------

TEST(ReplayMessages, ErrorsAndSummaryNameTheDatasetGivenNotAGeneratedFile) {
  const auto dir = write_stream_with_block("messages");
  const fs::path log = dir / "log.txt";
  // A pose inside the block: bad input, and the message names the dataset directory.
  EXPECT_EQ(run("replay " + dir.string() + " --robot 1.25,1.1 --out " + (dir / "bad").string(), log), 2)
      << read(log);
  std::string text = read(log);
  EXPECT_EQ(text.find(".yaml"), std::string::npos) << text;
  EXPECT_NE(text.find(dir.string() + ": --robot 0 (1.25, 1.1): "), std::string::npos) << text;
  // A broken obsmat names obsmat.txt and its line.
  std::ofstream(dir / "obsmat.txt", std::ios::app) << "1 2 3\n";
  EXPECT_EQ(run("replay " + dir.string() + " --robot 0,3 --out " + (dir / "bad2").string(), log), 2);
  text = read(log);
  EXPECT_NE(text.find("obsmat.txt:"), std::string::npos) << text;
  EXPECT_EQ(text.find(".yaml"), std::string::npos) << text;
  // summary.json's scenario is the directory given.
  const auto good = write_stream_with_block("messages_ok");
  ASSERT_EQ(
      run("replay " + good.string() + " --robot 0,3 --no-ablations --out " + (good / "out").string(), log), 0)
      << read(log);
  const std::string summary = read(good / "out" / "summary.json");
  EXPECT_NE(summary.find("\"scenario\": \"" + good.string() + "\""), std::string::npos) << summary;
  EXPECT_EQ(summary.find(".yaml"), std::string::npos) << summary;
}

// ---- 6. the UCY form: obsmat in metres + H, 25 fps annotated every 10 frames, no map -------------

TEST(ReplayUcyForm, NoMapScoresAgainstPeopleOnlyAndSaysSo) {
  // Two groups crossing: 12 people, as zara/students recordings in their ewap form (no map.png).
  std::vector<Walker> w;
  for (int k = 0; k < 6; ++k) w.push_back({Vec2(-5.0, -0.6 + 0.4 * (k % 3)), Vec2(1.3, 0.0), 1.0 * k});
  for (int k = 0; k < 6; ++k) w.push_back({Vec2(5.0, -0.4 + 0.4 * (k % 3)), Vec2(-1.2, 0.1), 1.0 * k + 0.5});
  const auto dir = write_ewap("ucy", 25.0, 10, w);
  ASSERT_FALSE(fs::exists(dir / "map.png"));
  const sim::Scenario s = load(dir);
  EXPECT_DOUBLE_EQ(s.dataset.frame_rate_used, 25.0);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_LT(replayed_speed_error(s, w), 0.02);
  const fs::path log = dir / "log.txt";
  ASSERT_EQ(run("replay " + dir.string() + " --poses 2 --no-ablations --out " + (dir / "out").string(), log),
            0)
      << read(log);
  const std::string text = read(log);
  EXPECT_NE(text.find("frame rate 25 Hz, fitted"), std::string::npos) << text;
  EXPECT_NE(text.find("no obstacle map: predictions are scored against people only"), std::string::npos)
      << text;
  EXPECT_NE(text.find("no map: people can only hide people"), std::string::npos) << text;
  // No prediction is attributed to an obstacle entity.
  std::istringstream pred(read(dir / "out" / "predictions.csv"));
  std::string line;
  std::getline(pred, line);
  const auto columns = [](const std::string& l) {
    std::vector<std::string> v;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(c);
    return v;
  };
  const auto header = columns(line);
  const auto at = std::find(header.begin(), header.end(), "entity");
  ASSERT_NE(at, header.end()) << line;
  const auto col = static_cast<std::size_t>(at - header.begin());
  int rows = 0;
  while (std::getline(pred, line)) {
    ++rows;
    const auto row = columns(line);
    ASSERT_EQ(row.size(), header.size()) << line;
    const std::string& entity = row[col];
    EXPECT_TRUE(entity == "-" || entity[0] == 'p') << line;
  }
  RecordProperty("predictions", rows);
}

// ---- the real seq_eth recording, when present ------------------------------------------------------

TEST(ReplayEth, FittedRateComponentsAndPosesOnTheRealRecording) {
  const fs::path eth = fs::path(CROWDSIGHT_SHARED_DIR) / "data" / "real" / "eth";
  if (!fs::exists(eth / "obsmat.txt"))
    GTEST_SKIP() << "ETH walking-pedestrians data not found at " << eth.string() << " (see SOURCE.md there)";
  sim::Scenario s = load(eth);
  EXPECT_DOUBLE_EQ(s.dataset.frame_rate_used, 15.0);  // SOURCE.md: t = frame / 15
  const auto fit = sim::fit_frame_rate(sim::read_ewap_obsmat((eth / "obsmat.txt").string(), 1.0));
  EXPECT_NEAR(fit.rate, 15.0, 0.01);
  std::vector<int> groups;
  for (const auto& o : s.obstacles)
    if (groups.empty() || groups.back() != o.group) groups.push_back(o.group);
  // seq_eth's walls and planter edges touch: the map is 2 connected outlines in 93 convex parts.
  EXPECT_EQ(groups.size(), 2u);
  EXPECT_EQ(s.obstacles.size(), 93u);
  s.duration = 120.0;
  const auto ch = eval::choose_poses(s);
  ASSERT_EQ(ch.chosen.size(), 3u);
  for (const auto& c : ch.chosen) {
    EXPECT_GT(min_track_distance(s, Vec2(c.pose.x, c.pose.y)), ch.required_clearance);
    EXPECT_GT(c.people_in_range, 0);
  }
  EXPECT_GT(ch.chosen[0].near_obstacles, 0);
}

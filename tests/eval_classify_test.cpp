// Classification of hand-made frames: one prediction of each class, band edges, the 0.4 m boundary.
#include <crowdsight/eval/classify.hpp>

#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace crowdsight;
using eval::EntityKind;
using eval::PredClass;

namespace {

using eval::test::circle;

sim::PersonState person(int id, double x, double y) {
  sim::PersonState p;
  p.id = id;
  p.position = {x, y};
  return p;
}

predictor::Prediction pred(double x, double y, std::vector<int> support = {}) {
  predictor::Prediction p;
  p.mean = {x, y};
  p.supporting_tracks = std::move(support);
  return p;
}

// Robot at the origin; obstacle 0 hidden at (1.2, 0) r 0.3, obstacle 1 seen at (-1.2, 0) r 0.3,
// person 0 visible at (0, 2), person 1 hidden at (0, -2).
struct Scene {
  std::vector<sim::Obstacle> obstacles{circle(0, 1.2, 0.0, 0.3), circle(1, -1.2, 0.0, 0.3)};
  sim::Frame frame;
  Scene() {
    frame.people = {person(0, 0.0, 2.0), person(1, 0.0, -2.0)};
    frame.person_visible = {true, false};
    frame.obstacle_seen = {false, true};
  }
  eval::Score score(const predictor::Prediction& p, const eval::EvalDef& def = {}) const {
    return eval::score_prediction(frame, obstacles, p, def);
  }
};

}  // namespace

TEST(EvalClassify, OneOfEachClass) {
  Scene s;
  // Unseen: inside the hidden obstacle (error 0), at exactly 1.0 m -> band [1.0, 1.5).
  auto u = s.score(pred(1.0, 0.0, {0}));
  EXPECT_EQ(u.cls, PredClass::Unseen);
  EXPECT_DOUBLE_EQ(u.error, 0.0);
  EXPECT_EQ(u.band, 2);
  EXPECT_EQ(u.entity, (eval::EntityRef{EntityKind::Obstacle, 0}));
  // Obstacle: 0.1 m outside the seen obstacle's surface, 1.6 m away -> band 3.
  auto o = s.score(pred(-1.6, 0.0, {0}));
  EXPECT_EQ(o.cls, PredClass::Obstacle);
  EXPECT_NEAR(o.error, 0.1, 1e-12);
  EXPECT_EQ(o.band, 3);
  // Agent: near visible person 0, produced by someone else (track 1).
  auto a = s.score(pred(0.0, 1.75, {1}));
  EXPECT_EQ(a.cls, PredClass::Agent);
  EXPECT_NEAR(a.error, 0.05, 1e-12);
  EXPECT_EQ(a.entity, (eval::EntityRef{EntityKind::Person, 0}));
  // ... the same point supported by person 0 itself is Self (protocol v2), in both readings.
  auto self = s.score(pred(0.0, 1.75, {0, 3}));
  EXPECT_EQ(self.cls, PredClass::Self);
  EXPECT_EQ(self.cls_location, PredClass::Self);
  // ... and supported by hidden person 1, near whom it lies, it is Self too: the person who swerved
  // walked out of view, and a mark on them is not cross-agent (issue 11's review of protocol v2).
  auto hidden_own = s.score(pred(0.3, -2.0, {1}));
  EXPECT_EQ(hidden_own.cls, PredClass::Self);
  EXPECT_EQ(hidden_own.cls_location, PredClass::Self);
  EXPECT_NEAR(hidden_own.error, 0.1, 1e-12);
  // ... while 0.41 m from hidden person 1's disc it is Incorrect: error is tested first.
  EXPECT_EQ(s.score(pred(0.0, -2.61, {1})).cls, PredClass::Incorrect);
  // Unseen person: near hidden person 1.
  auto up = s.score(pred(0.3, -2.0, {0}));
  EXPECT_EQ(up.cls, PredClass::Unseen);
  EXPECT_NEAR(up.error, 0.1, 1e-12);
  // Incorrect: far from everything (nearest is person 0 at distance sqrt(2^2+0.5^2)-0.2).
  auto i = s.score(pred(2.0, 2.5, {0}));
  EXPECT_EQ(i.cls, PredClass::Incorrect);
  EXPECT_NEAR(i.error, std::hypot(2.0, 0.5) - 0.2, 1e-12);
  EXPECT_NEAR(i.distance, std::hypot(2.0, 2.5), 1e-12);
}

TEST(EvalClassify, IncorrectBoundaryIsInclusiveAtPointFourMetres) {
  Scene s;
  // Person 0 disc: centre (0,2), radius 0.2 -> surface at y = 2.2. Error 0.4 -/+ 1e-9.
  EXPECT_EQ(s.score(pred(0.0, 2.6 - 1e-9, {1})).cls, PredClass::Agent);
  EXPECT_EQ(s.score(pred(0.0, 2.6 + 1e-9, {1})).cls, PredClass::Incorrect);
  // Exactly on the threshold with dyadic numbers: error == correct_radius is correct.
  eval::EvalDef def;
  def.correct_radius = 0.375;
  def.person_radius = 0.25;
  EXPECT_EQ(s.score(pred(0.0, 2.625, {1}), def).error, 0.375);
  EXPECT_EQ(s.score(pred(0.0, 2.625, {1}), def).cls, PredClass::Agent);
  EXPECT_EQ(s.score(pred(0.0, 2.625 + 1e-12, {1}), def).cls, PredClass::Incorrect);
}

TEST(EvalClassify, BandEdges) {
  const eval::EvalDef def;
  EXPECT_EQ(eval::band_count(def), 6);
  EXPECT_EQ(eval::band_of(0.0, def), 0);
  EXPECT_EQ(eval::band_of(0.4999, def), 0);
  EXPECT_EQ(eval::band_of(0.5, def), 1);
  EXPECT_EQ(eval::band_of(1.0, def), 2);
  EXPECT_EQ(eval::band_of(2.9999, def), 5);
  EXPECT_EQ(eval::band_of(3.0, def), 5);  // 3.0 itself is in the last band
  EXPECT_EQ(eval::band_of(3.0001, def), 6);
  EXPECT_EQ(eval::band_of(std::nan(""), def), 6);
  EXPECT_EQ(eval::band_label(0, def), "0.0-0.5");
  EXPECT_EQ(eval::band_label(5, def), "2.5-3.0");
  EXPECT_EQ(eval::band_label(6, def), ">3.0");
  // Edges that need more than one decimal keep them (0.25 m bands were labelled 0.2-0.5, 0.5-0.8, ...).
  eval::EvalDef quarter = def;
  quarter.band_width = 0.25;
  EXPECT_EQ(eval::band_label(0, quarter), "0.0-0.25");
  EXPECT_EQ(eval::band_label(1, quarter), "0.25-0.5");
  EXPECT_EQ(eval::band_label(11, quarter), "2.75-3.0");
  quarter.max_range = 2.9;  // the last band is narrower
  EXPECT_EQ(eval::band_label(11, quarter), "2.75-2.9");
  Scene s;
  EXPECT_EQ(s.score(pred(0.0, 0.5)).band, 1);
  EXPECT_EQ(s.score(pred(3.5, 0.0)).band, 6);
}

TEST(EvalClassify, BoundaryWallsAreExcludedUnlessAsked) {
  Scene s;
  s.obstacles.push_back(circle(2, 2.8, 2.8, 0.5, /*boundary=*/true));
  s.frame.obstacle_seen.push_back(true);
  const auto p = pred(2.5, 2.5, {0});
  EXPECT_EQ(s.score(p).cls, PredClass::Incorrect);
  eval::EvalDef def;
  def.include_boundary = true;
  const auto w = s.score(p, def);
  EXPECT_EQ(w.cls, PredClass::Obstacle);
  EXPECT_EQ(w.entity, (eval::EntityRef{EntityKind::Obstacle, 2}));
}

TEST(EvalClassify, TiesGoToObstacleThenLowerId) {
  Scene s;
  s.frame.people.push_back(person(2, 1.2, 0.0));  // standing inside the hidden obstacle's disc
  s.frame.person_visible.push_back(true);
  const auto sc = s.score(pred(1.2, 0.0, {0}));
  EXPECT_EQ(sc.entity, (eval::EntityRef{EntityKind::Obstacle, 0}));
  EXPECT_EQ(sc.cls, PredClass::Unseen);
}

TEST(EvalClassify, PeopleOutsideTheirRecordingAreNoEntities) {
  Scene s;
  // Person 1 (hidden, at (0, -2)) leaves the recording: replays park such people far away, but they are
  // not there to be predicted at all. A prediction on the spot now names obstacle 0, the nearest present
  // entity: its surface is hypot(1.2, 2) - 0.3 = 2.03 m away.
  s.frame.people[1].present = false;
  const auto sc = s.score(pred(0.0, -2.0));
  EXPECT_EQ(sc.entity, (eval::EntityRef{EntityKind::Obstacle, 0}));
  EXPECT_NEAR(sc.error, std::hypot(1.2, 2.0) - 0.3, 1e-12);
  EXPECT_EQ(sc.cls, PredClass::Incorrect);
  s.frame.people[1].present = true;
  EXPECT_EQ(s.score(pred(0.0, -2.0)).entity, (eval::EntityRef{EntityKind::Person, 1}));
}

TEST(EvalGroundTruth, ShapeDistances) {
  sim::ObstacleDef box;
  box.type = sim::ShapeType::Box;
  box.center = {1.0, 1.0};
  box.half_extents = {0.5, 0.25};
  box.angle = std::numbers::pi / 2;  // long side now along y
  EXPECT_NEAR(eval::distance_to_obstacle(box, {1.0, 2.0}), 0.5, 1e-12);
  EXPECT_NEAR(eval::distance_to_obstacle(box, {2.0, 1.0}), 0.75, 1e-12);
  EXPECT_NEAR(eval::distance_to_obstacle(box, {1.1, 1.2}), 0.0, 1e-12);
  EXPECT_NEAR(eval::distance_to_obstacle(box, {1.25 + 0.3, 1.5 + 0.4}), 0.5, 1e-12);  // corner
  sim::ObstacleDef poly;
  poly.type = sim::ShapeType::Polygon;
  poly.vertices = {{0, 0}, {2, 0}, {0, 2}};
  EXPECT_DOUBLE_EQ(eval::distance_to_obstacle(poly, {0.5, 0.5}), 0.0);
  EXPECT_NEAR(eval::distance_to_obstacle(poly, {1.5, 1.5}), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(eval::distance_to_obstacle(poly, {-1.0, 1.0}), 1.0, 1e-12);
}

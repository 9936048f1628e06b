// Scenario loading: shipped files load, and each kind of mistake is reported with file:line: key.
#include <crowdsight/sim/scenario_loader.hpp>

#include "cli_util.hpp"  // temp_dir

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

using namespace crowdsight::sim;
using ::testing::HasSubstr;

namespace {

std::vector<Diagnostic> problems(const std::string& yaml) {
  try {
    parse_scenario(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

const char* kMinimal = "world: {min: [-5, -5], max: [5, 5]}\n";

}  // namespace

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* f : {"paper.yaml", "corridor.yaml", "crowd.yaml"}) {
    const std::string path = std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/" + f;
    const auto ds = check_scenario_file(path);
    for (const auto& d : ds) ADD_FAILURE() << d.str();
  }
}

TEST(ScenarioLoader, PaperScenarioHasThePapersSetup) {
  const Scenario s = load_scenario(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(s.name, "paper");
  EXPECT_DOUBLE_EQ(s.lidar.range_max, 3.0);
  EXPECT_EQ(s.lidar.rays, 360);
  EXPECT_NEAR(s.lidar.fov, 2 * std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(s.robot.x, 0.0);
  ASSERT_EQ(s.crowd_generators.size(), 1u);
  EXPECT_EQ(s.crowd_generators[0].count, 10);
  EXPECT_DOUBLE_EQ(s.crowd_generators[0].radius, 0.2);
  EXPECT_DOUBLE_EQ((s.bounds.max - s.bounds.min).x(), 10.0);
}

TEST(ScenarioLoader, DefaultsApplyWhenSectionsAreAbsent) {
  const Scenario s = parse_scenario(kMinimal, "t.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.dt, 0.05);
  EXPECT_DOUBLE_EQ(s.lidar.rate_hz, 10.0);
  EXPECT_EQ(s.tracker.min_hits, 2);
}

TEST(ScenarioLoader, ParsesEveryObstacleKind) {
  const Scenario s = parse_scenario(std::string(kMinimal) + R"(
obstacles:
  - circle: {center: [1, 2], radius: 0.3}
  - box: {center: [-2, 2], size: [1, 0.5], angle_deg: 90}
  - polygon: [[2, -2], [3, -2], [3, -1]]
  - wall: {from: [-4, -4], to: [-4, -2], thickness: 0.2}
  - random: {count: [2, 4], size: [0.3, 0.6], keepout: 1.5}
)",
                                    "t.yaml");
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[0].type, ShapeType::Circle);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius, 0.3);
  EXPECT_EQ(s.obstacles[0].line, 4);  // line 2 is blank, 3 is "obstacles:"
  EXPECT_EQ(s.obstacles[1].type, ShapeType::Box);
  EXPECT_NEAR(s.obstacles[1].angle, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.obstacles[1].half_extents.x(), 0.5);
  EXPECT_EQ(s.obstacles[2].vertices.size(), 3u);
  // The wall becomes a 2 m x 0.2 m box at its midpoint, rotated to vertical.
  EXPECT_DOUBLE_EQ(s.obstacles[3].center.y(), -3.0);
  EXPECT_DOUBLE_EQ(s.obstacles[3].half_extents.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.obstacles[3].half_extents.y(), 0.1);
  EXPECT_NEAR(s.obstacles[3].angle, std::numbers::pi / 2, 1e-12);
  ASSERT_EQ(s.obstacle_generators.size(), 1u);
  EXPECT_EQ(s.obstacle_generators[0].count_min, 2);
  EXPECT_EQ(s.obstacle_generators[0].count_max, 4);
  EXPECT_DOUBLE_EQ(s.obstacle_generators[0].keepout_radius, 1.5);
}

TEST(ScenarioLoader, ParsesPeopleAndPolicies) {
  const Scenario s = parse_scenario(std::string(kMinimal) + R"(
people:
  - {start: [1, 1], speed: 1.2, goals: random}
  - {start: [2, 2], waypoints: [[3, 3], [4, 4]], loop: false}
  - {start: [-2, -2], speed: 0}
  - random: {count: 3, stationary: 1, speed: [0.5, 1.0]}
)",
                                    "t.yaml");
  ASSERT_EQ(s.people.size(), 3u);
  EXPECT_EQ(s.people[0].goal_policy, GoalPolicy::RandomGoals);
  EXPECT_EQ(s.people[1].goal_policy, GoalPolicy::Waypoints);
  EXPECT_FALSE(s.people[1].loop);
  EXPECT_DOUBLE_EQ(s.people[2].speed, 0.0);
  ASSERT_EQ(s.crowd_generators.size(), 1u);
  EXPECT_EQ(s.crowd_generators[0].stationary_count, 1);
  EXPECT_DOUBLE_EQ(s.crowd_generators[0].speed_max, 1.0);
}

TEST(ScenarioLoader, UnknownKeyNamesFileLineAndKeyWithSuggestion) {
  const auto ds = problems(std::string(kMinimal) + "lidar:\n  rays: 360\n  rnage_max: 3\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "t.yaml");
  EXPECT_EQ(ds[0].line, 4);
  EXPECT_EQ(ds[0].key, "lidar.rnage_max");
  EXPECT_THAT(ds[0].message, HasSubstr("unknown key"));
  EXPECT_THAT(ds[0].message, HasSubstr("range_max"));
  EXPECT_EQ(ds[0].str(), "t.yaml:4: lidar.rnage_max: " + ds[0].message);
}

// Obstacles and people are named by their index in the file's list (a random: entry before them is
// an index too), and one broken entry does not hide the geometry problems of the others.
TEST(ScenarioLoader, ListEntriesKeepTheirFileIndexAndABrokenOneHidesNoOther) {
  const std::string head = std::string(kMinimal) + "robot: {pose: [0, 0, 0], radius: 0.25}\n";
  const std::string obstacles =
      "obstacles:\n"
      "  - random: {count: [1, 2], size: [0.4, 1.0]}\n"  // line 4
      "  - circle: {center: [0, 0], radius: 0.5}\n"      // line 5: the robot is inside
      "  - circle: {centre: [2, 2], radius: 0.5}\n";     // line 6: a typo
  auto ds = problems(head + obstacles);
  std::vector<std::string> got;
  for (const auto& d : ds) got.push_back(d.str());
  EXPECT_THAT(got, ::testing::UnorderedElementsAre(
                       "t.yaml:5: obstacles[1]: the robot is inside (or touching) this obstacle",
                       "t.yaml:6: obstacles[2].circle.center: required key is missing",
                       "t.yaml:6: obstacles[2].circle.centre: unknown key (did you mean 'center'?)"));
  // A person starting inside an obstacle names the obstacle by its file index.
  ds = problems(
      head +
      "obstacles:\n  - random: {count: [1, 2], size: [0.4, 1.0]}\n  - circle: {center: [3, 3], radius: 0.5}\n"
      "people:\n  - random: {count: 2}\n  - {start: [3, 3], goals: random}\n");
  ASSERT_EQ(ds.size(), 1u) << ds[0].str();
  EXPECT_EQ(ds[0].key, "people[1].start");
  EXPECT_EQ(ds[0].message, "person starts inside obstacles[1]");
  // Two people overlapping after a random: entry are named by their file indices too.
  ds = problems(head + "people:\n  - random: {count: 2}\n  - {start: [3, 3]}\n  - {start: [3.1, 3]}\n");
  ASSERT_EQ(ds.size(), 1u) << ds[0].str();
  EXPECT_EQ(ds[0].key, "people[2].start");
  EXPECT_THAT(ds[0].message, HasSubstr("person starts overlapping people[1] "));
}

TEST(ScenarioLoader, WrongTypeIsReported) {
  const auto ds = problems(std::string(kMinimal) + "lidar: {rays: many}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "lidar.rays");
  EXPECT_EQ(ds[0].line, 2);
  EXPECT_THAT(ds[0].message, HasSubstr("integer"));
}

TEST(ScenarioLoader, NonFiniteNumbersAreRejected) {
  const auto ds = problems(std::string(kMinimal) + "dt: .nan\nduration: .inf\n");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].key, "dt");
  EXPECT_EQ(ds[1].key, "duration");
  EXPECT_THAT(ds[0].message, HasSubstr("finite"));
}

TEST(ScenarioLoader, SyntaxErrorHasALine) {
  const auto ds = problems("world: {min: [-5, -5], max: [5, 5]\nlidar: [\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_GT(ds[0].line, 0);
  EXPECT_THAT(ds[0].message, HasSubstr("syntax"));
}

TEST(ScenarioLoader, ReportsAllProblemsInOnePass) {
  const auto ds =
      problems(std::string(kMinimal) + "lidar: {rays: 0, range_max: -1}\nrobot: {radius: abc}\nbogus: 1\n");
  EXPECT_EQ(ds.size(), 4u);
}

TEST(ScenarioLoader, GeometryProblems) {
  auto ds = problems(std::string(kMinimal) + "obstacles:\n  - circle: {center: [9, 9], radius: 0.3}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_THAT(ds[0].message, HasSubstr("outside"));
  EXPECT_EQ(ds[0].line, 3);

  ds = problems(std::string(kMinimal) + "obstacles:\n  - circle: {center: [0.1, 0], radius: 0.5}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_THAT(ds[0].message, HasSubstr("robot is inside"));

  ds = problems(std::string(kMinimal) + "obstacles:\n  - polygon: []\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_THAT(ds[0].message, HasSubstr("3 to 8 vertices"));

  ds = problems(std::string(kMinimal) + "people:\n  - random: {count: 2000}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_THAT(ds[0].message, HasSubstr("more people than fit"));
}

TEST(ScenarioLoader, MissingFileIsReported) {
  const auto ds = check_scenario_file("/nonexistent/x.yaml");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "/nonexistent/x.yaml");
  EXPECT_THAT(ds[0].message, HasSubstr("no such file"));
}

// --- reliability (issue 6): gaps found while building tests/bad_scenarios/ -----------------------

TEST(ScenarioLoader, DuplicateKeysAreRejectedWithBothLines) {
  // yaml-cpp keeps both entries and lookups see only the first: the second would be silently ignored.
  const auto ds = problems(std::string(kMinimal) + "lidar:\n  rays: 360\n  rays: 0\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].line, 4);
  EXPECT_EQ(ds[0].key, "lidar.rays");
  EXPECT_THAT(ds[0].message, HasSubstr("first given on line 3"));
}

TEST(ScenarioLoader, HugeGeneratorCountIsRejected) {
  auto ds = problems(std::string(kMinimal) + "obstacles:\n  - random: {count: [1, 900000000]}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "obstacles[0].random.count");
  EXPECT_EQ(ds[0].line, 3);
  ds = problems(std::string(kMinimal) + "obstacles:\n  - random: {count: 10000, size: 0.01, margin: 0}\n");
  EXPECT_TRUE(ds.empty()) << ds[0].str();
}

TEST(ScenarioLoader, CrossSectionChecksCarryALine) {
  auto ds = problems(std::string(kMinimal) + "dt: 0.05\nlidar:\n  rays: 10\n  rate_hz: 7.5\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "lidar.rate_hz");
  EXPECT_EQ(ds[0].line, 5);
  ds = problems(std::string(kMinimal) + "dt: 0.3\n");  // default 10 Hz LiDAR: the line of dt
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].line, 2);
  ds = problems(std::string(kMinimal) + "robot:\n  radius: 0.3\n  pose: [9, 0]\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "robot.pose");
  EXPECT_EQ(ds[0].line, 4);
  // Built in code: no line.
  Scenario s;
  s.robot.x = 99;
  const auto v = validate_scenario(s);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].line, 0);
}

TEST(ScenarioLoader, ProblemsAreReportedInFileOrder) {
  const auto ds = problems("lidar: {rays: 0}\nduration: x\nworld: {min: [-5, -5], max: [5, 5], extra: 1}\n");
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].line, 1);
  EXPECT_EQ(ds[1].line, 2);
  EXPECT_EQ(ds[2].line, 3);
}

// ---- extra top-level sections, parsed by the library that owns them (eval::Experiment) ----------

TEST(ScenarioLoaderSections, RegisteredSectionIsParsedWithTheLoadersChecks) {
  double gain = 1.0;
  bool on = false;
  int calls = 0;
  SectionParsers extra{{"extra", [&](SectionReader& r) {
                          ++calls;
                          EXPECT_EQ(r.name(), "extra");
                          EXPECT_TRUE(r.has("gain"));
                          EXPECT_FALSE(r.has("nothing"));
                          r.get_in("gain", gain, 0.0, 10.0);
                          r.get("on", on);
                          EXPECT_EQ(r.line("gain"), 3);
                          EXPECT_EQ(r.line(), 3);
                        }}};
  const Scenario s =
      parse_scenario(std::string(kMinimal) + "extra:\n  gain: 2.5\n  on: true\n", "t.yaml", extra);
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(gain, 2.5);
  EXPECT_TRUE(on);
  EXPECT_EQ(s.name, "t");
}

TEST(ScenarioLoaderSections, ProblemsInARegisteredSectionAreFileLineKey) {
  SectionParsers extra{{"extra", [](SectionReader& r) {
                          double g = 1.0;
                          r.get_in("gain", g, 0.0, 10.0);
                          if (r.has("gain")) r.error("gain", "custom problem");
                        }}};
  try {
    parse_scenario(std::string(kMinimal) + "extra:\n  gain: 20\n  gian: 1\n", "t.yaml", extra);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_THAT(w, HasSubstr("t.yaml:3: extra.gain: value 20 is out of range [0, 10]"));
    EXPECT_THAT(w, HasSubstr("t.yaml:3: extra.gain: custom problem"));
    EXPECT_THAT(w, HasSubstr("t.yaml:4: extra.gian: unknown key (did you mean 'gain'?)"));
  }
}

TEST(ScenarioLoaderSections, UnregisteredSectionIsAnUnknownKeyAndNamesGetSuggestions) {
  // The simulator alone knows no predictor: section.
  auto ds = problems(std::string(kMinimal) + "predictor: {window_s: 1}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].str(), "t.yaml:2: predictor: unknown key");
  // A registered name is suggested for a typo, even when the section is absent.
  SectionParsers extra{{"predictor", [](SectionReader&) {}}};
  try {
    parse_scenario(std::string(kMinimal) + "predicter: {window_s: 1}\n", "t.yaml", extra);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).str(), "t.yaml:2: predicter: unknown key (did you mean 'predictor'?)");
  }
}

TEST(ScenarioLoaderSections, ReadSectionsFileReadsOnlyTheGivenSections) {
  const auto dir = crowdsight::test::temp_dir("sections");
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  double w = 0;
  SectionParsers p{{"params", [&](SectionReader& r) { r.get_in("w", w, 0.0, 5.0); }, true}};
  EXPECT_TRUE(read_sections_file(write("a.yaml", "params: {w: 2}\n"), p).empty());
  EXPECT_DOUBLE_EQ(w, 2.0);
  // In a scenario the other sections are not read (not even checked).
  EXPECT_TRUE(
      read_sections_file(write("b.yaml", std::string(kMinimal) + "lidar: {bogus: 1}\nparams: {w: 3}\n"), p)
          .empty());
  EXPECT_DOUBLE_EQ(w, 3.0);
  // A parameter file holds nothing else; a required section must be there.
  auto ds = read_sections_file(write("c.yaml", "params: {w: 1}\nparms: 2\n"), p);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_THAT(ds[0].str(), HasSubstr("c.yaml:2: parms: unknown key (did you mean 'params'?)"));
  ds = read_sections_file(write("d.yaml", "other: 1\n"), p);
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_THAT(ds[0].str(), HasSubstr("d.yaml:1: params: required key is missing"));
}

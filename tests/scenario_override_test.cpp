// `--set KEY=VALUE` (sim/scenario_loader.hpp): parsed strictly, applied to the file's YAML in the one
// loader, checked like a value written in the file, and its problems blamed on the command line.
#include <crowdsight/sim/scenario_loader.hpp>

#include "cli_util.hpp"  // temp_dir

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace crowdsight::sim;
using ::testing::HasSubstr;

namespace {

const char* kMinimal = "world: {min: [-5, -5], max: [5, 5]}\n";

std::vector<Diagnostic> load(const std::string& yaml, const Overrides& o, Scenario* out = nullptr) {
  return check_scenario_text(yaml, "t.yaml", out, {}, true, o);
}

Diagnostic parse_error(const std::string& text) {
  try {
    parse_override(text);
  } catch (const InputError& e) {
    return e.diagnostics().at(0);
  }
  ADD_FAILURE() << "'" << text << "' was accepted";
  return {};
}

}  // namespace

TEST(ScenarioOverride, ParsesKeyAndValue) {
  const Override o = parse_override("walker.model=orca");
  EXPECT_EQ(o.key, "walker.model");
  EXPECT_EQ(o.value, "orca");
  EXPECT_EQ(o.label(), "--set walker.model=orca");
  const Override eq = parse_override("name=a=b");  // the first '=' splits
  EXPECT_EQ(eq.key, "name");
  EXPECT_EQ(eq.value, "a=b");
  EXPECT_EQ(parse_override("duration=").value, "");
  EXPECT_EQ(parse_override("walker.social_force.tau=0.5").key, "walker.social_force.tau");
  EXPECT_EQ(parse_override("obstacles[12].circle.radius=0.5").key, "obstacles[12].circle.radius");
  EXPECT_EQ(parse_override("people[0]={start: [1, 2], goal: [3, 4]}").value, "{start: [1, 2], goal: [3, 4]}");
}

TEST(ScenarioOverride, MalformedIsRefusedNamingTheOption) {
  for (const char* bad :
       {"walker.model", "=orca", ".model=orca", "walker.=orca", "walker..model=orca", "walker model=orca",
        "people[].speed=1", "people[a].speed=1", "[0].speed=1", "people[0]speed=1", "people[0=1",
        "people.[0]=1", "people[0].=1", "people[-1]=1", "people[1234567890]=1"}) {
    const Diagnostic d = parse_error(bad);
    EXPECT_EQ(d.file, "--set") << bad;
    EXPECT_THAT(d.message, HasSubstr("expected KEY=VALUE")) << bad;
    EXPECT_THAT(d.message, HasSubstr(bad)) << bad;
  }
}

TEST(ScenarioOverride, SetsAValueTheFileDoesNotHave) {
  Scenario s;
  ASSERT_TRUE(load(kMinimal, {}, &s).empty());
  EXPECT_EQ(s.walker.model, WalkerModelKind::Reactive);
  ASSERT_TRUE(
      load(kMinimal, {parse_override("walker.model=orca"), parse_override("duration=7.5")}, &s).empty());
  EXPECT_EQ(s.walker.model, WalkerModelKind::Orca);
  EXPECT_EQ(s.walker.route, RouteMode::Auto);  // route is the file's: auto = A* for orca
  EXPECT_DOUBLE_EQ(s.duration, 7.5);
}

TEST(ScenarioOverride, ReplacesTheFilesValueAndKeepsItsNeighbours) {
  const std::string yaml = std::string(kMinimal) + "walker: {model: social_force, route: straight}\n";
  Scenario s;
  ASSERT_TRUE(load(yaml, {parse_override("walker.model=orca")}, &s).empty());
  EXPECT_EQ(s.walker.model, WalkerModelKind::Orca);
  EXPECT_EQ(s.walker.route, RouteMode::Straight);
  // Later overrides win.
  ASSERT_TRUE(
      load(yaml, {parse_override("walker.model=orca"), parse_override("walker.model=reactive")}, &s).empty());
  EXPECT_EQ(s.walker.model, WalkerModelKind::Reactive);
}

TEST(ScenarioOverride, BadValueIsCheckedLikeTheFileAndBlamesTheOption) {
  const auto ds = load(kMinimal, {parse_override("walker.model=orcaa")});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].str(),
            "--set walker.model=orcaa: walker.model: expected reactive, social_force or orca, got 'orcaa'");
  // The origin given by a caller (suite --walker-models) is what the message names.
  const auto dm = load(kMinimal, {{"walker.model", "x", "--walker-models x"}});
  ASSERT_EQ(dm.size(), 1u);
  EXPECT_EQ(dm[0].file, "--walker-models x");
  EXPECT_EQ(dm[0].line, 0);
  // Range checks and types, too.
  const auto dd = load(kMinimal, {parse_override("duration=abc")});
  ASSERT_EQ(dd.size(), 1u);
  EXPECT_EQ(dd[0].file, "--set duration=abc");
  EXPECT_EQ(dd[0].key, "duration");
}

TEST(ScenarioOverride, UnknownKeyGetsDidYouMean) {
  const auto ds = load(kMinimal, {parse_override("walker.modle=orca")});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "--set walker.modle=orca");
  EXPECT_THAT(ds[0].message, HasSubstr("did you mean 'model'"));
  const auto dt = load(kMinimal, {parse_override("walkers.model=orca")});  // a new unknown section
  ASSERT_EQ(dt.size(), 1u);
  EXPECT_EQ(dt[0].file, "--set walkers.model=orca");
}

TEST(ScenarioOverride, FileProblemsStayTheFiles) {
  const std::string yaml = std::string(kMinimal) + "durration: 5\n";
  const auto ds = load(yaml, {parse_override("walker.model=orca")});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "t.yaml");
  EXPECT_EQ(ds[0].line, 2);
}

TEST(ScenarioOverride, CannotDescendIntoAScalar) {
  const auto ds = load(std::string(kMinimal) + "duration: 5\n", {parse_override("duration.x=1")});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "--set duration.x=1");
  EXPECT_THAT(ds[0].message, HasSubstr("is not a mapping"));
  const auto dy = load(kMinimal, {parse_override("walker.model=[")});
  ASSERT_EQ(dy.size(), 1u);
  EXPECT_THAT(dy[0].message, HasSubstr("not valid YAML"));
}

TEST(ScenarioOverride, TextIsStableForHashing) {
  EXPECT_EQ(overrides_text({}), "");
  EXPECT_EQ(overrides_text({parse_override("walker.model=orca"), parse_override("duration=4")}),
            "walker.model=orca\nduration=4\n");
}

namespace {
const char* kTwoObstacles =
    "world: {min: [-5, -5], max: [5, 5]}\n"
    "obstacles:\n"
    "  - circle: {center: [2, 2], radius: 0.3}\n"
    "  - box: {center: [-2, 2], size: [0.4, 0.4]}\n";
}  // namespace

TEST(ScenarioOverride, SetsAListEntryByItsIndexInTheFile) {
  Scenario s;
  ASSERT_TRUE(load(kTwoObstacles, {parse_override("obstacles[0].circle.radius=0.7")}, &s).empty());
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius, 0.7);
  EXPECT_DOUBLE_EQ(s.obstacles[1].half_extents.x(), 0.2);  // the other entry is the file's
  // A whole entry, as a flow value: the box becomes a circle.
  ASSERT_TRUE(
      load(kTwoObstacles, {parse_override("obstacles[1]={circle: {center: [-2, 2], radius: 0.5}}")}, &s)
          .empty());
  EXPECT_EQ(s.obstacles[1].type, ShapeType::Circle);
  EXPECT_DOUBLE_EQ(s.obstacles[1].radius, 0.5);
}

TEST(ScenarioOverride, AListEntryMustExistAndItsProblemsAreTheCommandLines) {
  const auto beyond = load(kTwoObstacles, {parse_override("obstacles[2].circle.radius=0.7")});
  ASSERT_EQ(beyond.size(), 1u);
  EXPECT_EQ(beyond[0].file, "--set obstacles[2].circle.radius=0.7");
  EXPECT_EQ(beyond[0].key, "obstacles");
  EXPECT_THAT(beyond[0].message, HasSubstr("has 2 entries in the file, no [2]"));
  const auto absent = load(kMinimal, {parse_override("people[0].speed=1")});
  ASSERT_EQ(absent.size(), 1u);
  EXPECT_EQ(absent[0].key, "people");
  EXPECT_THAT(absent[0].message, HasSubstr("is not in the file"));
  const auto not_list = load(kTwoObstacles, {parse_override("world[0]=1")});
  ASSERT_EQ(not_list.size(), 1u);
  EXPECT_EQ(not_list[0].key, "world");
  EXPECT_THAT(not_list[0].message, HasSubstr("is not a list in the file"));
  // A bad value in an entry is checked like the file's and blamed on the --set, with the entry's key.
  const auto bad = load(kTwoObstacles, {parse_override("obstacles[1].box.size=[0.4, -1]")});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].file, "--set obstacles[1].box.size=[0.4, -1]");
  EXPECT_EQ(bad[0].line, 0);
  EXPECT_THAT(bad[0].key, ::testing::StartsWith("obstacles[1]"));
}

TEST(ScenarioOverride, ProblemsAreBlamedOnTheOverrideThatCausedThem) {
  const std::string yaml =
      "world: {min: [-5, -5], max: [5, 5]}\nobstacles:\n  - circle: {center: [2, 0], radius: 0.5}\n"
      "robot: {pose: [0, 0]}\n";
  const auto path = crowdsight::test::temp_dir("blame") / "blame.yaml";
  std::ofstream(path) << yaml;
  auto check = [&](const std::string& set) {
    return check_scenario_file(path.string(), nullptr, {}, {parse_override(set)});
  };
  // A key the override added to an entry: the entry's problem is the --set's, not line 3's.
  auto ds = check("obstacles[0].radius=0.3");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "--set obstacles[0].radius=0.3");
  EXPECT_EQ(ds[0].line, 0);
  EXPECT_EQ(ds[0].key, "obstacles[0]");
  // A conflict elsewhere keeps its line and says what was applied.
  ds = check("robot.pose[0]=2");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].line, 3);
  EXPECT_EQ(ds[0].key, "obstacles[0]");
  EXPECT_NE(ds[0].message.find("(with --set robot.pose[0]=2 applied)"), std::string::npos) << ds[0].message;
  // Without overrides nothing is added.
  EXPECT_TRUE(check_scenario_file(path.string(), nullptr, {}, {}).empty());
}

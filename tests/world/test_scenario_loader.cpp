// Scenario loading: the paper room as scenarios/paper_room.ini describes it, defaults, overrides and the checks.
#include <gtest/gtest.h>

#include "error_message.h"
#include "lightnav/common/error.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/world/scenario_writer.h"

using namespace lightnav;

namespace {
const std::string kPaperRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

std::string loadError(const std::string& text) {
  return test::errorMessageOf([&] { world::scenarioFromConfig(Config::fromText(text, "t.ini")); });
}
const std::string kMinimal = "[room]\nsize = 6 4\n[car]\nstart = 0 0 0\n[target.a]\npose = 2 1\n";
}  // namespace

TEST(ScenarioLoader, PaperRoomMatchesTheDesign) {
  const world::Scenario s = world::loadScenario(kPaperRoom);
  EXPECT_EQ(s.name, "paper_room");
  EXPECT_DOUBLE_EQ(s.room.size_x, 10);
  ASSERT_EQ(s.obstacles.size(), 9u);
  for (const auto& o : s.obstacles) {
    EXPECT_EQ(o.shape, world::ObstacleShape::Table);
    EXPECT_DOUBLE_EQ(o.length, 1.0);
    EXPECT_TRUE(std::abs(o.center.x) == 3 || o.center.x == 0);
    EXPECT_TRUE(std::abs(o.center.y) == 3 || o.center.y == 0);
  }
  ASSERT_EQ(s.targets.size(), 4u);
  EXPECT_EQ(s.targets[0].name, "t0");
  EXPECT_DOUBLE_EQ(s.targets[1].position.x, 1.5);
  EXPECT_DOUBLE_EQ(s.targets[1].position.y, -1.5);
  EXPECT_DOUBLE_EQ(s.car.start.x, -4);
  EXPECT_NEAR(s.car.start.theta, kPi / 4, 1e-12);
}

TEST(ScenarioLoader, DefaultsAndOverrides) {
  const world::Scenario s = world::scenarioFromConfig(Config::fromText(kMinimal, "t.ini"));
  EXPECT_DOUBLE_EQ(s.car.safe_radius, 0.25);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.run.planner, "cbf");
  Config c = Config::fromText(kMinimal, "t.ini");
  const auto o = world::parseOverride("car.v_max=0.3");
  c.set(o.section, o.key, o.value);
  EXPECT_DOUBLE_EQ(world::scenarioFromConfig(c).car.v_max, 0.3);
  const auto dotted = world::parseOverride("planner.cbf.dt = 0.02");
  EXPECT_EQ(dotted.section, "planner.cbf");
  EXPECT_EQ(dotted.key, "dt");
  EXPECT_EQ(dotted.value, "0.02");
  EXPECT_THROW(world::parseOverride("nodot=1"), Error);
}

TEST(ScenarioLoader, SemanticChecksNameSectionAndKey) {
  EXPECT_NE(loadError(kMinimal + "[obstacle.b]\ncenter = 0 0\n").find("[car] start: (0, 0) is inside obstacle 'b'"), std::string::npos);
  EXPECT_NE(loadError(kMinimal + "[target.far]\npose = 9 0\n").find("[target.far] pose"), std::string::npos);
  EXPECT_NE(loadError(kMinimal + "[obstacle.b]\ncenter = 2.9 -1.5\n").find("reaches outside the room"), std::string::npos);
  EXPECT_NE(loadError("[room]\nsize = 6 4\n[car]\nstart = 0 0 0\n").find("no target"), std::string::npos);
  EXPECT_NE(loadError(kMinimal + "[car]\n").find("appears twice"), std::string::npos);
  EXPECT_NE(loadError(kMinimal + "[obstacle.m]\ncenter = -2 1\nsize = .3 .3 .3\npath = -2 1 2 1\n").find("[obstacle.m] speed"), std::string::npos);
}

TEST(ScenarioLoader, MovingObstacleShuttlesBackAndForth) {
  world::Obstacle o;
  o.path = {{0, 0}, {2, 0}, {2, 1}};
  o.speed = 1.0;
  EXPECT_NEAR(o.centerAt(1.0).x, 1.0, 1e-12);
  EXPECT_NEAR(o.centerAt(2.5).y, 0.5, 1e-12);
  EXPECT_NEAR(o.centerAt(3.5).y, 0.5, 1e-12);  // on its way back
  EXPECT_NEAR(o.centerAt(6.0).x, 0.0, 1e-12);  // back at the start
}

// `run --set` rewrites the scenario (scenarioToIni) before applying the overrides: every section the
// model does not own must come through as given (the [render] and [faults] keys used to be dropped).
TEST(ScenarioLoader, SectionsNoModuleOwnsAreUnknown) {
  // Without a schema only world's own sections are known; a schema adds its owners' sections and
  // asks each owner to validate its own.
  const std::string text = kMinimal + "[vslam]\nfeatures = 800\n";
  EXPECT_THROW(world::scenarioFromConfig(Config::fromText(text, "t.ini")), Error);
  int asked = 0;
  world::ScenarioSchema schema;
  schema.sections.push_back({"vslam", "test", [&](const world::Scenario& sc) {
                               ++asked;
                               EXPECT_EQ(sc.config.value("vslam", "features"), "800");
                             }});
  world::scenarioFromConfig(Config::fromText(text, "t.ini"), schema);
  EXPECT_EQ(asked, 1);
}

TEST(ScenarioLoader, WritingKeepsEveryAlgorithmSection) {
  const std::string text = kMinimal +
                           "[render]\nnoise = false\n[faults]\ndrop_probability = 0.1\n[vslam]\nfeatures = 800\n"
                           "[teb]\ndt_ref = 0.25\n[planner.cbf]\ndt = 0.05\n";
  // The algorithm sections belong to modules above world: here they are accepted unread.
  world::ScenarioSchema schema;
  for (const char* sec : {"render", "vslam", "teb", "planner.cbf"})
    schema.sections.push_back({sec, "test", [](const world::Scenario&) {}});
  const world::Scenario s = world::scenarioFromConfig(Config::fromText(text, "t.ini"), schema);
  const world::Scenario back = world::scenarioFromConfig(Config::fromText(world::scenarioToIni(s), "t.ini"), schema);
  for (const auto& [section, key] : std::vector<std::pair<std::string, std::string>>{
           {"render", "noise"}, {"faults", "drop_probability"}, {"vslam", "features"}, {"teb", "dt_ref"},
           {"planner.cbf", "dt"}})
    EXPECT_EQ(back.config.value(section, key), s.config.value(section, key)) << "[" << section << "] " << key;
  EXPECT_EQ(world::scenarioToIni(back), world::scenarioToIni(s));
}

// A walker (walk = R): its path is drawn from the scenario seed, stays within R of its centre and clear
// of the static obstacles, lasts the run, and is the same on every load and after writing the INI.
TEST(ScenarioLoader, AWalkerWalksInsideItsDiscClearOfTablesFromTheSeed) {
  const std::string text = "[scenario]\nseed = 7\n[room]\nsize = 8 8\n[car]\nstart = -3 -3 0\n[target.a]\npose = 3 3\n"
                           "[run]\nmax_time = 60\n"
                           "[obstacle.table]\nshape = table\ncenter = 0.5 0\nsize = 1 1 0.75\n"
                           "[obstacle.walker]\ncenter = -1 0\nsize = 0.4 0.4 0.5\nwalk = 2\nspeed = 0.2\n";
  const world::Scenario s = world::scenarioFromConfig(Config::fromText(text, "t.ini"));
  const world::Obstacle& w = s.obstacles[1];
  ASSERT_TRUE(w.isMoving());
  double length = 0;
  for (std::size_t i = 0; i < w.path.size(); ++i) {
    EXPECT_LE((w.path[i] - Vec2{-1, 0}).norm(), 2 + 1e-9);
    if (i > 0) length += (w.path[i] - w.path[i - 1]).norm();
  }
  EXPECT_GE(length, 0.2 * 60);  // it never turns back along its path within the run
  EXPECT_NEAR((w.path.front() - Vec2{-1, 0}).norm(), 0, 1e-12);
  // Its footprint never overlaps the table (every 0.1 s of the run), though its disc covers half the table.
  for (double t = 0; t <= 60; t += 0.1) EXPECT_GT(s.obstacles[0].distanceAt(w.centerAt(t), 0), 0.2) << t;
  // Same seed, same walk; after writing and reading the INI too; another seed, another walk.
  EXPECT_EQ(world::scenarioFromConfig(Config::fromText(text, "t.ini")).obstacles[1].path.size(), w.path.size());
  const world::Scenario back = world::scenarioFromConfig(Config::fromText(world::scenarioToIni(s), "t.ini"));
  ASSERT_EQ(back.obstacles[1].path.size(), w.path.size());
  for (std::size_t i = 0; i < w.path.size(); ++i) EXPECT_EQ(back.obstacles[1].path[i].x, w.path[i].x);
  std::string other = text;
  other.replace(other.find("seed = 7"), 8, "seed = 8");
  EXPECT_NE(world::scenarioFromConfig(Config::fromText(other, "t.ini")).obstacles[1].path[1].x, w.path[1].x);
}

TEST(ScenarioLoader, AWalkerThatCannotWalkIsNamedByItsKey) {
  const std::string base = kMinimal + "[obstacle.w]\ncenter = -1 0\nsize = 0.3 0.3 0.3\n";
  EXPECT_NE(loadError(base + "walk = 1.9\nspeed = 0.2\n").find("[obstacle.w] walk: 1.9 m around (-1, 0) reaches outside the room"),
            std::string::npos);
  EXPECT_NE(loadError(base + "walk = 1\n").find("[obstacle.w] speed"), std::string::npos);
  EXPECT_NE(loadError(base + "walk = 0.1\nspeed = 0.2\n").find("[obstacle.w] walk"), std::string::npos);
  EXPECT_NE(loadError(base + "walk = 0.5\nspeed = 0.2\npath = -1 0 1 0\n").find("[obstacle.w] "), std::string::npos);
  // Boxed in: tables all around its small disc.
  EXPECT_NE(loadError(base + "walk = 0.5\nspeed = 0.2\n[obstacle.t1]\ncenter = -1 0.75\nsize = 3 1 1\n[obstacle.t2]\ncenter = -1 -0.75\nsize = 3 1 1\n"
                             "[obstacle.t3]\ncenter = -0.2 0\nsize = 1 1 1\n[obstacle.t4]\ncenter = -1.8 0\nsize = 1 1 1\n")
                .find("[obstacle.w] walk: no leg"),
            std::string::npos);
}

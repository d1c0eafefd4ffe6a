#include "lightnav/world/scenario_loader.h"

#include <algorithm>
#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/common/random.h"
#include "lightnav/world/faults.h"
#include "random_walk.h"

namespace lightnav::world {
namespace {

const std::string kObstaclePrefix = "obstacle.";
const std::string kTargetPrefix = "target.";

std::string suffixAfter(const std::string& s, const std::string& prefix) { return s.substr(prefix.size()); }

void readScenarioSection(ConfigSection sec, Scenario& s) {
  s.name = sec.text("name", s.name);
  if (s.name.empty() || s.name.find_first_of("/\\ \t") != std::string::npos)
    sec.fail("name", "'" + s.name + "' is not usable in file names (expected letters, digits, '_', '-')");
  s.seed = std::uint64_t(sec.integer("seed", 1, 0, (1ll << 62)));
  sec.rejectUnreadKeys();
}

void readRoom(ConfigSection sec, Room& r) {
  const auto size = sec.requiredNumbers("size", 2, 2, "x-extent y-extent in metres", NumberRule::positiveValue());
  r.size_x = size[0];
  r.size_y = size[1];
  r.wall_height = sec.number("wall_height", r.wall_height, NumberRule::positiveValue());
  sec.rejectUnreadKeys();
}

void readCar(ConfigSection sec, CarSpec& c) {
  const auto pos = NumberRule::positiveValue();
  c.length = sec.number("length", c.length, pos);
  c.width = sec.number("width", c.width, pos);
  c.safe_radius = sec.number("safe_radius", c.safe_radius, pos);
  c.v_max = sec.number("v_max", c.v_max, pos);
  c.omega_max = sec.number("omega_max", c.omega_max, pos);
  const auto start = sec.requiredNumbers("start", 3, 3, "x y yaw_deg");
  c.start = {start[0], start[1], wrapToPi(deg2rad(start[2]))};
  const double halfDiag = halfDiagonal(c.length, c.width);
  if (c.safe_radius < halfDiag)
    sec.fail("safe_radius", formatNumber(c.safe_radius) + " does not enclose the car body (expected >= " +
                                formatNumber(halfDiag) + ", half its diagonal)");
  sec.rejectUnreadKeys();
}

void readCamera(ConfigSection sec, CameraSpec& c) {
  c.width = int(sec.integer("width", c.width, 16, 8192));
  c.height = int(sec.integer("height", c.height, 16, 8192));
  c.hfov = deg2rad(sec.number("hfov_deg", rad2deg(c.hfov), NumberRule::between(10, 170)));
  c.rate_hz = sec.number("rate_hz", c.rate_hz, NumberRule::between(0.1, 1000));
  const auto m = sec.numbers("mount", {c.mount_x, c.mount_y, c.mount_z, rad2deg(c.mount_pitch)}, 4, 4,
                             "x y z pitch_deg on the car");
  c.mount_x = m[0];
  c.mount_y = m[1];
  c.mount_z = m[2];
  c.mount_pitch = deg2rad(m[3]);
  if (c.mount_z <= 0) sec.fail("mount", "z = " + formatNumber(c.mount_z) + " is not above the floor (expected z > 0)");
  sec.rejectUnreadKeys();
}

Obstacle readObstacle(ConfigSection sec) {
  Obstacle o;
  o.name = suffixAfter(sec.name(), kObstaclePrefix);
  const std::string shape = sec.choice("shape", "box", {"table", "box", "cylinder"});
  o.shape = shape == "table" ? ObstacleShape::Table : shape == "box" ? ObstacleShape::Box : ObstacleShape::Cylinder;
  const auto size = sec.numbers("size", {1.0, 1.0, 0.75}, 3, 3, "length width height in metres",
                                NumberRule::positiveValue());
  o.length = size[0];
  o.width = size[1];
  o.height = size[2];
  if (o.shape == ObstacleShape::Cylinder && o.length != o.width)
    sec.fail("size", "a cylinder needs equal length and width (expected diameter diameter height)");
  o.yaw = deg2rad(sec.number("yaw_deg", 0.0));
  o.mapped = sec.flag("mapped", true);
  const auto path = sec.numbers("path", {}, 0, std::size_t(-1), "x1 y1 x2 y2 ... waypoints in metres");
  if (path.size() % 2 != 0 || path.size() == 2)
    sec.fail("path", "got " + std::to_string(path.size()) +
                         " numbers (expected an even count, at least 4: x1 y1 x2 y2 ...)");
  for (std::size_t i = 0; i + 1 < path.size(); i += 2) o.path.push_back({path[i], path[i + 1]});
  o.speed = sec.number("speed", 0.0, NumberRule::atLeast(0));
  o.walk_radius = sec.number("walk", 0.0, NumberRule::atLeast(0));
  if (o.walk_radius > 0 && !o.path.empty()) sec.fail("walk", "set together with a path (expected one of path or walk)");
  const bool moves = !o.path.empty() || o.walk_radius > 0;
  if (moves && o.speed <= 0) sec.fail("speed", "missing or 0 for an obstacle with a path or a walk (expected > 0 m/s)");
  if (!moves && o.speed > 0) sec.fail("speed", "set but there is no path or walk (expected a path = x1 y1 x2 y2 ... or walk = R)");
  if (o.walk_radius > 0 && o.walk_radius < kMinWalkLeg)
    sec.fail("walk", formatNumber(o.walk_radius) + " m leaves no room for legs of " + formatNumber(kMinWalkLeg) +
                         " m (expected 0 or >= " + formatNumber(kMinWalkLeg) + " m)");
  // A moving obstacle starts at its first waypoint; a static one needs a centre.
  if (o.path.empty()) {
    const auto c = sec.requiredNumbers("center", 2, 2, "x y in metres");
    o.center = {c[0], c[1]};
  } else {
    if (sec.has("center")) sec.fail("center", "set for a moving obstacle (expected no center: it starts at the first path point)");
    sec.accept("center");
    o.center = o.path.front();
  }
  sec.rejectUnreadKeys();
  return o;
}

Target readTarget(ConfigSection sec) {
  Target t;
  t.name = suffixAfter(sec.name(), kTargetPrefix);
  const auto p = sec.requiredNumbers("pose", 2, 3, "x y [yaw_deg]");
  t.position = {p[0], p[1]};
  if (p.size() == 3) t.yaw = wrapToPi(deg2rad(p[2]));
  sec.rejectUnreadKeys();
  return t;
}

// A planner's name: one of `known` (the registry above this module) or, with none known, any name.
std::string readPlannerName(ConfigSection& sec, const std::string& key, const std::string& def,
                            const std::vector<std::string>& known) {
  if (!known.empty()) return sec.choice(key, def, known);
  const std::string v = sec.text(key, def);
  if (v.empty() || v.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    sec.fail(key, "'" + v + "' is not a planner's name (expected lower-case letters, digits, '_')");
  return v;
}

void readRun(ConfigSection sec, RunSpec& r, const ScenarioSchema& schema) {
  r.localization = sec.choice("localization", r.localization, {"truth", "vslam"});
  r.planner = readPlannerName(sec, "planner", r.planner, schema.planners);
  r.local_planner = readPlannerName(sec, "local_planner", r.local_planner, schema.local_planners);
  r.max_time = sec.number("max_time", r.max_time, NumberRule::positiveValue());
  r.control_rate_hz = sec.number("control_rate_hz", r.control_rate_hz, NumberRule::between(1, 1000));
  r.physics_rate_hz = sec.number("physics_rate_hz", r.physics_rate_hz, NumberRule::between(1, 10000));
  const double ratio = r.physics_rate_hz / r.control_rate_hz;
  if (ratio < 1 || std::abs(ratio - std::round(ratio)) > 1e-9)
    sec.fail("physics_rate_hz", formatNumber(r.physics_rate_hz) +
                                    " is not a whole multiple of control_rate_hz (expected k * " +
                                    formatNumber(r.control_rate_hz) + ")");
  r.goal_tolerance = sec.number("goal_tolerance", r.goal_tolerance, NumberRule::positiveValue());
  r.goal_yaw_tolerance = deg2rad(sec.number("goal_yaw_tolerance_deg", rad2deg(r.goal_yaw_tolerance),
                                            NumberRule::between(0.1, 180)));
  r.stop_on_collision = sec.flag("stop_on_collision", r.stop_on_collision);
  r.deadlock_time = sec.number("deadlock_time", r.deadlock_time, NumberRule::positiveValue());
  r.tracking_latency = sec.number("tracking_latency", r.tracking_latency, NumberRule::between(0, 1));
  r.threads = int(sec.integer("threads", r.threads, 0, 64));
  r.target = sec.text("target", "");  // checked, and defaulted to the first target, once those are read
  sec.rejectUnreadKeys();
}

// Distance from p to the inside of the room's walls (negative outside).
double wallClearance(const Room& room, const Vec2& p) {
  return std::min({p.x - room.minX(), room.maxX() - p.x, p.y - room.minY(), room.maxY() - p.y});
}

// A walker's whole disc (grown by its footprint's reach) inside the room, checked before its walk is
// drawn so that a disc too large is named by its `walk` key, not by a waypoint.
void checkWalksInsideRoom(const Scenario& s) {
  for (const Obstacle& o : s.obstacles) {
    if (o.walk_radius <= 0) continue;
    const double reach = o.walk_radius + halfDiagonal(o.length, o.width);
    if (wallClearance(s.room, o.center) < reach)
      s.config.fail(kObstaclePrefix + o.name, "walk",
                    formatNumber(o.walk_radius) + " m around (" + formatNumber(o.center.x) + ", " + formatNumber(o.center.y) +
                        ") reaches outside the room (expected at most " +
                        formatNumber(std::max(0.0, wallClearance(s.room, o.center) - (reach - o.walk_radius))) + " m)");
  }
}

// Every walker's path, each from its own random stream (the scenario seed and the walker's index
// among the obstacles), so that the draws of one walk never depend on how many another made.
void drawWalks(Scenario& s) {
  constexpr std::uint64_t kWalkStream = 0x7761'6c6b;  // "walk"
  const Random walks = Random(s.seed).split(kWalkStream);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    Obstacle& o = s.obstacles[i];
    if (o.walk_radius <= 0) continue;
    o.path = randomWalkPath(o, s.obstacles, s.run.max_time, walks.split(i), s.config, kObstaclePrefix + o.name);
  }
}

void checkPoseIsFree(const Scenario& s, const std::string& section, const std::string& key, const Vec2& p) {
  const double r = s.car.safe_radius;
  if (wallClearance(s.room, p) < r)
    s.config.fail(section, key,
                  "(" + formatNumber(p.x) + ", " + formatNumber(p.y) +
                      ") is outside the room or closer than the car's safe radius to a wall (expected inside x in [" +
                      formatNumber(s.room.minX() + r) + ", " + formatNumber(s.room.maxX() - r) + "], y in [" +
                      formatNumber(s.room.minY() + r) + ", " + formatNumber(s.room.maxY() - r) + "])");
  for (const auto& o : s.obstacles) {
    if (o.distanceAt(p, 0.0) < r)
      s.config.fail(section, key,
                    "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ") is inside obstacle '" + o.name +
                        "' or within the car's safe radius " + formatNumber(r) +
                        " m of it (expected a free position)");
  }
}

}  // namespace

ConfigOverride parseOverride(const std::string& text) {
  const auto eq = text.find('=');
  const std::string lhs = eq == std::string::npos ? text : text.substr(0, eq);
  const auto dot = lhs.rfind('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == lhs.size())
    throw Error("--set " + text + ": malformed (expected SECTION.KEY=VALUE, e.g. car.v_max=0.4)");
  return {trim(lhs.substr(0, dot)), trim(lhs.substr(dot + 1)), trim(text.substr(eq + 1))};
}

const std::vector<std::string>& worldScenarioSections() {
  static const std::vector<std::string> names = {"scenario", "room", "car", "camera", "run", "faults"};
  return names;
}

Scenario scenarioFromConfig(const Config& cfg, const ScenarioSchema& schema) {
  std::vector<std::string> names = worldScenarioSections();
  std::vector<std::string> prefixes = {kObstaclePrefix, kTargetPrefix};
  for (const SectionOwner& o : schema.sections) (o.section.back() == '.' ? prefixes : names).push_back(o.section);
  cfg.rejectUnknownSections(names, prefixes);
  Scenario s;
  s.source = cfg.source();
  s.config = cfg;
  readScenarioSection(cfg.section("scenario"), s);
  readRoom(cfg.section("room"), s.room);
  readCar(cfg.section("car"), s.car);
  readCamera(cfg.section("camera"), s.camera);
  readRun(cfg.section("run"), s.run, schema);
  for (const auto& name : cfg.sections()) {
    if (name.rfind(kObstaclePrefix, 0) == 0) s.obstacles.push_back(readObstacle(cfg.section(name)));
    if (name.rfind(kTargetPrefix, 0) == 0) s.targets.push_back(readTarget(cfg.section(name)));
  }
  checkWalksInsideRoom(s);
  drawWalks(s);
  validateScenario(s);
  if (s.run.target.empty()) {
    s.run.target = s.targets.front().name;
    cfg.section("run").text("target", s.run.target);  // the effective value (Config::effective)
  } else if (!s.findTarget(s.run.target)) {
    std::vector<std::string> names;
    for (const auto& t : s.targets) names.push_back(t.name);
    cfg.fail("run", "target", "'" + s.run.target + "' is not a [target.NAME] of the scenario" +
                                  didYouMeanHint(s.run.target, names));
  }
  // The faults are the simulated rig's to apply; read here so that a bad [faults] is bad input.
  s.faults = FaultSpec::load(cfg);
  if (s.faults.kidnap_time) checkPoseIsFree(s, "faults", "kidnap_pose", s.faults.kidnap_pose.position());
  // With the true pose (truth) there is no belief to be wrong: the offset is the tracker's start.
  if (s.faults.pose_offset > 0 && s.run.localization != "vslam")
    cfg.fail("faults", "pose_offset", "needs [run] localization = vslam (the offset is where the tracker believes it starts)");
  for (const SectionOwner& o : schema.sections) o.validate(s);
  return s;
}

void validateScenario(const Scenario& s) {
  if (s.targets.empty())
    throw Error(s.source + ": [target.NAME] pose: no target (expected at least one [target.NAME] section)");
  for (const auto& o : s.obstacles) {
    const std::string sec = kObstaclePrefix + o.name;
    std::vector<Vec2> pts;
    for (const auto& c : o.footprintAt(0).corners()) pts.push_back(c);
    for (const auto& w : o.path) {
      for (const auto& c : OrientedRect{w, o.length, o.width, o.yaw}.corners()) pts.push_back(c);
    }
    for (const auto& p : pts) {
      if (wallClearance(s.room, p) < 0)
        s.config.fail(sec, o.path.empty() ? "center" : "path",
                      "the obstacle reaches outside the room (expected its footprint inside x in [" +
                          formatNumber(s.room.minX()) + ", " + formatNumber(s.room.maxX()) + "], y in [" +
                          formatNumber(s.room.minY()) + ", " + formatNumber(s.room.maxY()) + "])");
    }
  }
  checkPoseIsFree(s, "car", "start", s.car.start.position());
  for (const auto& t : s.targets) checkPoseIsFree(s, kTargetPrefix + t.name, "pose", t.position);
}

Scenario loadScenario(const std::string& path, const std::vector<ConfigOverride>& overrides,
                      const ScenarioSchema& schema) {
  Config cfg = Config::fromFile(path);
  for (const auto& o : overrides) cfg.set(o.section, o.key, o.value);
  return scenarioFromConfig(cfg, schema);
}

}  // namespace lightnav::world

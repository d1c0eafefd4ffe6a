#include "lightnav/sim/simulator.h"

#include <box2d/box2d.h>

#include <cmath>

namespace lightnav::sim {
namespace {

// Box2D puts a skin of b2_polygonRadius around every polygon and reports contacts when skins touch.
// Shrinking each box by that skin makes a contact begin when the true rectangles touch.
b2PolygonShape skinCompensatedBox(double length, double width, const b2Vec2& center, float angle) {
  b2PolygonShape box;
  const float hx = std::max(float(length / 2) - b2_polygonRadius, 0.5f * b2_linearSlop);
  const float hy = std::max(float(width / 2) - b2_polygonRadius, 0.5f * b2_linearSlop);
  box.SetAsBox(hx, hy, center, angle);
  return box;
}

class ContactCounter : public b2ContactListener {
 public:
  explicit ContactCounter(const b2Body* car) : car_(car) {}
  void BeginContact(b2Contact* c) override {
    if (involvesCar(c)) {
      ++begun;
      ++touching;
      if (speed_before_step > Simulator::kMovingSpeed) ++begun_moving;
    }
  }
  void EndContact(b2Contact* c) override {
    if (involvesCar(c) && touching > 0) --touching;
  }
  int begun = 0;
  int begun_moving = 0;  // of `begun`: the car was moving as it came into the contact
  int touching = 0;
  // The car body's speed (m/s) as the previous step left it, before the next command overwrites it:
  // how fast the car really moved into a contact the next step begins.
  double speed_before_step = 0;

 private:
  bool involvesCar(b2Contact* c) const {
    return c->GetFixtureA()->GetBody() == car_ || c->GetFixtureB()->GetBody() == car_;
  }
  const b2Body* car_;
};

}  // namespace

struct Simulator::Impl {
  const world::Scenario scenario;  // a copy: the simulator outlives nothing it was given
  b2World world{b2Vec2(0, 0)};
  b2Body* car = nullptr;
  std::vector<b2Body*> movers;           // kinematic bodies, parallel to moverIndex
  std::vector<std::size_t> moverIndex;   // index into scenario.obstacles
  std::unique_ptr<ContactCounter> contacts;
  double t = 0;
  double v = 0, omega = 0;

  explicit Impl(const world::Scenario& s) : scenario(s) {
    addWalls();
    addObstacles();
    addCar(s.car.start);
    contacts = std::make_unique<ContactCounter>(car);
    world.SetContactListener(contacts.get());
  }

  void addWalls() {
    const auto& r = scenario.room;
    const double th = 0.2;  // wall thickness (m), outside the room's inner extent
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* walls = world.CreateBody(&def);
    const double w = r.size_x + 2 * th, h = r.size_y + 2 * th;
    const b2PolygonShape sides[4] = {
        skinCompensatedBox(w, th, b2Vec2(0, float(r.maxY() + th / 2)), 0),
        skinCompensatedBox(w, th, b2Vec2(0, float(r.minY() - th / 2)), 0),
        skinCompensatedBox(th, h, b2Vec2(float(r.maxX() + th / 2), 0), 0),
        skinCompensatedBox(th, h, b2Vec2(float(r.minX() - th / 2), 0), 0)};
    for (const auto& s : sides) walls->CreateFixture(&s, 0.0f);
  }

  void addObstacles() {
    for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
      const auto& o = scenario.obstacles[i];
      b2BodyDef def;
      def.type = o.isMoving() ? b2_kinematicBody : b2_staticBody;
      def.position.Set(float(o.center.x), float(o.center.y));
      def.angle = float(o.yaw);
      b2Body* body = world.CreateBody(&def);
      if (o.shape == world::ObstacleShape::Cylinder) {
        b2CircleShape disc;
        disc.m_radius = float(o.length / 2);
        body->CreateFixture(&disc, 0.0f);
      } else {
        const b2PolygonShape box = skinCompensatedBox(o.length, o.width, b2Vec2(0, 0), 0);
        body->CreateFixture(&box, 0.0f);
      }
      if (o.isMoving()) {
        movers.push_back(body);
        moverIndex.push_back(i);
      }
    }
  }

  void addCar(const Pose2& start) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(float(start.x), float(start.y));
    def.angle = float(start.theta);
    def.bullet = true;  // continuous collision: the car never tunnels through a thin leg
    car = world.CreateBody(&def);
    const b2PolygonShape box = skinCompensatedBox(scenario.car.length, scenario.car.width, b2Vec2(0, 0), 0);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.density = 1.0f;
    fd.friction = 0.0f;
    fd.restitution = 0.0f;
    car->CreateFixture(&fd);
  }
};

Simulator::Simulator(const world::Scenario& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
Simulator::~Simulator() = default;

void Simulator::setCommand(double v, double omega) {
  impl_->v = v;
  impl_->omega = omega;
}

void Simulator::step(double dt) {
  Impl& im = *impl_;
  im.contacts->speed_before_step = double(im.car->GetLinearVelocity().Length());
  const float theta = im.car->GetAngle();
  im.car->SetLinearVelocity(b2Vec2(float(im.v * std::cos(theta)), float(im.v * std::sin(theta))));
  im.car->SetAngularVelocity(float(im.omega));
  for (std::size_t k = 0; k < im.movers.size(); ++k) {
    const Vec2 next = im.scenario.obstacles[im.moverIndex[k]].centerAt(im.t + dt);
    const b2Vec2 now = im.movers[k]->GetPosition();
    im.movers[k]->SetLinearVelocity(b2Vec2(float((next.x - now.x) / dt), float((next.y - now.y) / dt)));
  }
  im.world.Step(float(dt), 8, 3);
  im.t += dt;
}

double Simulator::time() const { return impl_->t; }
double Simulator::commandedSpeed() const { return impl_->v; }
double Simulator::commandedTurnRate() const { return impl_->omega; }

Pose2 Simulator::carPose() const {
  const b2Vec2 p = impl_->car->GetPosition();
  return {double(p.x), double(p.y), wrapToPi(double(impl_->car->GetAngle()))};
}

double Simulator::carSpeed() const {
  const b2Vec2 vel = impl_->car->GetLinearVelocity();
  const double th = impl_->car->GetAngle();
  return vel.x * std::cos(th) + vel.y * std::sin(th);
}

double Simulator::carTurnRate() const { return impl_->car->GetAngularVelocity(); }
int Simulator::collisionCount() const { return impl_->contacts->begun; }
int Simulator::collisionsWhileMovingCount() const { return impl_->contacts->begun_moving; }
bool Simulator::inContact() const { return impl_->contacts->touching > 0; }
double Simulator::clearance() const { return carClearance(impl_->scenario, carPose(), impl_->t); }

double Simulator::timeToCollision(double horizon_s) const {
  const Pose2 p = carPose();
  const double v = carSpeed();
  return carTimeToCollision(impl_->scenario, p, Vec2{v * std::cos(p.theta), v * std::sin(p.theta)}, impl_->t, horizon_s);
}

std::vector<OrientedRect> Simulator::obstacleFootprints() const {
  std::vector<OrientedRect> out;
  for (const auto& o : impl_->scenario.obstacles) out.push_back(o.footprintAt(impl_->t));
  return out;
}

void Simulator::setCarPose(const Pose2& pose) {
  impl_->car->SetTransform(b2Vec2(float(pose.x), float(pose.y)), float(pose.theta));
}

}  // namespace lightnav::sim

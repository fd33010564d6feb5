#include "physics/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lockstep::physics {
namespace {

// Box2D works in single precision; these are the only conversions.
Vec toVec(const b2Vec2& v) {
  return {v.x, v.y};
}
b2Vec2 toB2(const Vec& v) {
  return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}

}  // namespace

struct World::Impl {
  const core::Problem* problem;
  WorldDef def;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;  // anchor of the floor's friction joints
  b2Body* walls = nullptr;   // a body of its own: bodies joined by a joint do not collide
  std::vector<b2Body*> robots, objects;
  std::vector<b2Joint*> welds;       // per robot: the weld to its carried object
  std::vector<int> carried;          // per robot: object index or -1
  std::vector<std::uint8_t> failed;  // per robot: its drive failed (Fault::Kind::Stall)
  std::uint64_t steps = 0;

  b2Body* disc(const Vec& at, double radius, double mass, std::uint16_t category,
               std::uint16_t mask, double friction) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = toB2(at);
    bd.fixedRotation = true;
    b2Body* b = world.CreateBody(&bd);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = static_cast<float>(mass / (M_PI * radius * radius));
    fd.friction = 0.0f;
    fd.filter.categoryBits = category;
    fd.filter.maskBits = mask;
    b->CreateFixture(&fd);
    b2FrictionJointDef jd;
    jd.Initialize(ground, b, b->GetWorldCenter());
    jd.maxForce = static_cast<float>(friction * b->GetMass() * 9.81);
    jd.maxTorque = 0.0f;
    world.CreateJoint(&jd);
    return b;
  }
};

namespace {
constexpr std::uint16_t kWall = 1, kRobot = 2, kObject = 4;
}  // namespace

World::World(const core::Problem& problem, const WorldDef& def) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.problem = &problem;
  w.def = def;
  const core::Workspace& ws = problem.workspace;
  b2BodyDef gd;
  w.ground = w.world.CreateBody(&gd);
  w.walls = w.world.CreateBody(&gd);
  // Continuous collision only matters when a robot moves a fair part of its radius in a step;
  // at warehouse speeds it never does, and it costs a time-of-impact pass every step.
  w.world.SetContinuousPhysics(problem.physics.maxSpeed * problem.physics.timeStepSeconds >
                               0.25 * problem.physics.robotRadius);
  // Walls: each row's runs of blocked cells become one box; the bounds are four thin boxes.
  const double s = ws.cellSize();
  const core::Box bounds = ws.bounds();
  auto box = [&](double x0, double y0, double x1, double y1) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>((x1 - x0) / 2), static_cast<float>((y1 - y0) / 2),
                   b2Vec2(static_cast<float>((x0 + x1) / 2), static_cast<float>((y0 + y1) / 2)),
                   0.0f);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.filter.categoryBits = kWall;
    w.walls->CreateFixture(&fd);
  };
  for (int r = 0; r < ws.rows(); ++r) {
    int c = 0;
    while (c < ws.cols()) {
      if (ws.isFree({r, c})) {
        ++c;
        continue;
      }
      const int c0 = c;
      while (c < ws.cols() && !ws.isFree({r, c})) ++c;
      const double y1 = bounds.maxY - r * s, y0 = y1 - s;
      box(bounds.minX + c0 * s, y0, bounds.minX + c * s, y1);
    }
  }
  const double t = 0.1 * s;
  box(bounds.minX - t, bounds.minY - t, bounds.maxX + t, bounds.minY);
  box(bounds.minX - t, bounds.maxY, bounds.maxX + t, bounds.maxY + t);
  box(bounds.minX - t, bounds.minY, bounds.minX, bounds.maxY);
  box(bounds.maxX, bounds.minY, bounds.maxX + t, bounds.maxY);
  for (const auto& r : problem.robots)
    w.robots.push_back(w.disc(ws.centre(r.start), problem.physics.robotRadius,
                              problem.physics.robotMassKg, kRobot, kWall | kRobot,
                              problem.physics.robotFriction));
  for (const auto& o : problem.objects)
    w.objects.push_back(w.disc(ws.centre(o.start), problem.physics.objectRadius,
                               problem.physics.objectMassKg, kObject, kWall,
                               problem.physics.objectFriction));
  w.welds.assign(problem.robots.size(), nullptr);
  w.carried.assign(problem.robots.size(), -1);
  w.failed.assign(problem.robots.size(), 0);
  for (std::size_t r = 0; r < problem.robots.size(); ++r)
    if (!problem.robots[r].initiallyPresent) setActive(core::RobotId::fromIndex(r), false);
}

World::~World() = default;

void World::step() {
  impl_->world.Step(static_cast<float>(impl_->problem->physics.timeStepSeconds),
                    impl_->def.velocityIterations, impl_->def.positionIterations);
  ++impl_->steps;
}

double World::time() const {
  return static_cast<double>(impl_->steps) * impl_->problem->physics.timeStepSeconds;
}

double World::timeStep() const {
  return impl_->problem->physics.timeStepSeconds;
}

Vec World::robotPosition(core::RobotId r) const {
  return toVec(impl_->robots[r.index()]->GetPosition());
}

Vec World::robotVelocity(core::RobotId r) const {
  return toVec(impl_->robots[r.index()]->GetLinearVelocity());
}

Vec World::objectPosition(core::ObjectId o) const {
  return toVec(impl_->objects[o.index()]->GetPosition());
}

double World::robotMass(core::RobotId r) const {
  const Impl& w = *impl_;
  double m = w.robots[r.index()]->GetMass();
  if (w.carried[r.index()] >= 0)
    m += w.objects[static_cast<std::size_t>(w.carried[r.index()])]->GetMass();
  return m;
}

void World::drive(core::RobotId r, const Vec& v) {
  Impl& w = *impl_;
  if (w.failed[r.index()]) return;
  b2Body* b = w.robots[r.index()];
  const core::PhysicsParams& ph = w.problem->physics;
  Vec vel = v;
  const double speed = std::hypot(vel.x(), vel.y());
  if (speed > ph.maxSpeed) vel *= ph.maxSpeed / speed;
  const double m = robotMass(r);
  const double dt = ph.timeStepSeconds;
  Vec force = m * (vel - toVec(b->GetLinearVelocity())) / dt;
  // The floor's rolling resistance is compensated on top of the acceleration limit.
  const double limit = m * (ph.maxAccel + ph.robotFriction * 9.81);
  const double f = std::hypot(force.x(), force.y());
  if (f > limit) force *= limit / f;
  // A robot at rest asked to stay at rest is left alone, so that Box2D can put it to sleep
  // (a sleeping body costs no solver work).
  const double push = std::hypot(force.x(), force.y());
  if (push < 1e-4 * m && !b->IsAwake()) return;
  b->ApplyForceToCenter(toB2(force), push >= 1e-4 * m);
}

void World::attach(core::RobotId r, core::ObjectId o) {
  Impl& w = *impl_;
  b2Body* rb = w.robots[r.index()];
  b2Body* ob = w.objects[o.index()];
  ob->SetTransform(rb->GetPosition(), 0.0f);
  ob->SetLinearVelocity(rb->GetLinearVelocity());
  // Lifted: it no longer touches walls, and the floor no longer holds it.
  for (b2JointEdge* je = ob->GetJointList(); je;) {
    b2Joint* j = je->joint;
    je = je->next;
    if (j->GetType() == e_frictionJoint) static_cast<b2FrictionJoint*>(j)->SetMaxForce(0.0f);
  }
  b2WeldJointDef wd;
  wd.Initialize(rb, ob, rb->GetPosition());
  wd.collideConnected = false;
  w.welds[r.index()] = w.world.CreateJoint(&wd);
  w.carried[r.index()] = static_cast<int>(o.index());
}

void World::release(core::RobotId r) {
  Impl& w = *impl_;
  if (w.carried[r.index()] < 0) return;
  b2Body* ob = w.objects[static_cast<std::size_t>(w.carried[r.index()])];
  w.world.DestroyJoint(w.welds[r.index()]);
  w.welds[r.index()] = nullptr;
  w.carried[r.index()] = -1;
  ob->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  for (b2JointEdge* je = ob->GetJointList(); je; je = je->next)
    if (je->joint->GetType() == e_frictionJoint)
      static_cast<b2FrictionJoint*>(je->joint)->SetMaxForce(
          static_cast<float>(w.problem->physics.objectFriction * ob->GetMass() * 9.81));
}

void World::setActive(core::RobotId r, bool active) {
  impl_->robots[r.index()]->SetEnabled(active);
}

void World::place(core::ObjectId o, const Vec& at) {
  Impl& w = *impl_;
  for (std::size_t r = 0; r < w.carried.size(); ++r)
    if (w.carried[r] == static_cast<int>(o.index())) release(core::RobotId::fromIndex(r));
  b2Body* b = w.objects[o.index()];
  b->SetTransform(toB2(at), 0.0f);
  b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
}

void World::failDrive(core::RobotId r) {
  Impl& w = *impl_;
  w.failed[r.index()] = 1;
  b2Body* b = w.robots[r.index()];
  for (b2JointEdge* je = b->GetJointList(); je; je = je->next)
    if (je->joint->GetType() == e_frictionJoint)
      static_cast<b2FrictionJoint*>(je->joint)->SetMaxForce(
          static_cast<float>(w.def.lockedWheelFriction * b->GetMass() * 9.81));
  b->SetAwake(true);
}

void World::push(core::RobotId r, const Vec& impulse) {
  impl_->robots[r.index()]->ApplyLinearImpulseToCenter(toB2(impulse), true);
}

std::optional<core::ObjectId> World::load(core::RobotId r) const {
  const int o = impl_->carried[r.index()];
  if (o < 0) return std::nullopt;
  return core::ObjectId::fromIndex(static_cast<std::size_t>(o));
}

bool World::touching(core::RobotId r) const {
  for (const b2ContactEdge* ce = impl_->robots[r.index()]->GetContactList(); ce; ce = ce->next)
    if (ce->contact->IsTouching()) return true;
  return false;
}

}  // namespace lockstep::physics

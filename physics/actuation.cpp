#include "physics/actuation.hpp"

#include <algorithm>
#include <cmath>

#include "physics/controller.hpp"

namespace lockstep::physics {

Actuator::Actuator(const core::Problem& problem, const SimulationDef& def)
    : wall0_(std::chrono::steady_clock::now()),
      problem_(problem),
      def_(def),
      world_(problem, def.world),
      lane_(sideOffset(problem.workspace, problem.physics.robotRadius, def.laneOffset)),
      holder_(problem.objects.size(), -1) {
  sampleEvery_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(def.sampleSeconds / world_.timeStep())));
}

Vec Actuator::target(const core::Event& e) const {
  if (e.kind == core::ActionKind::Move) return laneTarget(problem_.workspace, e.from, e.to, lane_);
  if (e.kind == core::ActionKind::Pick) return world_.objectPosition(e.object);
  return problem_.workspace.centre(e.from);
}

bool Actuator::arrived(const core::Event& e) const {
  const Vec at = world_.robotPosition(e.robot);
  if (e.kind == core::ActionKind::Move) return cellAt(problem_.workspace, at) == e.to;
  const ActuationDef& a = def_.actuation;
  const double s = problem_.workspace.cellSize();
  const double d = distance(target(e), at);
  const Vec v = world_.robotVelocity(e.robot);
  const bool still = std::hypot(v.x(), v.y()) < a.stillSpeed;
  return (d < a.reachCells * s && still) ||
         (e.kind == core::ActionKind::Drop && d < a.dropReachCells * s);
}

double Actuator::remaining(const core::Event& e) const {
  return distance(target(e), world_.robotPosition(e.robot));
}

double Actuator::stalled(ProgressWatch& watch, const core::Event& e) const {
  return watch.stalled(world_.time(), remaining(e), def_.actuation.progressMetres);
}

std::string Actuator::blockedReason(const core::Event& e) const {
  const core::Workspace& ws = problem_.workspace;
  const auto c = cellAt(ws, world_.robotPosition(e.robot));
  return problem_.robots[e.robot.index()].name + " is blocked: no progress for " +
         std::to_string(def_.stuckSeconds) + " s on its way to " +
         ws.regionName(e.kind == core::ActionKind::Move ? e.to : e.from) + " (from " +
         (c ? ws.regionName(*c) : "outside the map") + ")";
}

double Actuator::timeLimit(std::size_t expectedEvents) const {
  const ActuationDef& a = def_.actuation;
  return def_.maxTimeSeconds > 0 ? def_.maxTimeSeconds
                                 : a.timeLimitBaseSeconds + a.timeLimitSecondsPerEvent *
                                                                static_cast<double>(expectedEvents);
}

void Actuator::pick(core::RobotId r, core::ObjectId o) {
  world_.attach(r, o);
  holder_[o.index()] = static_cast<int>(r.index());
}

void Actuator::drop(core::RobotId r, core::ObjectId o) {
  world_.release(r);
  holder_[o.index()] = -1;
}

void Actuator::place(core::ObjectId o, core::RegionId to) {
  holder_[o.index()] = -1;
  world_.place(o, problem_.workspace.centre(to));
}

void Actuator::record(const core::Event& e) {
  res_.events.push_back(e);
  res_.eventTimes.push_back(world_.time());
}

void Actuator::sample(const std::vector<std::uint8_t>& present) {
  res_.samples.push_back(snapshot(present));
}

Sample Actuator::snapshot(const std::vector<std::uint8_t>& present) const {
  Sample smp;
  smp.t = world_.time();
  for (std::size_t r = 0; r < problem_.robots.size(); ++r) {
    smp.robots.push_back(world_.robotPosition(core::RobotId::fromIndex(r)));
    smp.present.push_back(present[r]);
  }
  for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
    smp.objects.push_back(world_.objectPosition(core::ObjectId::fromIndex(o)));
    smp.holder.push_back(holder_[o]);
  }
  return smp;
}

void Actuator::step(const std::vector<std::uint8_t>& present) {
  world_.step();
  if (++steps_ % sampleEvery_ == 0) sample(present);
}

void Actuator::close(SimulationResult& r, const std::vector<std::uint8_t>& present) const {
  r.samples.push_back(snapshot(present));
  r.simulatedSeconds = world_.time();
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

SimulationResult Actuator::result(const std::vector<std::uint8_t>& present) const {
  SimulationResult r = res_;
  close(r, present);
  return r;
}

SimulationResult Actuator::finish(const std::vector<std::uint8_t>& present) {
  SimulationResult r = std::move(res_);
  close(r, present);
  return r;
}

}  // namespace lockstep::physics

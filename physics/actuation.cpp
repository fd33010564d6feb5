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
      holder_(problem.objects.size(), -1),
      commanded_(problem.robots.size(), Vec::Zero()),
      quietSince_(problem.robots.size(), -1.0) {
  sampleEvery_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(def.sampleSeconds / world_.timeStep())));
}

Vec Actuator::target(const core::Event& e) const {
  if (e.kind == core::ActionKind::Move) return laneTarget(problem_.workspace, e.from, e.to, lane_);
  if (e.kind == core::ActionKind::Pick) return world_.objectPosition(e.object);
  return problem_.workspace.centre(e.from);
}

Vec Actuator::steer(const core::Event& e) const {
  const core::RegionId next = e.kind == core::ActionKind::Move ? e.to : e.from;
  if (const auto back = wayBack(problem_.workspace, world_.robotPosition(e.robot), e.from, next))
    return *back;
  return target(e);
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
  return distance(steer(e), world_.robotPosition(e.robot));
}

double Actuator::stalled(ProgressWatch& watch, const core::Event& e) const {
  const double left = remaining(e);
  watch.aimAt(steer(e), world_.time(), left);
  return watch.stalled(world_.time(), left, def_.actuation.progressMetres);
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

void Actuator::drive(core::RobotId r, const Vec& v) {
  commanded_[r.index()] = v;
  world_.drive(r, v);
}

bool Actuator::unresponsive(core::RobotId r) const {
  const double since = quietSince_[r.index()];
  return since >= 0.0 && world_.time() - since >= def_.actuation.driveFaultSeconds;
}

std::optional<core::ObjectId> Actuator::lostLoad(core::RobotId r) const {
  for (std::size_t o = 0; o < holder_.size(); ++o)
    if (holder_[o] == static_cast<int>(r.index())) {
      const auto welded = world_.load(r);
      if (!welded || welded->index() != o) return core::ObjectId::fromIndex(o);
    }
  return std::nullopt;
}

void Actuator::lost(core::ObjectId o) {
  holder_[o.index()] = -1;
}

std::vector<core::RegionId> Actuator::regionsUnder(core::RobotId r) const {
  const core::Workspace& ws = problem_.workspace;
  const Vec at = world_.robotPosition(r);
  const double s = ws.cellSize();
  const double reach = problem_.physics.robotRadius + core::kCellMarginFraction * s;
  std::vector<core::RegionId> out;
  const auto centre = cellAt(ws, at);
  if (centre) out.push_back(*centre);
  for (double dy : {-reach, 0.0, reach})
    for (double dx : {-reach, 0.0, reach}) {
      const auto c = cellAt(ws, at + Vec(dx, dy));
      if (!c || std::find(out.begin(), out.end(), *c) != out.end()) continue;
      // The disc overlaps the cell when the cell's nearest point lies within reach.
      const Vec m = ws.centre(*c);
      const double nx = std::clamp(at.x(), m.x() - s / 2, m.x() + s / 2);
      const double ny = std::clamp(at.y(), m.y() - s / 2, m.y() + s / 2);
      if (std::hypot(at.x() - nx, at.y() - ny) < reach) out.push_back(*c);
    }
  return out;
}

void Actuator::logFault(const std::string& what) {
  res_.faultLog.emplace_back(world_.time(), what);
}

void Actuator::injectFaults() {
  const auto& faults = problem_.faults;
  while (nextFault_ < faults.size() && faults[nextFault_].timeSeconds <= world_.time()) {
    const core::Fault& f = faults[nextFault_++];
    const std::string& who = problem_.robots[f.robot.index()].name;
    switch (f.kind) {
      case core::Fault::Kind::Stall:
        world_.failDrive(f.robot);
        logFault(who + "'s drive fails");
        break;
      case core::Fault::Kind::Slip:
        if (const auto o = world_.load(f.robot)) {
          world_.release(f.robot);  // the weld breaks; nobody is told
          logFault(problem_.objects[o->index()].name + " slips off " + who);
        } else {
          logFault(who + " carries nothing that could slip off");
        }
        break;
      case core::Fault::Kind::Push:
        world_.push(f.robot, f.impulse);
        logFault(who + " is pushed");
        break;
    }
  }
}

// A drive that responds gets a commanded robot moving within a fraction of a second (at
// max_accel); one touching a wall or a robot may be held back and is not judged.
void Actuator::watchDrives() {
  if (problem_.faults.empty()) return;  // nothing can fail a drive: keep the step lean
  const double fast = def_.actuation.stillSpeed;
  for (std::size_t r = 0; r < commanded_.size(); ++r) {
    const core::RobotId id = core::RobotId::fromIndex(r);
    const Vec v = world_.robotVelocity(id);
    const bool quiet = commanded_[r].norm() > fast && v.norm() < 0.5 * fast && !world_.touching(id);
    if (!quiet)
      quietSince_[r] = -1.0;
    else if (quietSince_[r] < 0.0)
      quietSince_[r] = world_.time();
    commanded_[r] = Vec::Zero();
  }
}

void Actuator::step(const std::vector<std::uint8_t>& present) {
  injectFaults();
  world_.step();
  watchDrives();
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

#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "physics/world.hpp"

namespace lockstep::physics {

/// When an action has taken effect physically, what counts as progress, and how long a run
/// may take: the tolerances open loop (simulatePlan) and closed loop (PhysicalWorld) share.
struct ActuationDef {
  /// m/s: a robot slower than this stands still (a pick, and a careful drop, need it).
  double stillSpeed = 0.15;
  /// cells: a robot standing still this close to the object it picks, or to the centre of the
  /// cell it drops in, has arrived.
  double reachCells = 0.06;
  /// cells: a drop takes effect this close to the centre of its cell, still or not.
  double dropReachCells = 0.3;
  /// metres: getting closer to the target by less than this is no progress.
  double progressMetres = 0.02;
  /// seconds: the time limit when SimulationDef::maxTimeSeconds is 0 is this...
  double timeLimitBaseSeconds = 30.0;
  /// seconds: ...plus this per event expected (every event of an open-loop plan).
  double timeLimitSecondsPerEvent = 3.0;
  /// events: closed loop has no plan to count; it expects one event per region of the map
  /// plus this many per robot.
  std::size_t closedLoopEventsPerRobot = 10;
  /// seconds: a robot commanded faster than stillSpeed that stays slower than half of it for
  /// this long, touching nothing, has a failed drive (the closed loop treats it as stalled).
  double driveFaultSeconds = 1.0;
};

/// Default tolerances: still below 0.15 m/s, arrived within 0.06 cells (drops within 0.3),
/// progress by 2 cm, 30 s plus 3 s per event.
inline ActuationDef defaultActuationDef() {
  return {};
}

/// How a plan is carried out on the Box2D world.
struct SimulationDef {
  WorldDef world = defaultWorldDef();
  ActuationDef actuation = defaultActuationDef();
  double maxTimeSeconds = 0.0;  ///< 0: ActuationDef's time limit
  double sampleSeconds = 0.1;   ///< trajectory rows at least this often (and after each event)
  double stuckSeconds = 5.0;    ///< no progress for this long: the robot is blocked
  double laneOffset = 0.22;     ///< drive this far right of the centre line (fraction of a cell)
};

/// Default: 1/60 s steps, samples every 0.1 s, blocked after 5 s without progress.
inline SimulationDef defaultSimulationDef() {
  return {};
}

/// Poses of every body at one time.
struct Sample {
  double t = 0.0;  ///< seconds
  std::vector<Vec> robots, objects;
  std::vector<int> holder;            ///< per object: robot index, or -1
  std::vector<std::uint8_t> present;  ///< per robot
};

/// What happened physically.
struct SimulationResult {
  bool finished = false;            ///< every event of the plan took effect
  std::string reason;               ///< when !finished: who is blocked, or the time limit
  std::vector<core::Event> events;  ///< in the order they took effect physically
  std::vector<double> eventTimes;   ///< seconds, per event
  std::vector<Sample> samples;
  /// Physical faults as they happened and as they were noticed, in time order: seconds and
  /// a sentence ("r3's drive fails", "noticed: r3 does not respond to its drive ...").
  std::vector<std::pair<double, std::string>> faultLog;
  double simulatedSeconds = 0.0;
  double wallSeconds = 0.0;
};

/// Watches a robot's progress toward its current target: `stalled` tells how long the
/// distance has not shrunk by `epsilon` metres (ActuationDef::progressMetres).
struct ProgressWatch {
  double best = 0.0;          ///< closest approach so far (metres)
  double lastProgress = 0.0;  ///< time of the last improvement (seconds)
  bool armed = false;
  Vec aim{0.0, 0.0};  ///< the point watched (metres): progress starts over when it changes

  /// Watches the way to `point` from now on when it is not the point watched so far (a robot
  /// knocked out of its way heads back cell by cell).
  void aimAt(const Vec& point, double now, double dist) {
    if (armed && point == aim) return;
    aim = point;
    reset(now, dist);
  }
  void reset(double now, double dist) {
    best = dist;
    lastProgress = now;
    armed = true;
  }
  /// Seconds without progress, after noting `dist` (metres) at time `now` (seconds).
  double stalled(double now, double dist, double epsilon) {
    if (!armed) reset(now, dist);
    if (dist < best - epsilon) reset(now, dist);
    return now - lastProgress;
  }
};

/// The Box2D world with what open and closed loop do alike: where an action takes a robot,
/// when it has taken effect, who holds which object, the sampled record (a sample every
/// SimulationDef::sampleSeconds and after each event) and the time limit. The problem must
/// outlive it.
class Actuator {
 public:
  Actuator(const core::Problem& problem, const SimulationDef& def);

  [[nodiscard]] World& world() { return world_; }
  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] const SimulationDef& def() const { return def_; }

  /// Where event `e` takes its robot: right of the centre line into the next cell for a
  /// move, onto the object for a pick, the cell's centre for a drop (metres).
  [[nodiscard]] Vec target(const core::Event& e) const;
  /// Where `e`'s robot heads this step: target(e), or, when a push knocked it out of the
  /// cells of its action, the way back to the cell the action starts from (wayBack).
  [[nodiscard]] Vec steer(const core::Event& e) const;
  /// Whether event `e` has taken effect physically: a move when the robot's centre is in the
  /// next cell, a pick or drop when the robot stands on its target (ActuationDef).
  [[nodiscard]] bool arrived(const core::Event& e) const;
  /// Metres from `e`'s robot to `e`'s target; what the progress watch watches.
  [[nodiscard]] double remaining(const core::Event& e) const;
  /// Seconds without progress of `e`'s robot, noted in `watch`.
  double stalled(ProgressWatch& watch, const core::Event& e) const;
  /// "r1 is blocked: no progress for 5 s on its way to p4 (from p3)".
  [[nodiscard]] std::string blockedReason(const core::Event& e) const;

  /// The time limit of a run expected to take `expectedEvents` events (seconds).
  [[nodiscard]] double timeLimit(std::size_t expectedEvents) const;

  /// Commands robot r's velocity this step (m/s): World::drive, noted for the drive-fault
  /// watch.
  void drive(core::RobotId r, const Vec& v);
  /// Whether r's drive has stopped responding (ActuationDef::driveFaultSeconds).
  [[nodiscard]] bool unresponsive(core::RobotId r) const;
  /// The object r is known to carry that is no longer welded to it (it slipped off), if any.
  [[nodiscard]] std::optional<core::ObjectId> lostLoad(core::RobotId r) const;
  /// Takes note that `o` slipped off its robot: it lies on the floor where it fell.
  void lost(core::ObjectId o);
  /// The regions r's disc overlaps, with the lane margin (what a stalled robot closes), the
  /// region of its centre first.
  [[nodiscard]] std::vector<core::RegionId> regionsUnder(core::RobotId r) const;
  /// Appends a line to the record's fault log, at the current time.
  void logFault(const std::string& what);

  /// Robot `r` picks `o` (welded to it) or drops what it carries; someone moves `o` to `to`.
  void pick(core::RobotId r, core::ObjectId o);
  void drop(core::RobotId r, core::ObjectId o);
  void place(core::ObjectId o, core::RegionId to);

  /// Notes that `e` took effect now (no sample: the caller takes one when the state is whole).
  void record(const core::Event& e);
  /// Appends the poses of every body now; `present` per robot.
  void sample(const std::vector<std::uint8_t>& present);
  [[nodiscard]] Sample snapshot(const std::vector<std::uint8_t>& present) const;
  /// Advances the world one step, sampling every SimulationDef::sampleSeconds.
  void step(const std::vector<std::uint8_t>& present);

  /// The record so far, with a last sample and the times.
  [[nodiscard]] SimulationResult result(const std::vector<std::uint8_t>& present) const;
  /// The same, moving the record out (the actuator is done with).
  [[nodiscard]] SimulationResult finish(const std::vector<std::uint8_t>& present);

 private:
  void close(SimulationResult& r, const std::vector<std::uint8_t>& present) const;

  std::chrono::steady_clock::time_point wall0_;
  const core::Problem& problem_;
  SimulationDef def_;
  World world_;
  double lane_ = 0.0;  // right of the centre line, as far as the disc stays in the cell (cells)
  // The problem's physical faults happen when the world's time reaches them.
  void injectFaults();
  void watchDrives();

  std::vector<int> holder_;  // per object: robot index, or -1
  SimulationResult res_;
  std::size_t nextFault_ = 0;
  std::vector<Vec> commanded_;      // per robot: the velocity asked for this step (m/s)
  std::vector<double> quietSince_;  // per robot: since when its drive has not responded (s), or -1
  std::uint64_t steps_ = 0, sampleEvery_ = 1;
};

}  // namespace lockstep::physics

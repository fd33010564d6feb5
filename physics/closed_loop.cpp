#include "physics/closed_loop.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "physics/controller.hpp"

namespace lockstep::physics {
namespace {

using core::ActionKind;
using core::Event;
using core::RegionId;
using core::RobotId;
using core::coord::WorldProgress;

enum class Task : std::uint8_t { None, Action, Detour };

struct RobotState {
  Task task = Task::None;
  Event event;
  bool ready = false;           // reported ready, waiting for commit or reject
  std::optional<Event> queued;  // an action started while a detour was under way
  double holdUntil = 0.0;       // seconds; keeps still until then after giving an action up
  ProgressWatch watch;
  bool resolving = false;   // a standoff resolution was tried for the current stall
  std::size_t gaveWay = 0;  // actions given up since the robot's last own action took effect
  // After stepping aside for robot `yieldTo`, wait while it is in or heading into `vacated`.
  std::optional<std::size_t> yieldTo;
  RegionId vacated;
  double yieldSince = 0.0;
  Vec heading{0.0, 0.0};  // unit direction of the last commanded velocity
};

// Whether a disc at `q` lies ahead on the way from `a` to `b`, closer than `clear` metres to
// it.
bool inPath(Vec q, Vec a, Vec b, double clear) {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double len2 = dx * dx + dy * dy;
  if (len2 <= 0.0) return false;
  const double t = ((q.first - a.first) * dx + (q.second - a.second) * dy) / len2;
  if (t <= 0.0) return false;  // behind
  const double u = std::min(t, 1.0);
  return distance(q, {a.first + u * dx, a.second + u * dy}) < clear;
}

// Actions a robot gives up for others before it is left to be reported blocked.
constexpr std::size_t kMaxGiveWay = 3;

}  // namespace

struct PhysicalWorld::Impl {
  Impl(const core::Problem& problem, const SimulationDef& d, const TrafficDef& t)
      : p(problem), def(d), traffic(t), world(problem, d.world) {
    wall0 = std::chrono::steady_clock::now();
    robots.resize(p.robots.size());
    holder.assign(p.objects.size(), -1);
    present.resize(p.robots.size());
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      present[r] = p.robots[r].initiallyPresent ? 1 : 0;
      if (!present[r]) world.setActive(RobotId::fromIndex(r), false);
    }
    const std::size_t regions = p.workspace.regionCount();
    maxTime = def.maxTimeSeconds > 0
                  ? def.maxTimeSeconds
                  : 30.0 + 3.0 * static_cast<double>(regions + 10 * p.robots.size());
    sampleEvery = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(def.sampleSeconds / world.timeStep())));
    sample();
  }

  const core::Problem& p;
  SimulationDef def;
  TrafficDef traffic;
  World world;
  std::vector<RobotState> robots;
  std::vector<int> holder;
  std::vector<std::uint8_t> present;
  SimulationResult res;
  std::vector<WorldProgress::Abort> aborts;  // to report at the next advance
  double maxTime = 0.0;
  std::uint64_t steps = 0, sampleEvery = 1;
  std::chrono::steady_clock::time_point wall0;
  const core::TeamState* state = nullptr;  // the executor's discrete state (during advance)

  [[nodiscard]] double cell() const { return p.workspace.cellSize(); }
  [[nodiscard]] double radius() const { return p.physics.robotRadius; }
  [[nodiscard]] Vec pos(std::size_t r) const { return world.robotPosition(RobotId::fromIndex(r)); }
  [[nodiscard]] const std::string& name(std::size_t r) const { return p.robots[r].name; }

  void sample() { res.samples.push_back(snapshot()); }

  [[nodiscard]] Sample snapshot() const {
    Sample smp;
    smp.t = world.time();
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      smp.robots.push_back(pos(r));
      smp.present.push_back(present[r]);
    }
    for (std::size_t o = 0; o < p.objects.size(); ++o) {
      smp.objects.push_back(world.objectPosition(core::ObjectId::fromIndex(o)));
      smp.holder.push_back(holder[o]);
    }
    return smp;
  }

  [[nodiscard]] bool busy() const {
    if (!aborts.empty()) return true;  // still to be reported
    for (std::size_t r = 0; r < robots.size(); ++r)
      if (present[r] && robots[r].task != Task::None) return true;
    return false;
  }

  // Where robot r's current task takes it.
  [[nodiscard]] Vec target(std::size_t r) const {
    const RobotState& s = robots[r];
    const Event& e = s.event;
    if (e.kind == ActionKind::Move)
      return laneTarget(p.workspace, e.from, e.to,
                        sideOffset(p.workspace, radius(), def.laneOffset));
    if (e.kind == ActionKind::Pick) return world.objectPosition(e.object);
    return p.workspace.centre(e.from);
  }

  // Whether robot r's task has taken effect physically.
  [[nodiscard]] bool done(std::size_t r) const {
    const RobotState& s = robots[r];
    const Event& e = s.event;
    const Vec at = pos(r);
    if (e.kind == ActionKind::Move) return cellAt(p.workspace, at) == e.to;
    const double d = distance(target(r), at);
    const Vec v = world.robotVelocity(RobotId::fromIndex(r));
    const bool still = std::hypot(v.first, v.second) < 0.15;
    return (d < 0.06 * cell() && still) || (e.kind == ActionKind::Drop && d < 0.3 * cell());
  }

  [[nodiscard]] bool moving(std::size_t r) const {
    return robots[r].task != Task::None && world.time() >= robots[r].holdUntil && !yielding(r);
  }

  // Whether robot r waits for the robot it stepped aside for to get past.
  [[nodiscard]] bool yielding(std::size_t r) const {
    const RobotState& s = robots[r];
    if (s.task != Task::Action || !s.yieldTo || !state || !s.vacated.valid()) return false;
    const std::size_t w = *s.yieldTo;
    if (!present[w] || world.time() - s.yieldSince > def.stuckSeconds) return false;
    const RobotState& o = robots[w];
    return state->robotAt[w] == s.vacated ||
           (o.task != Task::None && o.event.kind == ActionKind::Move && o.event.to == s.vacated);
  }

  // The robot nearest to r that stands between r and its target, if any.
  [[nodiscard]] std::optional<std::size_t> inTheWay(std::size_t r) const {
    const Vec at = pos(r), goal = target(r);
    const double gx = goal.first - at.first, gy = goal.second - at.second;
    const double glen = std::hypot(gx, gy);
    std::optional<std::size_t> best;
    double bestDist = 1.3 * cell() + 2.0 * radius();
    for (std::size_t j = 0; j < robots.size(); ++j) {
      if (j == r || !present[j]) continue;
      const Vec pj = pos(j);
      const double rx = pj.first - at.first, ry = pj.second - at.second;
      const double d = std::hypot(rx, ry);
      if (glen > 1e-6 && (rx * gx + ry * gy) / glen < -0.05 * cell()) continue;  // behind
      if (d < bestDist) {
        bestDist = d;
        best = j;
      }
    }
    return best;
  }

  struct Aside {
    RegionId cell;
    double ahead;  // how far the cell lies along robot r's way (0: beside it)
  };

  // The free neighbouring cell robot j would best step into to get out of robot r's way:
  // not r's cell nor its next one, not taken, allowed by j's spec; beside r's way rather
  // than along it.
  std::optional<Aside> asideCell(std::size_t j, std::size_t r,
                                 const core::coord::DetourCheck& mayDetour) const {
    const RegionId here = state->robotAt[j];
    std::vector<RegionId> avoid{state->robotAt[r]};
    Vec dir{0.0, 0.0};
    if (robots[r].task != Task::None && robots[r].event.kind == ActionKind::Move) {
      avoid.push_back(robots[r].event.to);
      const Vec f = p.workspace.centre(robots[r].event.from);
      const Vec t = p.workspace.centre(robots[r].event.to);
      dir = {(t.first - f.first) / cell(), (t.second - f.second) / cell()};
    }
    const Vec a = p.workspace.centre(here);
    std::optional<Aside> best;
    for (RegionId c : p.workspace.neighbours(here)) {
      if (std::find(avoid.begin(), avoid.end(), c) != avoid.end()) continue;
      bool taken = false;
      for (std::size_t k = 0; k < robots.size() && !taken; ++k) {
        if (k == j || !present[k]) continue;
        if (cellAt(p.workspace, pos(k)) == c || state->robotAt[k] == c) taken = true;
        if (robots[k].task != Task::None && robots[k].event.kind == ActionKind::Move &&
            robots[k].event.to == c)
          taken = true;
      }
      if (taken || !mayDetour(RobotId::fromIndex(j), c)) continue;
      const Vec b = p.workspace.centre(c);
      if (inPath(pos(r), pos(j), b, 2.0 * radius())) continue;  // through robot r
      const double ahead =
          ((b.first - a.first) * dir.first + (b.second - a.second) * dir.second) / cell();
      if (!best || ahead < best->ahead - 1e-9) best = Aside{c, ahead};
    }
    return best;
  }

  // Robot j steps into `to` to let robot `forRobot` pass.
  void startDetour(std::size_t j, RegionId to, std::size_t forRobot) {
    note(name(j) + " steps aside into " + p.workspace.regionName(to) + " for " + name(forRobot));
    RobotState& s = robots[j];
    s.yieldTo = forRobot;
    s.vacated = state->robotAt[j];
    s.yieldSince = world.time();
    s.task = Task::Detour;
    s.event =
        Event{RobotId::fromIndex(j), ActionKind::Move, state->robotAt[j], to, core::ObjectId()};
    s.ready = false;
    s.watch = ProgressWatch{};
    s.resolving = false;
    s.holdUntil = 0.0;
  }

  void giveUp(std::size_t r, const std::string& why, RegionId avoid = RegionId()) {
    note(name(r) + " gives its action up: " + why);
    RobotState& s = robots[r];
    ++s.gaveWay;
    if (s.task == Task::Action || s.queued) aborts.push_back({RobotId::fromIndex(r), why, avoid});
    s.queued.reset();
    s.task = Task::None;
    s.ready = false;
    s.holdUntil = world.time() + traffic.holdSeconds;
  }

  // "r1 in p3 (1.20, 0.40) move p3->p4": for the resolution log.
  [[nodiscard]] std::string describe(std::size_t k) const {
    const RobotState& q = robots[k];
    char at[64];
    std::snprintf(at, sizeof at, " (%.2f, %.2f)", pos(k).first, pos(k).second);
    std::string d = name(k) + " in " + p.workspace.regionName(state->robotAt[k]) + at;
    if (q.task == Task::None) return d + " idle";
    d += q.task == Task::Detour ? " stepping aside " : " ";
    d += core::actionName(q.event.kind);
    if (q.event.kind == ActionKind::Move)
      d += " " + p.workspace.regionName(q.event.from) + "->" + p.workspace.regionName(q.event.to);
    if (yielding(k)) d += ", waiting for " + name(*q.yieldTo);
    return d;
  }

  void note(const std::string& what) {
    if (!traffic.log) return;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f ", world.time());
    traffic.log(t + what);
  }

  // Robot r has made no progress for a while: make room.
  void resolve(std::size_t r, const core::coord::DetourCheck& mayDetour) {
    const auto j = inTheWay(r);
    note("standoff: " + describe(r) + "; in the way: " + (j ? describe(*j) : "nobody"));
    if (!j) return;
    RobotState& other = robots[*j];
    if (other.task == Task::Detour) return;  // already moving away
    if (other.task == Task::None) {
      if (const auto c = asideCell(*j, r, mayDetour)) {
        startDetour(*j, c->cell, r);
      } else if (robots[r].gaveWay < kMaxGiveWay) {
        // It cannot get out of the way: go around it.
        giveUp(r, "goes around " + name(*j), state->robotAt[*j]);
      }
      return;
    }
    // Both are busy (head-on, or a cycle at a crossing). The one that can step beside the
    // other's way gives its action up and does (else the robot of lower priority, the higher
    // index, gives way): first by looking for a way around the other, the next time by
    // backing off wherever it can; then it waits for the other to pass.
    const auto forJ = asideCell(*j, r, mayDetour), forR = asideCell(r, *j, mayDetour);
    const bool besideJ = forJ && forJ->ahead <= 1e-9, besideR = forR && forR->ahead <= 1e-9;
    const std::size_t loser = besideJ != besideR ? (besideJ ? *j : r) : std::max(r, *j);
    const std::size_t winner = loser == r ? *j : r;
    RobotState& l = robots[loser];
    if (l.gaveWay >= kMaxGiveWay) return;  // given way often enough: reported if it stays stuck
    if (state->robotAt[loser] == state->robotAt[winner]) {
      // In one cell: wait to one side until the other has left it.
      giveUp(loser, "waits for " + name(winner) + " to leave " +
                        p.workspace.regionName(state->robotAt[loser]));
      l.yieldTo = winner;
      l.vacated = state->robotAt[loser];
      l.yieldSince = world.time();
      return;
    }
    const auto& aside = loser == r ? forR : forJ;
    if (aside && aside->ahead <= 1e-9) {
      giveUp(loser, "stepped aside for " + name(winner));
      startDetour(loser, aside->cell, winner);
    } else if (l.gaveWay == 0) {
      giveUp(loser, "goes around " + name(winner), state->robotAt[winner]);
    } else {
      giveUp(loser, "backs off for " + name(winner));
      if (aside) startDetour(loser, aside->cell, winner);
    }
  }

  // Velocity command of robot r this step, with its speed reduced for robots in the way.
  Vec command(std::size_t r) {
    RobotState& s = robots[r];
    const Vec at = pos(r);
    if (!moving(r) || s.ready) {
      if (s.ready || !state) return {0.0, 0.0};
      // Idle, holding or waiting for a robot to pass: stay on the own cell's centre, or left
      // of a robot passing through the cell (it drives right of the centre line).
      const RegionId mine = state->robotAt[r];
      Vec home = p.workspace.centre(mine);
      for (std::size_t j = 0; j < robots.size(); ++j) {
        const RobotState& m = robots[j];
        if (j == r || !present[j] || m.task == Task::None) continue;
        if (m.event.kind != ActionKind::Move) {
          // A pick or drop in my cell: toward the neighbouring cell farthest from that robot.
          if (m.event.from != mine) continue;
          // Where no cell lies away from it (a dead end), stay put.
          const Vec pj = pos(j);
          double bestDot = 0.0;
          Vec shift{0.0, 0.0};
          for (RegionId c : p.workspace.neighbours(mine)) {
            const Vec b = p.workspace.centre(c);
            const double ux = (b.first - home.first) / cell(),
                         uy = (b.second - home.second) / cell();
            const double dot = (at.first - pj.first) * ux + (at.second - pj.second) * uy;
            if (dot > bestDot) {
              bestDot = dot;
              shift = {ux, uy};
            }
          }
          if (bestDot <= 0.0) return {0.0, 0.0};
          home = {home.first + traffic.standAsideCells * cell() * shift.first,
                  home.second + traffic.standAsideCells * cell() * shift.second};
          break;
        }
        if (m.event.to != mine && m.event.from != mine) continue;
        const Vec f = p.workspace.centre(m.event.from), t = p.workspace.centre(m.event.to);
        const double dx = t.first - f.first, dy = t.second - f.second;
        const double len = std::hypot(dx, dy);
        // Its right (where it drives) is (dy, -dx); room on the other side of where it is.
        const Vec pm = pos(j);
        const double right = ((pm.first - f.first) * dy - (pm.second - f.second) * dx) / len;
        const double side = right >= -0.05 * cell() ? -1.0 : 1.0;
        const double off = sideOffset(p.workspace, radius(), traffic.makeRoomCells) * cell();
        home = {home.first + side * off * dy / len, home.second - side * off * dx / len};
        break;
      }
      return distance(home, at) > 0.02 * cell() ? approach(at, home, p.physics) : Vec{0.0, 0.0};
    }
    Vec v = approach(at, target(r), p.physics);
    const double speed = std::hypot(v.first, v.second);
    if (speed <= 1e-9) return v;
    const Vec dir{v.first / speed, v.second / speed};
    s.heading = dir;
    const double clear = 2.0 * radius() + 0.02 * cell();
    const double look = clear + traffic.lookaheadCells * cell();
    double scale = 1.0, slide = 0.0;
    for (std::size_t j = 0; j < robots.size(); ++j) {
      if (j == r || !present[j]) continue;
      const Vec pj = pos(j);
      const double rx = pj.first - at.first, ry = pj.second - at.second;
      const double ahead = rx * dir.first + ry * dir.second;
      if (ahead <= 0.0 || ahead > look) continue;
      const double lateral = rx * dir.second - ry * dir.first;  // > 0: right of the way
      if (std::abs(lateral) >= clear) continue;                 // passes beside
      const bool sameWay =
          moving(j) &&
          robots[j].heading.first * dir.first + robots[j].heading.second * dir.second > 0.7;
      // A busy robot of lower priority gives way, unless it is stepping aside; a robot ahead
      // going the same way is followed; a robot stepping aside ignores the one it makes room
      // for.
      if (moving(j) && !sameWay && j > r && robots[j].task != Task::Detour) continue;
      if (s.task == Task::Detour && s.yieldTo == j) continue;
      // Near a pick or drop spot an idle robot makes room; contact settles the rest.
      if (s.event.kind != ActionKind::Move && !moving(j)) continue;
      // Stops short of contact (rather than creeping toward it), so a standoff is noticed.
      const double k = std::clamp((ahead - clear - 0.05 * cell()) / (look - clear), 0.0, 1.0);
      if (k < scale) {
        scale = k;
        // Around it on the right (as the lanes pass), or on the left when it is on the right;
        // a pick or drop goes to its spot.
        slide = lateral > 0.25 * clear && !sameWay ? -1.0 : sameWay ? 0.0 : 1.0;
        if (s.event.kind != ActionKind::Move) slide = 0.0;
      }
    }
    // Slowed for a robot in the way: slide sideways around it, faster the closer it is, but
    // not beyond the room beside the centre line of the move.
    double sideways = slide * (1.0 - scale) * traffic.slideSpeedFraction * p.physics.maxSpeed;
    if (sideways != 0.0 && s.event.kind == ActionKind::Move) {
      const Vec f = p.workspace.centre(s.event.from), t = p.workspace.centre(s.event.to);
      const double lx = (t.first - f.first) / cell(), ly = (t.second - f.second) / cell();
      const double offset = (at.first - f.first) * ly - (at.second - f.second) * lx;  // right +
      const double along = sideways * (dir.second * ly + dir.first * lx);  // slide toward right
      const double room = sideOffset(p.workspace, radius(), 0.5) * cell();
      if ((offset >= room && along > 0.0) || (offset <= -room && along < 0.0)) sideways = 0.0;
    }
    return {v.first * scale + sideways * dir.second, v.second * scale - sideways * dir.first};
  }

  WorldProgress advance(const core::TeamState& st, const core::coord::DetourCheck& mayDetour) {
    state = &st;
    WorldProgress out;
    while (true) {
      for (std::size_t r = 0; r < robots.size(); ++r) {
        RobotState& s = robots[r];
        if (!present[r] || s.task == Task::None || s.ready) continue;
        if (done(r)) {
          s.ready = true;
          out.ready.push_back(s.event);
        }
      }
      out.aborted.insert(out.aborted.end(), aborts.begin(), aborts.end());
      aborts.clear();
      if (!out.ready.empty() || !out.aborted.empty() || !busy()) break;
      if (world.time() > maxTime) {
        out.failure = "the run did not finish within " + std::to_string(maxTime) +
                      " s of simulated time (--max-time)";
        break;
      }
      // Progress watch: resolve standoffs, report what stays blocked.
      for (std::size_t r = 0; r < robots.size() && out.failure.empty(); ++r) {
        RobotState& s = robots[r];
        if (!present[r] || s.task == Task::None || s.ready) continue;
        if (world.time() < s.holdUntil || yielding(r)) {
          s.watch = ProgressWatch{};
          continue;
        }
        const double stalled = s.watch.stalled(world.time(), distance(target(r), pos(r)));
        if (stalled == 0.0) s.resolving = false;
        if (stalled > traffic.yieldSeconds && !s.resolving) {
          s.resolving = true;
          resolve(r, mayDetour);
        } else if (stalled > def.stuckSeconds) {
          const auto j = inTheWay(r);
          const auto c = cellAt(p.workspace, pos(r));
          out.failure =
              name(r) + " is blocked: no progress for " + std::to_string(def.stuckSeconds) +
              " s on its way to " +
              p.workspace.regionName(s.event.kind == ActionKind::Move ? s.event.to : s.event.from) +
              " (from " + (c ? p.workspace.regionName(*c) : "outside the map") + ")" +
              (j ? ", " + name(*j) + " in the way" : "");
        }
      }
      if (!out.failure.empty()) break;
      if (!aborts.empty()) continue;  // reported at once
      for (std::size_t r = 0; r < robots.size(); ++r)
        if (present[r]) world.drive(RobotId::fromIndex(r), command(r));
      world.step();
      if (++steps % sampleEvery == 0) sample();
    }
    state = nullptr;
    return out;
  }
};

PhysicalWorld::PhysicalWorld(const core::Problem& problem, const SimulationDef& def,
                             const TrafficDef& traffic)
    : impl_(std::make_unique<Impl>(problem, def, traffic)) {}

PhysicalWorld::~PhysicalWorld() = default;

void PhysicalWorld::start(const Event& e, const core::TeamState&) {
  RobotState& s = impl_->robots[e.robot.index()];
  if (s.task == Task::Detour) {
    s.queued = e;  // given up once the detour is done: the robot starts from elsewhere
    return;
  }
  assert(s.task == Task::None && "one action per robot at a time");
  s.task = Task::Action;
  s.event = e;
  s.ready = false;
  s.watch = ProgressWatch{};
  s.resolving = false;
}

core::coord::WorldProgress PhysicalWorld::advance(const core::TeamState& state,
                                                  const core::coord::DetourCheck& mayDetour) {
  return impl_->advance(state, mayDetour);
}

void PhysicalWorld::commit(const Event& e) {
  Impl& w = *impl_;
  const std::size_t r = e.robot.index();
  if (e.kind == ActionKind::Pick) {
    w.world.attach(e.robot, e.object);
    w.holder[e.object.index()] = static_cast<int>(r);
  } else if (e.kind == ActionKind::Drop) {
    w.world.release(e.robot);
    w.holder[e.object.index()] = -1;
  }
  RobotState& s = w.robots[r];
  if (s.task == Task::Action && s.event == e) s.gaveWay = 0;
  if (s.task != Task::None && s.event == e) {
    const bool wasDetour = s.task == Task::Detour;
    s.task = Task::None;
    s.ready = false;
    if (wasDetour && s.queued) {
      w.aborts.push_back({e.robot, "moved out of the way first", RegionId()});
      s.queued.reset();
    }
  }
  w.res.events.push_back(e);
  w.res.eventTimes.push_back(w.world.time());
  w.sample();
}

void PhysicalWorld::reject(const Event& e) {
  Impl& w = *impl_;
  RobotState& s = w.robots[e.robot.index()];
  if (s.task != Task::None && s.event == e) {
    if (s.task == Task::Detour && s.queued) {
      w.aborts.push_back({e.robot, "moved out of the way first", RegionId()});
      s.queued.reset();
    }
    s.task = Task::None;
    s.ready = false;
    s.holdUntil = w.world.time() + w.traffic.holdSeconds;
  }
}

void PhysicalWorld::disturbed(const core::Disturbance& d, const core::TeamState& state) {
  Impl& w = *impl_;
  using K = core::Disturbance::Kind;
  if (d.kind == K::Leave) {
    const std::size_t r = d.robot.index();
    const core::ObjectId held = state.carrying[r];
    if (held.valid()) {
      // The executor records the drop of what the leaving robot carries; so does the world.
      const RegionId here = state.robotAt[r];
      w.world.release(d.robot);
      w.holder[held.index()] = -1;
      w.res.events.push_back(Event{d.robot, ActionKind::Drop, here, here, held});
      w.res.eventTimes.push_back(w.world.time());
    }
    w.robots[r] = RobotState{};
    w.present[r] = 0;
    w.world.setActive(d.robot, false);
  } else if (d.kind == K::Join) {
    w.present[d.robot.index()] = 1;
    w.world.setActive(d.robot, true);
  } else {
    w.holder[d.object.index()] = -1;
    w.world.place(d.object, w.p.workspace.centre(d.to));
  }
  w.sample();
}

bool PhysicalWorld::busy() const {
  return impl_->busy();
}

SimulationResult PhysicalWorld::result() const {
  SimulationResult r = impl_->res;
  r.samples.push_back(impl_->snapshot());
  r.simulatedSeconds = impl_->world.time();
  r.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->wall0).count();
  return r;
}

ClosedLoopResult runClosedLoop(const core::Problem& problem,
                               const core::coord::DecentralizedOptions& options,
                               const SimulationDef& def, const TrafficDef& traffic) {
  PhysicalWorld world(problem, def, traffic);
  ClosedLoopResult out;
  out.plan = core::coord::runDecentralized(problem, world, options);
  out.plan.planner = "decentralized";
  out.simulation = world.result();
  out.simulation.finished = out.plan.satisfied;
  out.simulation.reason = out.plan.reason;
  assert(out.simulation.events == out.plan.events && "the world saw every event of the run");
  return out;
}

}  // namespace lockstep::physics

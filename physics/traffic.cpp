#include "physics/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/controller.hpp"

namespace lockstep::physics {
namespace {

using core::ActionKind;
using core::RegionId;
using core::RobotId;

// Whether a disc at `q` lies ahead on the way from `a` to `b`, closer than `clear` metres to
// it.
bool inPath(const Vec& q, const Vec& a, const Vec& b, double clear) {
  const Vec d = b - a;
  const double len2 = d.dot(d);
  if (len2 <= 0.0) return false;
  const double t = (q - a).dot(d) / len2;
  if (t <= 0.0) return false;  // behind
  const double u = std::min(t, 1.0);
  return distance(q, a + u * d) < clear;
}

// Actions a robot gives up for others before it is left to be reported blocked.
constexpr std::size_t kMaxGiveWay = 3;

}  // namespace

Traffic::Traffic(const core::Problem& problem, const TrafficDef& def, Actuator& act)
    : robots(problem.robots.size()),
      present(problem.robots.size()),
      p_(problem),
      def_(def),
      act_(act) {}

Vec Traffic::pos(std::size_t r) const {
  return act_.world().robotPosition(RobotId::fromIndex(r));
}

const std::string& Traffic::name(std::size_t r) const {
  return p_.robots[r].name;
}

double Traffic::cell() const {
  return p_.workspace.cellSize();
}

double Traffic::radius() const {
  return p_.physics.robotRadius;
}

bool Traffic::moving(std::size_t r) const {
  return robots[r].task != Task::None && act_.world().time() >= robots[r].holdUntil && !yielding(r);
}

bool Traffic::yielding(std::size_t r) const {
  const RobotTask& s = robots[r];
  if (s.task != Task::Action || !s.yieldTo || !state || !s.vacated.valid()) return false;
  const std::size_t w = *s.yieldTo;
  if (!present[w] || act_.world().time() - s.yieldSince > act_.def().stuckSeconds) return false;
  const RobotTask& o = robots[w];
  return state->robotAt[w] == s.vacated ||
         (o.task != Task::None && o.event.kind == ActionKind::Move && o.event.to == s.vacated);
}

std::optional<std::size_t> Traffic::inTheWay(std::size_t r) const {
  const Vec at = pos(r);
  const Vec g = act_.target(robots[r].event) - at;
  const double glen = std::hypot(g.x(), g.y());
  std::optional<std::size_t> best;
  double bestDist = 1.3 * cell() + 2.0 * radius();
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == r || !present[j]) continue;
    const Vec rel = pos(j) - at;
    const double d = std::hypot(rel.x(), rel.y());
    if (glen > 1e-6 && rel.dot(g) / glen < -0.05 * cell()) continue;  // behind
    if (d < bestDist) {
      bestDist = d;
      best = j;
    }
  }
  return best;
}

// The free neighbouring cell robot j would best step into to get out of robot r's way: not
// r's cell nor its next one, not taken, allowed by j's spec; beside r's way rather than along
// it.
std::optional<Traffic::Aside> Traffic::asideCell(std::size_t j, std::size_t r,
                                                 const core::coord::DetourCheck& mayDetour) const {
  const core::Workspace& ws = p_.workspace;
  const RegionId here = state->robotAt[j];
  std::vector<RegionId> avoid{state->robotAt[r]};
  Vec dir{0.0, 0.0};
  if (robots[r].task != Task::None && robots[r].event.kind == ActionKind::Move) {
    avoid.push_back(robots[r].event.to);
    dir = (ws.centre(robots[r].event.to) - ws.centre(robots[r].event.from)) / cell();
  }
  const Vec a = ws.centre(here);
  std::optional<Aside> best;
  for (RegionId c : ws.neighbours(here)) {
    if (std::find(avoid.begin(), avoid.end(), c) != avoid.end()) continue;
    bool taken = false;
    for (std::size_t k = 0; k < robots.size() && !taken; ++k) {
      if (k == j || !present[k]) continue;
      if (cellAt(ws, pos(k)) == c || state->robotAt[k] == c) taken = true;
      if (robots[k].task != Task::None && robots[k].event.kind == ActionKind::Move &&
          robots[k].event.to == c)
        taken = true;
    }
    if (taken || !mayDetour(RobotId::fromIndex(j), c)) continue;
    const Vec b = ws.centre(c);
    if (inPath(pos(r), pos(j), b, 2.0 * radius())) continue;  // through robot r
    const double ahead = (b - a).dot(dir) / cell();
    if (!best || ahead < best->ahead - 1e-9) best = Aside{c, ahead};
  }
  return best;
}

// Robot j steps into `to` to let robot `forRobot` pass.
void Traffic::startDetour(std::size_t j, RegionId to, std::size_t forRobot) {
  note(name(j) + " steps aside into " + p_.workspace.regionName(to) + " for " + name(forRobot));
  RobotTask& s = robots[j];
  s.yieldTo = forRobot;
  s.vacated = state->robotAt[j];
  s.yieldSince = act_.world().time();
  s.task = Task::Detour;
  s.event =
      core::Event{RobotId::fromIndex(j), ActionKind::Move, state->robotAt[j], to, core::ObjectId()};
  s.ready = false;
  s.watch = ProgressWatch{};
  s.resolving = false;
  s.holdUntil = 0.0;
}

void Traffic::giveUp(std::size_t r, const std::string& why, RegionId avoid) {
  note(name(r) + " gives its action up: " + why);
  RobotTask& s = robots[r];
  ++s.gaveWay;
  if (s.task == Task::Action || s.queued) aborts.push_back({RobotId::fromIndex(r), why, avoid});
  s.queued.reset();
  s.task = Task::None;
  s.ready = false;
  s.holdUntil = act_.world().time() + def_.holdSeconds;
}

// "r1 in p3 (1.20, 0.40) move p3->p4": for the resolution log.
std::string Traffic::describe(std::size_t k) const {
  const RobotTask& q = robots[k];
  char at[64];
  std::snprintf(at, sizeof at, " (%.2f, %.2f)", pos(k).x(), pos(k).y());
  std::string d = name(k) + " in " + p_.workspace.regionName(state->robotAt[k]) + at;
  if (q.task == Task::None) return d + " idle";
  d += q.task == Task::Detour ? " stepping aside " : " ";
  d += core::actionName(q.event.kind);
  if (q.event.kind == ActionKind::Move)
    d += " " + p_.workspace.regionName(q.event.from) + "->" + p_.workspace.regionName(q.event.to);
  if (yielding(k)) d += ", waiting for " + name(*q.yieldTo);
  return d;
}

void Traffic::note(const std::string& what) const {
  if (!def_.log) return;
  char t[32];
  std::snprintf(t, sizeof t, "%.3f ", act_.world().time());
  def_.log(t + what);
}

std::string Traffic::watch(std::size_t r, const core::coord::DetourCheck& mayDetour) {
  RobotTask& s = robots[r];
  if (act_.world().time() < s.holdUntil || yielding(r)) {
    s.watch = ProgressWatch{};
    return {};
  }
  const double stalled = act_.stalled(s.watch, s.event);
  if (stalled == 0.0) s.resolving = false;
  if (stalled > def_.yieldSeconds && !s.resolving) {
    s.resolving = true;
    resolve(r, mayDetour);
  } else if (stalled > act_.def().stuckSeconds) {
    const auto j = inTheWay(r);
    return act_.blockedReason(s.event) + (j ? ", " + name(*j) + " in the way" : "");
  }
  return {};
}

// Robot r has made no progress for a while: make room.
void Traffic::resolve(std::size_t r, const core::coord::DetourCheck& mayDetour) {
  const auto j = inTheWay(r);
  note("standoff: " + describe(r) + "; in the way: " + (j ? describe(*j) : "nobody"));
  if (!j) return;
  const RobotTask& other = robots[*j];
  if (other.task == Task::Detour) return;  // already moving away
  if (other.task != Task::None) {
    resolveBothBusy(r, *j, mayDetour);
    return;
  }
  if (const auto c = asideCell(*j, r, mayDetour)) {
    startDetour(*j, c->cell, r);
  } else if (robots[r].gaveWay < kMaxGiveWay) {
    // It cannot get out of the way: go around it.
    giveUp(r, "goes around " + name(*j), state->robotAt[*j]);
  }
}

// Both are busy (head-on, or a cycle at a crossing). The one that can step beside the other's
// way gives its action up and does (else the robot of lower priority, the higher index, gives
// way): first by looking for a way around the other, the next time by backing off wherever it
// can; then it waits for the other to pass.
void Traffic::resolveBothBusy(std::size_t r, std::size_t j,
                              const core::coord::DetourCheck& mayDetour) {
  const auto forJ = asideCell(j, r, mayDetour), forR = asideCell(r, j, mayDetour);
  const bool besideJ = forJ && forJ->ahead <= 1e-9, besideR = forR && forR->ahead <= 1e-9;
  const std::size_t loser = besideJ != besideR ? (besideJ ? j : r) : std::max(r, j);
  const std::size_t winner = loser == r ? j : r;
  RobotTask& l = robots[loser];
  if (l.gaveWay >= kMaxGiveWay) return;  // given way often enough: reported if it stays stuck
  if (state->robotAt[loser] == state->robotAt[winner]) {
    // In one cell: wait to one side until the other has left it.
    giveUp(loser, "waits for " + name(winner) + " to leave " +
                      p_.workspace.regionName(state->robotAt[loser]));
    l.yieldTo = winner;
    l.vacated = state->robotAt[loser];
    l.yieldSince = act_.world().time();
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

Vec Traffic::idleCommand(std::size_t r) const {
  // Stay on the own cell's centre, or left of a robot passing through the cell (it drives
  // right of the centre line).
  const core::Workspace& ws = p_.workspace;
  const Vec at = pos(r);
  const RegionId mine = state->robotAt[r];
  Vec home = ws.centre(mine);
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const RobotTask& m = robots[j];
    if (j == r || !present[j] || m.task == Task::None) continue;
    if (m.event.kind != ActionKind::Move) {
      // A pick or drop in my cell: toward the neighbouring cell farthest from that robot.
      if (m.event.from != mine) continue;
      // Where no cell lies away from it (a dead end), stay put.
      const Vec away = at - pos(j);
      double bestDot = 0.0;
      Vec shift{0.0, 0.0};
      for (RegionId c : ws.neighbours(mine)) {
        const Vec u = (ws.centre(c) - home) / cell();
        const double dot = away.dot(u);
        if (dot > bestDot) {
          bestDot = dot;
          shift = u;
        }
      }
      if (bestDot <= 0.0) return Vec::Zero();
      home = home + def_.standAsideCells * cell() * shift;
      break;
    }
    if (m.event.to != mine && m.event.from != mine) continue;
    const Vec f = ws.centre(m.event.from);
    const Vec d = ws.centre(m.event.to) - f;
    const double len = std::hypot(d.x(), d.y());
    // Its right (where it drives) is rightOf(d); room on the other side of where it is.
    const double right = (pos(j) - f).dot(rightOf(d)) / len;
    const double side = right >= -0.05 * cell() ? -1.0 : 1.0;
    const double off = sideOffset(ws, radius(), def_.makeRoomCells) * cell();
    home = home + side * off * rightOf(d) / len;
    break;
  }
  if (const auto back = wayBack(ws, at, mine, mine)) home = *back;  // knocked out of its cell
  return distance(home, at) > 0.02 * cell() ? approach(at, home, p_.physics) : Vec::Zero();
}

Vec Traffic::command(std::size_t r) {
  RobotTask& s = robots[r];
  if (!moving(r) || s.ready) {
    // Ready, idle, holding or waiting for a robot to pass.
    if (s.ready || !state) return Vec::Zero();
    return idleCommand(r);
  }
  const Vec at = pos(r);
  const Vec v = approach(at, act_.steer(s.event), p_.physics);
  const double speed = std::hypot(v.x(), v.y());
  if (speed <= 1e-9) return v;
  const Vec dir = v / speed;
  s.heading = dir;
  const double clear = 2.0 * radius() + 0.02 * cell();
  const double look = clear + def_.lookaheadCells * cell();
  double scale = 1.0, slide = 0.0;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == r || !present[j]) continue;
    const Vec rel = pos(j) - at;
    const double ahead = rel.dot(dir);
    if (ahead <= 0.0 || ahead > look) continue;
    const double lateral = rel.dot(rightOf(dir));  // > 0: right of the way
    if (std::abs(lateral) >= clear) continue;      // passes beside
    const bool sameWay = moving(j) && robots[j].heading.dot(dir) > 0.7;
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
  // Slowed for a robot in the way: slide sideways around it, faster the closer it is, but not
  // beyond the room beside the centre line of the move.
  double sideways = slide * (1.0 - scale) * def_.slideSpeedFraction * p_.physics.maxSpeed;
  if (sideways != 0.0 && s.event.kind == ActionKind::Move) {
    const Vec f = p_.workspace.centre(s.event.from);
    const Vec l = (p_.workspace.centre(s.event.to) - f) / cell();
    const double offset = (at - f).dot(rightOf(l));  // right +
    const double along = sideways * dir.dot(l);      // slide toward right
    const double room = sideOffset(p_.workspace, radius(), 0.5) * cell();
    if ((offset >= room && along > 0.0) || (offset <= -room && along < 0.0)) sideways = 0.0;
  }
  return v * scale + sideways * rightOf(dir);
}

}  // namespace lockstep::physics

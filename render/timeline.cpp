#include "render/timeline.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

#include "core/model/run_replay.hpp"

namespace lockstep::render {
namespace {
constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();
constexpr double kForever = std::numeric_limits<double>::infinity();
}  // namespace

Timeline::Timeline(const core::Problem& problem, std::vector<core::Event> events,
                   const TimelineDef& def)
    : problem_(&problem), events_(std::move(events)) {
  const core::Workspace& ws = problem.workspace;
  const double moveS = def.moveSeconds > 0
                           ? def.moveSeconds
                           : ws.cellSize() / std::max(1e-9, problem.physics.maxSpeed);
  const std::size_t nr = problem.robots.size(), no = problem.objects.size();
  std::vector<double> robotFree(nr, 0.0);
  double objectFree = 0.0;  // picks and drops keep their order
  double prefixEnd = 0.0;   // when the first k events have all ended
  core::RunReplay run(problem);
  const core::TeamState& s = run.state();
  moves_.assign(nr, {});
  presence_.assign(nr, {});
  objects_.assign(no, {});
  for (std::size_t r = 0; r < nr; ++r) presence_[r].push_back({0.0, s.present[r]});
  for (std::size_t o = 0; o < no; ++o) objects_[o].push_back({0.0, -1, ws.centre(s.objectAt[o])});
  satisfiedAfter_.assign(nr, kNever);
  satisfiedAt_.assign(nr, kForever);
  // After a step of the replay: presence changes from `time` on; specs that now hold count as
  // met once every event so far has ended.
  auto record = [&](double time) {
    for (std::size_t r = 0; r < nr; ++r)
      if (presence_[r].back().second != s.present[r]) presence_[r].push_back({time, s.present[r]});
    for (std::size_t r = 0; r < nr; ++r) {
      if (satisfiedAfter_[r] == kNever && run.satisfied(core::RobotId::fromIndex(r))) {
        satisfiedAfter_[r] = run.eventsDone();
        satisfiedAt_[r] = prefixEnd;
      }
    }
  };
  // Disturbances due after the events so far, seen once every event before them has ended.
  auto settle = [&] {
    if (!run.settle()) return;
    for (const core::Disturbance& d : run.settled())
      if (d.kind == core::Disturbance::Kind::Displace)
        objects_[d.object.index()].push_back({prefixEnd, -1, ws.centre(d.to)});
    record(prefixEnd);
  };
  settle();
  for (std::size_t k = 0; k < events_.size(); ++k) {
    const core::Event& e = events_[k];
    const std::size_t ri = e.robot.index();
    before_.push_back(s);
    costBefore_.push_back(run.cost());
    const bool handles = e.kind != core::ActionKind::Move;
    double t0 = robotFree[ri];
    if (handles) t0 = std::max(t0, objectFree);
    const double t1 = t0 + (handles ? def.handleSeconds : moveS);
    end_.push_back(t1);
    robotFree[ri] = t1;
    if (handles) objectFree = t1;
    duration_ = std::max(duration_, t1);
    prefixEnd = std::max(prefixEnd, t1);
    if (e.kind == core::ActionKind::Move)
      moves_[ri].push_back({t0, t1, ws.centre(e.from), ws.centre(e.to)});
    else if (e.kind == core::ActionKind::Pick)
      objects_[e.object.index()].push_back({t1, static_cast<int>(ri), Eigen::Vector2d::Zero()});
    else
      objects_[e.object.index()].push_back({t1, -1, ws.centre(e.from)});
    [[maybe_unused]] auto err = run.apply(e);
    assert(!err && "timelines are built from legal runs");
    costAt_.push_back({t1, core::actionCost(problem.robot(e.robot).costs, e.kind)});
    record(t1);
    settle();
  }
  before_.push_back(s);
  costBefore_.push_back(run.cost());
  std::sort(costAt_.begin(), costAt_.end());
  double sum = 0.0;
  for (auto& [t, c] : costAt_) c = (sum += c);
}

SceneState Timeline::stateOf(const core::TeamState& s, double time, double cost,
                             const std::vector<std::uint8_t>& satisfied) const {
  SceneState out;
  out.time = time;
  out.cost = cost;
  for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
    out.robotAt.push_back(problem_->workspace.centre(s.robotAt[r]));
    out.robotPresent.push_back(s.present[r] != 0);
  }
  out.robotSatisfied = satisfied;
  for (std::size_t o = 0; o < s.objectAt.size(); ++o) {
    const core::RobotId h = s.holder(core::ObjectId::fromIndex(o));
    out.holder.push_back(h.valid() ? static_cast<int>(h.index()) : -1);
    out.objectAt.push_back(h.valid() ? problem_->workspace.centre(s.robotAt[h.index()])
                                     : problem_->workspace.centre(s.objectAt[o]));
  }
  return out;
}

SceneState Timeline::afterEvents(std::size_t k) const {
  k = std::min(k, events_.size());
  std::vector<std::uint8_t> sat(satisfiedAfter_.size(), 0);
  for (std::size_t r = 0; r < sat.size(); ++r) sat[r] = satisfiedAfter_[r] <= k;
  return stateOf(before_[k], k == 0 ? 0.0 : end_[k - 1], costBefore_[k], sat);
}

SceneState Timeline::at(double t) const {
  SceneState out;
  out.time = t;
  const auto c =
      std::upper_bound(costAt_.begin(), costAt_.end(), std::pair<double, double>{t, kForever});
  out.cost = c == costAt_.begin() ? 0.0 : std::prev(c)->second;
  const std::size_t nr = moves_.size();
  for (std::size_t r = 0; r < nr; ++r) {
    Eigen::Vector2d p = problem_->workspace.centre(problem_->robots[r].start);
    for (const Move& m : moves_[r]) {
      if (m.t0 >= t) break;
      if (m.t1 <= t) {
        p = m.to;
      } else {
        const double f = (t - m.t0) / (m.t1 - m.t0);
        p = m.from + (m.to - m.from) * f;
      }
    }
    out.robotAt.push_back(p);
    std::uint8_t present = presence_[r].front().second;
    for (const auto& [time, v] : presence_[r])
      if (time <= t) present = v;
    out.robotPresent.push_back(present);
    out.robotSatisfied.push_back(satisfiedAt_[r] <= t);
  }
  for (const auto& changes : objects_) {
    const Change* now = &changes.front();
    for (const Change& ch : changes)
      if (ch.time <= t) now = &ch;
    out.holder.push_back(now->holder);
    out.objectAt.push_back(now->holder >= 0 ? out.robotAt[static_cast<std::size_t>(now->holder)]
                                            : now->at);
  }
  return out;
}

}  // namespace lockstep::render

#include "render/run_notes.hpp"

#include <algorithm>

namespace lockstep::render {

RunNotes::RunNotes(const core::Problem& problem, const std::vector<core::Event>& events,
                   const std::vector<double>& times, std::vector<std::uint32_t> laps,
                   std::size_t cycles)
    : problem_(&problem), events_(events), times_(times), laps_(std::move(laps)), cycles_(cycles) {
  if (cycles_ == 0 || laps_.size() != events_.size()) {
    laps_.clear();
    cycles_ = 0;
  }
  for (const auto& r : problem.robots)
    lassoSpec_.push_back(cycles_ > 0 && !problem.formulas.coSafe(r.spec) ? 1 : 0);
  const std::size_t nr = problem.robots.size();
  constexpr std::size_t kNever = static_cast<std::size_t>(-1);
  stalledFrom_.assign(nr, kNever);
  leftFrom_.assign(nr, kNever);
  for (const core::Disturbance& d : problem.disturbances) {
    if (d.kind == core::Disturbance::Kind::Stall) stalledFrom_[d.robot.index()] = d.after;
    if (d.kind == core::Disturbance::Kind::Leave) leftFrom_[d.robot.index()] = d.after;
  }
  ofRobot_.assign(nr, {});
  timesOf_.assign(nr, {});
  for (std::size_t k = 0; k < events.size(); ++k) {
    const std::size_t r = events[k].robot.index();
    ofRobot_[r].push_back(k);
    timesOf_[r].push_back(k < times.size() ? times[k] : 0.0);
  }
  owners_.assign(problem.objects.size(), {});
  const core::ltl::FormulaStore& store = problem.formulas;
  for (std::size_t r = 0; r < nr; ++r)
    for (core::ltl::AtomId a : store.atomsOf(problem.robots[r].spec)) {
      const core::ltl::Atom& atom = store.atomInfo(a);
      if (!atom.object.valid()) continue;
      auto& o = owners_[atom.object.index()];
      if (std::find(o.begin(), o.end(), r) == o.end()) o.push_back(r);
    }
}

// `next`: position in ofRobot_[r] of the robot's next event.
void RunNotes::fill(SceneState& s, std::size_t r, std::size_t next, bool moving,
                    std::size_t done) const {
  const std::vector<std::size_t>& mine = ofRobot_[r];
  std::vector<Eigen::Vector2d>& path = s.robotPath[r];
  path.clear();
  std::string& st = s.robotStatus[r];
  // Out of the team: a stalled robot's body stays where its drive failed.
  if (done >= stalledFrom_[r] || done >= leftFrom_[r]) {
    st = done >= stalledFrom_[r] ? "stalled" : "left";
    return;
  }
  // The moves up to its next pick or drop: where it is heading now.
  for (std::size_t i = next; i < mine.size() && path.size() < 120; ++i) {
    if (events_[mine[i]].kind != core::ActionKind::Move) break;
    path.push_back(problem_->workspace.centre(events_[mine[i]].to));
  }
  const bool satisfied = r < s.robotSatisfied.size() && s.robotSatisfied[r];
  for (std::size_t o = 0; o < s.holder.size(); ++o)
    if (s.holder[o] == static_cast<int>(r)) {
      st = "carrying " + problem_->objects[o].name;
      return;
    }
  if (next >= mine.size()) {
    st = lassoSpec_[r] ? "holds" : satisfied ? "done" : "waiting";
    return;
  }
  if (lassoSpec_[r] && moving && laps_[mine[next]] > 0) {
    st = "patrolling";
    return;
  }
  // Helping: the next pick or drop is of an object only another robot's spec names.
  for (std::size_t i = next; i < mine.size(); ++i) {
    const core::Event& e = events_[mine[i]];
    if (e.kind == core::ActionKind::Move) continue;
    const auto& owners = owners_[e.object.index()];
    if (!owners.empty() && std::find(owners.begin(), owners.end(), r) == owners.end()) {
      st = "helping " + problem_->robots[owners.front()].name;
      return;
    }
    break;
  }
  st = moving ? "moving" : "waiting";
}

void RunNotes::lapNotes(SceneState& s, std::size_t done) const {
  if (cycles_ == 0) return;
  s.cycles = cycles_;
  s.cycle = done < laps_.size() ? laps_[done] : cycles_;
  // A spec that is not co-safe holds on the infinite run: counted once its robot's part of
  // the run (prefix and every lap) is over.
  for (std::size_t r = 0; r < lassoSpec_.size() && r < s.robotSatisfied.size(); ++r)
    if (lassoSpec_[r]) {
      const auto& mine = ofRobot_[r];
      s.robotSatisfied[r] = mine.empty() || mine.back() < done ? 1 : 0;
    }
}

void RunNotes::annotate(SceneState& s, const SceneState* before) const {
  const std::size_t nr = ofRobot_.size();
  s.robotStatus.assign(nr, {});
  s.robotPath.assign(nr, {});
  const auto done = static_cast<std::size_t>(
      std::upper_bound(times_.begin(), times_.end(), s.time) - times_.begin());
  lapNotes(s, done);
  for (std::size_t r = 0; r < nr; ++r) {
    const auto& t = timesOf_[r];
    const auto next =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s.time) - t.begin());
    bool moving = next < t.size() && events_[ofRobot_[r][next]].kind == core::ActionKind::Move;
    if (moving && before && r < before->robotAt.size())
      moving = (s.robotAt[r] - before->robotAt[r]).norm() > 1e-4;
    fill(s, r, next, moving, done);
  }
}

void RunNotes::annotateAfter(SceneState& s, std::size_t k) const {
  const std::size_t nr = ofRobot_.size();
  s.robotStatus.assign(nr, {});
  s.robotPath.assign(nr, {});
  lapNotes(s, k);
  for (std::size_t r = 0; r < nr; ++r) {
    const auto& mine = ofRobot_[r];
    const auto next =
        static_cast<std::size_t>(std::lower_bound(mine.begin(), mine.end(), k) - mine.begin());
    fill(s, r, next, next < mine.size() && events_[mine[next]].kind == core::ActionKind::Move, k);
  }
}

void Trails::add(const SceneState& s) {
  if (seconds_ <= 0) return;
  const bool take = s.time - last_ >= step_;
  for (std::size_t r = 0; r < points_.size() && r < s.robotAt.size(); ++r) {
    auto& q = points_[r];
    if (take || q.empty()) q.push_back({s.time, s.robotAt[r]});
    while (!q.empty() && q.front().first < s.time - seconds_) q.pop_front();
  }
  if (take) last_ = s.time;
}

void Trails::fill(SceneState& s) const {
  if (seconds_ <= 0) return;
  s.robotTrail.assign(points_.size(), {});
  for (std::size_t r = 0; r < points_.size(); ++r)  // newest first: the line starts at the robot
    for (auto it = points_[r].rbegin(); it != points_[r].rend(); ++it)
      s.robotTrail[r].push_back(it->second);
}

}  // namespace lockstep::render

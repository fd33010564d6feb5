#include "render/sampled_motion.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

#include "core/model/run_replay.hpp"

namespace lockstep::render {

SampledMotion::SampledMotion(const core::Problem& problem, std::vector<SceneState> keyframes,
                             std::vector<core::Event> events, std::vector<double> eventTimes)
    : keys_(std::move(keyframes)), events_(std::move(events)), times_(std::move(eventTimes)) {
  assert(!keys_.empty() && times_.size() == events_.size());
  const std::size_t nr = problem.robots.size();
  satisfiedAt_.assign(nr, std::numeric_limits<double>::infinity());
  core::RunReplay run(problem);
  // After a step of the replay at `t` (seconds): specs that now hold.
  auto record = [&](double t) {
    for (std::size_t r = 0; r < nr; ++r)
      if (run.satisfied(core::RobotId::fromIndex(r)))
        satisfiedAt_[r] = std::min(satisfiedAt_[r], t);
  };
  run.settle();
  record(0.0);
  for (std::size_t r = 0; r < nr; ++r)
    satisfiedFirst_.push_back(run.satisfied(core::RobotId::fromIndex(r)) ? 1 : 0);
  // Before any event: robots and objects where the problem starts them (the first sample may
  // already show an event of time 0).
  initial_.robotAt = keys_.front().robotAt;
  initial_.robotPresent = keys_.front().robotPresent;
  for (std::size_t r = 0; r < nr && r < initial_.robotAt.size(); ++r) {
    initial_.robotAt[r] = problem.workspace.centre(problem.robots[r].start);
    initial_.robotPresent[r] = problem.robots[r].initiallyPresent ? 1 : 0;
  }
  for (const auto& o : problem.objects) {
    initial_.objectAt.push_back(problem.workspace.centre(o.start));
    initial_.holder.push_back(-1);
  }
  initial_.robotSatisfied = satisfiedFirst_;
  for (std::size_t k = 0; k < events_.size(); ++k) {
    [[maybe_unused]] auto err = run.step(events_[k]);
    assert(!err && "recorded runs are legal");
    costAfter_.push_back(run.cost());
    record(times_[k]);
  }
}

double SampledMotion::duration() const {
  return std::max(keys_.back().time, times_.empty() ? 0.0 : times_.back());
}

SceneState SampledMotion::at(double t) const {
  // The last keyframe at or before t, and the next one to interpolate towards.
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                     [](double v, const SceneState& k) { return v < k.time; });
  const std::size_t i =
      next == keys_.begin() ? 0 : static_cast<std::size_t>(next - keys_.begin()) - 1;
  SceneState out = keys_[i];
  if (i + 1 < keys_.size() && keys_[i + 1].time > keys_[i].time) {
    const SceneState& b = keys_[i + 1];
    const double f = std::clamp((t - keys_[i].time) / (b.time - keys_[i].time), 0.0, 1.0);
    auto lerp = [&](Eigen::Vector2d& a, const Eigen::Vector2d& c) { a = a + (c - a) * f; };
    for (std::size_t r = 0; r < out.robotAt.size(); ++r) lerp(out.robotAt[r], b.robotAt[r]);
    for (std::size_t o = 0; o < out.objectAt.size(); ++o)
      if (out.holder[o] == b.holder[o]) lerp(out.objectAt[o], b.objectAt[o]);
  }
  out.time = t;
  const auto done = std::upper_bound(times_.begin(), times_.end(), t);
  out.cost = done == times_.begin()
                 ? 0.0
                 : costAfter_[static_cast<std::size_t>(done - times_.begin()) - 1];
  out.robotSatisfied.assign(satisfiedAt_.size(), 0);
  for (std::size_t r = 0; r < satisfiedAt_.size(); ++r)
    out.robotSatisfied[r] = satisfiedAt_[r] <= t;
  return out;
}

SceneState SampledMotion::afterEvents(std::size_t k) const {
  k = std::min(k, events_.size());
  if (k == 0) return initial_;
  SceneState s = at(k == 0 ? 0.0 : times_[k - 1]);
  if (k > 0) s.cost = costAfter_[k - 1];
  return s;
}

}  // namespace lockstep::render

#include "core/model/run_replay.hpp"

#include <algorithm>
#include <cassert>

#include "core/model/plan_result.hpp"

namespace lockstep::core {

RunReplay::RunReplay(const Problem& p) : p_(&p), store_(p.formulas), state_(TeamState::initial(p)) {
  dfas_.reserve(p.robots.size());
  for (const auto& r : p.robots) dfas_.emplace_back(store_, r.spec);
  q_.assign(p.robots.size(), ltl::Dfa::kInitial);
  started_.assign(p.robots.size(), 0);
  robotCost_.assign(p.robots.size(), 0.0);
  letter_.assign(p.robots.size(), 0);
  letterKnown_.assign(p.robots.size(), 0);
  stepFrom_.assign(p.robots.size(), ltl::Dfa::kInitial);
  stepTo_.assign(p.robots.size(), ltl::Dfa::kInitial);
  dirty_.assign(p.robots.size(), 0);
  listed_.assign(p.robots.size(), 0);
  mentionedBy_.resize(p.objects.size());
  for (std::size_t i = 0; i < dfas_.size(); ++i) {
    for (ltl::AtomId a : dfas_[i].atoms()) {
      const ltl::Atom& atom = store_.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At || !atom.object.valid()) continue;
      auto& robots = mentionedBy_[atom.object.index()];
      if (robots.empty() || robots.back() != RobotId::fromIndex(i))
        robots.push_back(RobotId::fromIndex(i));
    }
  }
}

bool RunReplay::stepRobot(std::size_t i, bool same) {
  if (state_.present[i] == 0) return false;
  if (!same) {
    letter_[i] = letterOf(store_, dfas_[i], RobotId::fromIndex(i), state_);
    letterKnown_[i] = 1;
  }
  if (!same || stepFrom_[i] != q_[i]) {
    stepFrom_[i] = q_[i];
    stepTo_[i] = dfas_[i].step(q_[i], letter_[i]);
  }
  q_[i] = stepTo_[i];
  started_[i] = 1;
  return stepFrom_[i] != q_[i];
}

void RunReplay::readLetter(const Event* e) {
  if (!e) {
    moving_.clear();
    for (std::size_t i = 0; i < dfas_.size(); ++i) {
      dirty_[i] = 0;
      listed_[i] = stepRobot(i, false);
      if (listed_[i]) moving_.push_back(i);
    }
    return;
  }
  // After event e, only the letters of its robot and of the robots whose specs mention its
  // object can change (`at` and `carry` atoms are about the robot itself). Every other robot
  // reads the letter it read before: one whose automaton took a loop with it stays where it
  // is, so only the robots still moving and those e concerns step (in index order, as a pass
  // over every robot would).
  const std::size_t before = moving_.size();
  auto concern = [&](std::size_t i) {
    dirty_[i] = 1;
    if (!listed_[i]) {
      listed_[i] = 1;
      moving_.push_back(i);
    }
  };
  concern(e->robot.index());
  if (e->kind != ActionKind::Move && e->object.valid())
    for (RobotId r : mentionedBy_[e->object.index()]) concern(r.index());
  if (moving_.size() > before) std::sort(moving_.begin(), moving_.end());
  std::size_t kept = 0;
  for (std::size_t i : moving_) {
    const bool same = letterKnown_[i] && !dirty_[i];
    dirty_[i] = 0;
    if (stepRobot(i, same))
      moving_[kept++] = i;
    else
      listed_[i] = 0;
  }
  moving_.resize(kept);
}

bool RunReplay::settle() {
  const std::size_t first = nextDisturbance_;
  while (nextDisturbance_ < p_->disturbances.size() &&
         p_->disturbances[nextDisturbance_].after <= eventsDone_) {
    const Disturbance& d = p_->disturbances[nextDisturbance_++];
    applyDisturbance(state_, d);
    // A robot's spec is evaluated from the moment it joins: one that left and joins again
    // (its agent came back) starts its automaton afresh, as its new agent does.
    if (d.kind == Disturbance::Kind::Join) {
      q_[d.robot.index()] = ltl::Dfa::kInitial;
      started_[d.robot.index()] = 0;
    }
  }
  settled_ =
      std::span<const Disturbance>(p_->disturbances).subspan(first, nextDisturbance_ - first);
  if (settled_.empty() && initialRead_) return false;
  initialRead_ = true;
  readLetter(nullptr);
  return true;
}

std::optional<std::string> RunReplay::apply(const Event& e) {
  assert(initialRead_ && "settle() reads the initial letter before the first event");
  if (auto err = applyEvent(*p_, state_, e)) {
    if (legal_) {
      legal_ = false;
      error_ = *err;
      errorIndex_ = eventsDone_;
    }
    return err;
  }
  const double c = actionCost(p_->robot(e.robot).costs, e.kind);
  robotCost_[e.robot.index()] += c;
  cost_ += c;
  ++eventsDone_;
  settled_ = {};
  readLetter(&e);
  return std::nullopt;
}

std::optional<std::string> RunReplay::step(const Event& e) {
  auto err = apply(e);
  if (!err) settle();
  return err;
}

bool RunReplay::satisfied(RobotId r) const {
  return started_[r.index()] != 0 && dfas_[r.index()].accepting(q_[r.index()]);
}

RunReport RunReplay::report() const {
  RunReport rep;
  rep.legal = legal_;
  rep.error = error_;
  rep.errorIndex = errorIndex_;
  rep.robotCost = robotCost_;
  rep.robotSatisfied.resize(dfas_.size());
  rep.robotPresent.resize(dfas_.size());
  for (std::size_t i = 0; i < dfas_.size(); ++i) {
    rep.robotSatisfied[i] = satisfied(RobotId::fromIndex(i));
    rep.robotPresent[i] = state_.present[i] != 0;
  }
  for (double c : rep.robotCost) rep.cost += c;
  return rep;
}

RunReport replay(const Problem& p, const std::vector<Event>& events) {
  RunReplay run(p);
  run.settle();
  for (const Event& e : events)
    if (run.step(e)) break;
  return run.report();
}

bool replaysCheaper(const Problem& p, const std::vector<Event>& events, double cost) {
  const RunReport rep = replay(p, events);
  return rep.legal && rep.allSatisfied() && rep.cost < cost - 1e-9;
}

void scoreRun(const Problem& p, PlanResult& result) {
  const RunReport rep = result.noticed.empty()
                            ? replay(p, result.events)
                            : replay(withNoticed(p, result.noticed), result.events);
  assert(rep.legal && "planners produce legal runs");
  result.cost = rep.cost;
  result.robotCost = rep.robotCost;
  result.robotSatisfied = rep.robotSatisfied;
  result.robotPresent = rep.robotPresent;
  result.satisfied = rep.allSatisfied();
}

}  // namespace lockstep::core

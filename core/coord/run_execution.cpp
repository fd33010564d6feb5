#include "core/coord/run_execution.hpp"

#include <algorithm>
#include <utility>

#include "core/ltl/dfa.hpp"

namespace lockstep::core::coord {

namespace {

// One search of the run for formula `f` (over `store`) with `movable` the objects it may touch.
GoalRun searchFormula(const Problem& problem, ltl::FormulaStore& store, RobotId self,
                      const TeamState& view, DistanceCache& dist, ltl::FormulaId f,
                      const std::vector<ObjectId>& movable, RegionId avoid,
                      const search::SearchOptions& options, std::size_t& expanded) {
  GoalRun out;
  if (f == store.falseF()) return out;
  ltl::Dfa dfa(store, f);
  search::SearchTask task;
  task.start = view;
  task.active = {self};
  task.tracked = {self};
  task.dfaStart = {dfa.step(ltl::Dfa::kInitial, letterOf(store, dfa, self, view))};
  task.movable = movable;
  task.restrictObjects = true;
  task.distances = &dist;
  if (avoid.valid()) task.avoid.push_back({self, avoid});
  search::SearchResult r = search::searchRobot(problem, store, dfa, task, options);
  expanded += r.stats.expanded;
  if (r.status == search::SearchStatus::LimitReached) out.limit = r.reason;
  if (r.status != search::SearchStatus::Found) return out;
  out.found = true;
  out.objects = movable;
  out.cost = r.cost;
  out.events = std::move(r.events);
  return out;
}

}  // namespace

GoalRun searchRun(const Problem& problem, ltl::FormulaStore& store, RobotId self,
                  const TeamState& view, DistanceCache& dist, const RunGoals& want,
                  const search::SearchOptions& options, std::size_t& expanded) {
  std::vector<ObjectId> movable;
  for (const ltl::Atom& g : want.goals)
    if (g.kind != ltl::AtomKind::At) movable.push_back(g.object);
  const std::vector<ObjectId> goalObjects = movable;
  for (ltl::AtomId a : store.atomsOf(want.spec))
    if (store.atomInfo(a).kind != ltl::AtomKind::At) movable.push_back(store.atomInfo(a).object);
  std::sort(movable.begin(), movable.end());
  movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
  // Do not touch other objects until the goals hold (thesis: (AND !carry(o_k)) U goal).
  std::vector<ltl::FormulaId> guard;
  for (ObjectId o : movable)
    if (std::find(goalObjects.begin(), goalObjects.end(), o) == goalObjects.end())
      guard.push_back(store.notAtom({ltl::AtomKind::Carry, o, {}}));
  const ltl::FormulaId g = store.andOf(guard);
  std::vector<ltl::FormulaId> parts{want.spec};
  for (const ltl::Atom& goal : want.goals) parts.push_back(store.until(g, store.atom(goal)));
  const ltl::FormulaId f = store.andOf(parts);
  // Deliveries of distinct objects, for the runs that make them one after the other.
  std::vector<std::size_t> deliveries;
  for (std::size_t i = 0; i < want.goals.size(); ++i) {
    const ltl::Atom& a = want.goals[i];
    bool distinct = a.kind == ltl::AtomKind::In;
    for (std::size_t j : deliveries) distinct = distinct && want.goals[j].object != a.object;
    if (distinct) deliveries.push_back(i);
  }
  if (deliveries.size() < 2 || want.sequencedAfterStates == 0 ||
      want.sequencedAfterStates >= options.maxStates)
    return searchFormula(problem, store, self, view, dist, f, movable, want.avoid, options,
                         expanded);
  // Several deliveries: the cheapest run may put an object down on the way and fetch it again
  // later, which the search's bound does not price, so its search can explode. Past a first
  // bound, the deliveries are made one after the other instead (no object of a later one is
  // carried before the earlier ones hold), in every order for up to three, else in the order
  // given; the cheapest such run is taken, the earliest order on ties.
  search::SearchOptions first = options;
  first.maxStates = want.sequencedAfterStates;
  GoalRun exact =
      searchFormula(problem, store, self, view, dist, f, movable, want.avoid, first, expanded);
  if (exact.found || exact.limit.empty()) return exact;
  std::vector<std::size_t> order = deliveries;
  GoalRun best;
  do {
    std::vector<ltl::FormulaId> seq{f};
    for (std::size_t k = 0; k + 1 < order.size(); ++k) {
      std::vector<ltl::FormulaId> later;
      for (std::size_t j = k + 1; j < order.size(); ++j)
        later.push_back(store.notAtom({ltl::AtomKind::Carry, want.goals[order[j]].object, {}}));
      seq.push_back(store.until(store.andOf(later), store.atom(want.goals[order[k]])));
    }
    GoalRun run = searchFormula(problem, store, self, view, dist, store.andOf(seq), movable,
                                want.avoid, options, expanded);
    if (run.found && (!best.found || run.cost < best.cost)) {
      best = std::move(run);
      best.sequenced = true;
    }
  } while (deliveries.size() <= 3 && std::next_permutation(order.begin(), order.end()));
  if (best.found) return best;
  // No order works (the robot holds a later delivery's object, or the spec asks for an order
  // not tried): the search of every run, within the whole bound, as without the first one.
  return searchFormula(problem, store, self, view, dist, f, movable, want.avoid, options, expanded);
}

bool canBeViolated(const ltl::FormulaStore& store, ltl::FormulaId f) {
  const ltl::Op op = store.op(f);
  if (op == ltl::Op::NotAtom || op == ltl::Op::Until) return true;
  for (ltl::FormulaId k : store.kids(f))
    if (canBeViolated(store, k)) return true;
  return false;
}

RunExecution::Step RunExecution::step(const SearchFn& search, const ActFn& act) {
  if (!following()) {
    // After giving way, a way around the robot in the way first; else the usual run.
    GoalRun s;
    if (avoidNext_.valid()) s = search(avoidNext_);
    if (!s.found) s = search(RegionId());
    avoidNext_ = RegionId();
    if (!s.found) return {Step::Kind::NoRun, {}, {}};
    follow(std::move(s.events), std::move(s.objects));
    if (run_.empty()) {
      valid_ = false;
      return {Step::Kind::Empty, {}, {}};
    }
  }
  const Event e = run_[pos_];
  ActResult r = act(e);
  switch (r.kind) {
    case ActResult::Kind::Refused:
      valid_ = false;
      return {Step::Kind::Refused, e, std::move(r.why)};
    case ActResult::Kind::Started:
      inFlight_ = e;
      inFlightRun_ = id_;
      return {Step::Kind::Started, e, {}};
    case ActResult::Kind::Done:
      break;
  }
  ++pos_;
  return {Step::Kind::Done, e, {}};
}

void RunExecution::follow(std::vector<Event> events, std::vector<ObjectId> objects) {
  run_ = std::move(events);
  objects_ = std::move(objects);
  pos_ = 0;
  valid_ = true;
  ++id_;
}

void RunExecution::othersEvent(const Event& e) {
  if (e.kind != ActionKind::Move && std::binary_search(objects_.begin(), objects_.end(), e.object))
    valid_ = false;
}

void RunExecution::completed(const Event& e) {
  const bool planned = inFlight_ && *inFlight_ == e;
  if (planned && valid_ && inFlightRun_ == id_ && pos_ < run_.size() && run_[pos_] == e)
    ++pos_;
  else
    valid_ = false;  // a detour, or the run changed meanwhile: search again from here
  if (planned) inFlight_.reset();
}

void RunExecution::aborted(RegionId avoid) {
  inFlight_.reset();
  valid_ = false;
  avoidNext_ = avoid;
}

std::vector<Event> RunExecution::remaining() const {
  if (!following()) return {};
  return {run_.begin() + static_cast<std::ptrdiff_t>(pos_), run_.end()};
}

}  // namespace lockstep::core::coord

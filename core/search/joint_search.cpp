#include "core/search/joint_search.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/search/action_order.hpp"
#include "core/search/key_layout.hpp"
#include "core/search/lower_bound.hpp"
#include "core/search/open_list.hpp"
#include "core/search/state_table.hpp"
#include "core/search/task_tables.hpp"
#include "core/search/walk_bound.hpp"

namespace lockstep::core::search {
namespace {

// The automata of `robots`, looked up in `dfaOf` (per robot of the problem).
std::vector<const ltl::Dfa*> automataOf(const std::vector<ltl::Dfa*>& dfaOf,
                                        const std::vector<RobotId>& robots) {
  std::vector<const ltl::Dfa*> out;
  for (RobotId r : robots) {
    assert(dfaOf[r.index()] && "tracked robots have an automaton");
    out.push_back(dfaOf[r.index()]);
  }
  return out;
}

class JointSearch {
 public:
  JointSearch(const Problem& p, ltl::FormulaStore& store, std::vector<ltl::Dfa*> dfaOf,
              const SearchTask& task, const SearchOptions& opt)
      : p_(p),
        store_(store),
        dfaOf_(std::move(dfaOf)),
        task_(task),
        opt_(opt),
        dist_(task.distances ? *task.distances : ownDist_.emplace(p.workspace)),
        trackedDfa_(automataOf(dfaOf_, task.tracked)),
        heuristic_(p, store, task.active, dist_, task.tracked, trackedDfa_),
        movable_(movableObjects(p, task)) {
    slot_.assign(p.objects.size(), -1);
    for (std::size_t k = 0; k < movable_.size(); ++k) slot_[movable_[k]] = static_cast<int>(k);
  }

  SearchResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    SearchResult res = search();
    res.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

 private:
  using Mover = TaskTables::Mover;

  // Steps tracked robot t's automaton state q[t] on its letter in s; false when the automaton
  // died or outgrew its field (overflow_).
  bool advance(std::size_t t, const TeamState& s, std::vector<ltl::Dfa::State>& q) {
    ltl::Dfa& d = dfa(tables_.tracked[t].robot.index());
    const ltl::Dfa::State next = d.step(q[t], letterOf(store_, d, tables_.tracked[t].robot, s));
    if (next >= dfaLimit_[t]) {
      overflow_ = true;
      return false;
    }
    q[t] = next;
    return !d.dead(next);
  }

  // Writes the automaton states of the robots whose specs mention object o into a key.
  void setDfaFields(std::uint64_t* key, std::size_t o) const {
    for (std::size_t t = 0; t < tables_.tracked.size(); ++t)
      if (tables_.tracked[t].objectUse[o]) set(key, layout_.automaton(t), q_[t]);
  }

  // Looks up the successors a batch of expansions buffered (their hash slots were prefetched
  // as they were generated: the lookups are memory-bound, and issuing them together overlaps
  // the misses), stores the new and improved ones and opens them.
  void flush() {
    if (table_.readsEntries())
      for (std::size_t k = 0; k < pendingCount_; ++k) table_.prefetchEntry(pending_[k].hash);
    for (std::size_t k = 0; k < pendingCount_; ++k) {
      const Pending& e = pending_[k];
      const std::uint64_t* key = pendingKeys_.data() + k * layout_.words();
      const StateTable::Found found = table_.find(key, e.hash);
      if (!found.inserted && table_.noBetter(found, e.g)) continue;
      table_.setPath(found, e.g, e.parent);
      const std::uint32_t idx = found.idx;
      if (!opt_.useHeuristic) {
        open_.push(e.g, idx);
        continue;
      }
      if (found.inserted) {  // its bound is not known yet
        layout_.unpack(key, next_, nextQ_);
        double h = heuristic_(next_, nextQ_);
        if (const int w = order_.walker(key); w >= 0 && walkBound_ && !std::isinf(h))
          h = std::max(h, (*walkBound_)(next_, nextQ_, static_cast<std::size_t>(w),
                                        order_.footprint(key), order_));
        table_.setH(idx, h);
      }
      const double h = table_.h(idx);
      if (std::isinf(h)) continue;
      open_.push(e.g + h, idx);
    }
    pendingCount_ = 0;
  }

  // The expanded state's team state and automaton states (cur_, q_), decoded on first use:
  // most successors only change packed fields and never need them.
  void ensureUnpacked() {
    if (curValid_) return;
    layout_.unpack(base_, cur_, q_);
    curValid_ = true;
  }

  // Steps the mover's automaton for a move here -> to; false when it died.
  bool moveAutomaton(const Mover& m, RegionId here, RegionId to, std::uint64_t* key) {
    ensureUnpacked();
    const auto ts = static_cast<std::size_t>(m.tracked);
    cur_.robotAt[m.robot] = to;
    const ltl::Dfa::State saved = q_[ts];
    const bool alive = advance(ts, cur_, q_);
    set(key, layout_.automaton(ts), q_[ts]);
    q_[ts] = saved;
    cur_.robotAt[m.robot] = here;
    return alive;
  }

  // Steps the automata that mention object o for a pick (by m, here) or a drop; false when
  // one of them died.
  bool objectAutomata(const Mover& m, std::size_t o, bool pick, RegionId here, std::uint64_t* key) {
    ensureUnpacked();
    cur_.carrying[m.robot] = pick ? ObjectId::fromIndex(o) : ObjectId();
    cur_.objectAt[o] = pick ? RegionId() : here;
    const bool alive = advanceObject(o);
    if (alive) setDfaFields(key, o);
    restore();
    cur_.carrying[m.robot] = pick ? ObjectId() : ObjectId::fromIndex(o);
    cur_.objectAt[o] = pick ? here : RegionId();
    return alive;
  }

  // Writes the successors of state idx (cost g) to the batch buffer. A successor starts as a
  // copy of the state's key; only the acting robot's fields and the automata its action
  // concerns change. Hot state lives in locals: stores through the key pointers could
  // otherwise alias members and force reloads. kWords is the key's word count when known at
  // compile time (the common one-word key), else 0.
  template <std::size_t kWords>
  void expand(std::uint32_t idx, double g) {
    const auto& regions = p_.workspace;
    const std::size_t W = kWords != 0 ? kWords : layout_.words();
    const std::uint64_t* base = table_.key(idx);
    base_ = base;
    curValid_ = false;
    const std::uint32_t parent = table_.parent(idx);
    const std::uint64_t* parentKey = parent == StateTable::kNoParent ? nullptr : table_.key(parent);
    const StateTable::Prefetcher prefetcher = table_.prefetcher();
    std::uint64_t* out = pendingKeys_.data() + pendingCount_ * W;
    Pending* pend = pending_.data() + pendingCount_;
    std::size_t generated = 0;
    auto begin = [&] {
      assert(pend < pending_.data() + pending_.size() && "successor buffer sized for a batch");
      if (W == 1)
        out[0] = base[0];
      else
        std::copy(base, base + W, out);
      return out;
    };
    auto commit = [&](double cost) {
      ++generated;
      const std::uint64_t h = StateTable::hashOf(out, W);
      prefetcher.prefetch(h);
      *pend++ = {g + cost, h, idx};
      out += W;
    };
    const auto none = static_cast<std::uint64_t>(regions.regionCount());
    for (std::size_t a = 0; a < tables_.movers.size(); ++a) {
      const Mover& m = tables_.movers[a];
      const ActionOrder::Permit permit = order_.permit(base, a);
      if (!permit.may) continue;
      const std::uint32_t need = permit.need;
      const Field pos = m.pos, carry = m.carry;
      const std::uint8_t* atRegion = m.atRegion;
      const std::uint8_t* avoid = m.avoid;
      const double move = m.move;
      const auto hereValue = static_cast<RegionId::Rep>(get(base, pos));
      const RegionId here(hereValue);
      // Moving straight back to the parent never improves it (costs are positive).
      std::uint64_t back = ~std::uint64_t{0};
      if (parentKey && get(parentKey, pos) != hereValue) back = get(parentKey, pos);
      // Moves. Only the mover's own `at` atoms change; the others' letters repeat (stuttering).
      for (RegionId nb : regions.neighbours(here)) {
        if (avoid && avoid[nb.index()]) continue;
        std::uint64_t* key = begin();
        key[pos.word] ^= static_cast<std::uint64_t>(hereValue ^ nb.value) << pos.shift;
        if (atRegion && (atRegion[here.index()] | atRegion[nb.index()])) {
          if (!order_.dependent(order_.moveEvent(a), need) || !moveAutomaton(m, here, nb, key))
            continue;
          order_.markEvent(key, a, order_.moveEvent(a));
        } else {
          order_.markWalk(key, a, need);
        }
        if (nb.value == back && std::equal(key, key + W, parentKey)) {
          ++generated;
          continue;
        }
        commit(move);
      }
      const std::uint64_t carried = get(base, carry);
      if (carried == 0) {
        for (std::size_t k = 0; k < movable_.size(); ++k) {
          if (get(base, layout_.place(k)) != hereValue) continue;
          const std::size_t o = movable_[k];
          if (!order_.dependent(order_.objectEvent(o), need)) continue;
          std::uint64_t* key = begin();
          set(key, carry, o + 1);
          set(key, layout_.place(k), none);
          if (tables_.objectTracked[o] && !objectAutomata(m, o, true, here, key)) continue;
          order_.markEvent(key, a, order_.objectEvent(o));
          commit(m.pick);
        }
      } else {
        const std::size_t o = carried - 1;
        assert(slot_[o] >= 0 && "a carried object is movable");
        if (!order_.dependent(order_.objectEvent(o), need)) continue;
        std::uint64_t* key = begin();
        set(key, carry, 0);
        set(key, layout_.place(static_cast<std::size_t>(slot_[o])), hereValue);
        if (tables_.objectTracked[o] && !objectAutomata(m, o, false, here, key)) continue;
        order_.markEvent(key, a, order_.objectEvent(o));
        commit(m.drop);
      }
    }
    pendingCount_ = static_cast<std::size_t>(pend - pending_.data());
    stats_.generated += generated;
  }

  // Advances every tracked robot whose spec mentions object o; keeps a copy to restore.
  bool advanceObject(std::size_t o) {
    savedQ_ = q_;
    for (std::size_t t = 0; t < tables_.tracked.size(); ++t) {
      if (!tables_.tracked[t].objectUse[o]) continue;
      if (!advance(t, cur_, q_)) return false;
    }
    return true;
  }
  void restore() { q_ = savedQ_; }

  bool goal(const std::uint64_t* key) const {
    for (std::size_t t = 0; t < tables_.tracked.size(); ++t)
      if (!trackedDfa_[t]->accepting(static_cast<ltl::Dfa::State>(get(key, layout_.automaton(t)))))
        return false;
    return true;
  }

  // The run to `idx`, read off the keys along its path.
  std::vector<Event> reconstruct(std::uint32_t idx) {
    std::vector<std::uint32_t> path{idx};
    while (table_.parent(path.back()) != StateTable::kNoParent)
      path.push_back(table_.parent(path.back()));
    std::reverse(path.begin(), path.end());
    std::vector<Event> events;
    TeamState s = task_.start;
    for (std::size_t k = 1; k < path.size(); ++k) {
      const std::uint64_t* before = table_.key(path[k - 1]);
      const std::uint64_t* after = table_.key(path[k]);
      const Event e = layout_.step(before, after, s);
      [[maybe_unused]] auto err = applyEvent(p_, s, e);
      assert(!err && "reconstructed runs are legal");
      events.push_back(e);
    }
    return events;
  }

  SearchResult search() {
    SearchResult res;
    if (!planLayout()) {
      res.status = SearchStatus::Unsupported;
      res.reason = "the joint state of " + std::to_string(task_.active.size()) + " robots and " +
                   std::to_string(movable_.size()) + " movable objects on " +
                   std::to_string(p_.workspace.regionCount()) + " regions needs " +
                   std::to_string(layout_.bits()) + " bits in " + std::to_string(layout_.words()) +
                   " words of 64 (a field does not straddle two words), more than the " +
                   std::to_string(KeyLayout::kMaxWords) +
                   " words the exact planner packs a state into";
      return res;
    }
    tables_ = TaskTables(p_, store_, task_, trackedDfa_, layout_);
    if (reduce_)
      order_ = ActionOrder(tables_, p_.objects.size(), layout_.context(0), layout_.context(1));
    if (reduce_ && opt_.useHeuristic) {
      std::vector<ltl::Dfa*> dfas;
      for (RobotId r : task_.tracked) dfas.push_back(&dfa(r.index()));
      walkBound_.emplace(p_, store_, tables_, movable_, std::move(dfas), dfaLimit_, dist_,
                         heuristic_);
    }
    allocate();
    openRoot();
    explore(res);
    if (open_.empty() && res.status != SearchStatus::Found &&
        res.status != SearchStatus::LimitReached) {
      res.status = SearchStatus::Exhausted;
      res.reason = "all " + std::to_string(table_.size()) + " reachable joint states were explored";
    }
    stats_.stored = table_.size();
    stats_.bytes = table_.bytes() + open_.bytes();
    res.stats = SearchStats{stats_.expanded, stats_.generated, stats_.stored,
                            stats_.bytes,    layout_.bits(),   0.0};
    return res;
  }

  // Lays out the packed key; false when the joint state does not fit it.
  bool planLayout() {
    std::vector<unsigned> automatonBits;
    for (const ltl::Dfa* d : trackedDfa_) {
      const unsigned bits = d->complete() ? bitsFor(d->size()) : 16u;
      dfaLimit_.push_back(std::size_t{1} << bits);
      automatonBits.push_back(bits);
    }
    // The reduction's context fields, unless they would make the key too long for the search.
    reduce_ = opt_.reduceOrders && ActionOrder::applies(task_.active.size(), task_.tracked.size());
    if (reduce_) {
      layout_ = KeyLayout(p_, task_.active, movable_, automatonBits,
                          ActionOrder::contextBits(task_.active.size(), p_.objects.size()));
      if (layout_.fits()) return true;
      reduce_ = false;
    }
    layout_ = KeyLayout(p_, task_.active, movable_, automatonBits);
    return layout_.fits();
  }

  // Sizes the batch buffers, the open list (a bucket queue for whole-number costs) and the
  // state table.
  void allocate() {
    std::size_t maxDegree = 0;
    for (std::size_t r = 0; r < p_.workspace.regionCount(); ++r)
      maxDegree = std::max(maxDegree, p_.workspace.neighbours(RegionId::fromIndex(r)).size());
    const std::size_t perExpansion = task_.active.size() * (maxDegree + movable_.size() + 1);
    pending_.assign(kBatch * perExpansion, Pending{});
    pendingKeys_.assign(kBatch * perExpansion * layout_.words(), 0);
    bool integral = true;
    for (RobotId r : task_.active) {
      const Costs& c = p_.robot(r).costs;
      for (double w : {c.move, c.pick, c.drop})
        if (w != std::floor(w) || w > 1e6) integral = false;
    }
    open_ = OpenList(integral);
    // The table may pass the limit by one batch before the search checks.
    maxStates_ =
        std::min<std::size_t>(opt_.maxStates, StateTable::kNoParent - 2 - pending_.size() - 1);
    table_ = StateTable(layout_.words(), layout_.bits(), maxStates_ + pending_.size() + 1,
                        opt_.useHeuristic);
  }

  // Stores the start state and opens it (unless the heuristic rules it out).
  void openRoot() {
    cur_ = task_.start;
    q_ = task_.dfaStart;
    next_ = cur_;
    nextQ_ = q_;
    for (std::size_t t = 0; t < q_.size(); ++t) {
      if (q_[t] >= dfaLimit_[t]) overflow_ = true;
    }
    std::vector<std::uint64_t> key(layout_.words(), 0);
    layout_.pack(cur_, q_, key.data());
    auto [root, inserted] = table_.insert(key.data());
    (void)inserted;
    table_.setPath(root, 0.0, StateTable::kNoParent);
    if (opt_.useHeuristic) table_.setH(root, heuristic_(cur_, q_));
    const double h0 = table_.h(root);
    if (!std::isinf(h0)) open_.push(h0, root);
  }

  // Expands states in small batches so that the table lookups of a whole batch overlap in
  // memory, until a goal, the end of the open list or the state limit. Expanding a state
  // slightly out of order is safe (a state whose cost improves later is reopened); a goal is
  // accepted only when it is the first of its batch, i.e. the minimum of the open list, which
  // keeps the result optimal.
  // Why the search must stop at the options' memory or time bound, or "".
  std::string overLimits() const {
    const std::size_t bytes = table_.bytes() + open_.bytes();
    if (opt_.maxBytes != 0 && bytes > opt_.maxBytes)
      return "the search stopped at the memory limit: " + std::to_string(bytes >> 20) +
             " MiB held by " + std::to_string(table_.size()) + " joint states (--memory-limit " +
             std::to_string(opt_.maxBytes >> 20) + ")";
    if (std::chrono::steady_clock::now() >= opt_.deadline)
      return "the search stopped at the time limit after storing " + std::to_string(table_.size()) +
             " joint states (--time-limit)";
    return {};
  }

  void explore(SearchResult& res) {
    std::uint32_t batch[kBatch];
    std::size_t batches = 0;
    while (!open_.empty()) {
      open_.peek(kBatch, [this](std::uint32_t i) { table_.prefetchState(i); });
      std::size_t n = 0;
      bool found = false;
      while (n < kBatch && !open_.empty()) {
        const auto [f, idx] = open_.pop();
        const double g = table_.g(idx);
        if (f > g + (opt_.useHeuristic ? table_.h(idx) : 0.0) + 1e-9) continue;  // stale entry
        if (goal(table_.key(idx))) {
          if (n == 0) {
            res.status = SearchStatus::Found;
            res.cost = g;
            res.events = reconstruct(idx);
            found = true;
          } else {
            open_.push(f, idx);  // decided after this batch
          }
          break;
        }
        batch[n++] = idx;
      }
      if (found) break;
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t idx = batch[k];
        ++stats_.expanded;
        if (layout_.words() == 1)
          expand<1>(idx, table_.g(idx));
        else
          expand<0>(idx, table_.g(idx));
      }
      flush();
      if (table_.size() > maxStates_ || overflow_) {
        res.status = SearchStatus::LimitReached;
        res.reason = overflow_ ? "an automaton grew beyond the packed state (65,536 states)"
                               : "the search stopped after storing " +
                                     std::to_string(table_.size()) + " joint states (--max-states)";
        break;
      }
      if (++batches % 32 == 0) {
        if (const std::string why = overLimits(); !why.empty()) {
          res.status = SearchStatus::LimitReached;
          res.reason = why;
          break;
        }
      }
    }
  }

  static constexpr std::size_t kBatch = 8;

  ltl::Dfa& dfa(std::size_t robot) const {
    assert(dfaOf_[robot] && "tracked robots have an automaton");
    return *dfaOf_[robot];
  }

  const Problem& p_;
  ltl::FormulaStore& store_;
  std::vector<ltl::Dfa*> dfaOf_;  // per robot of the problem; null for those without one
  const SearchTask& task_;
  SearchOptions opt_;
  std::optional<DistanceCache> ownDist_;  // when the task brings no distance tables
  DistanceCache& dist_;
  std::vector<const ltl::Dfa*> trackedDfa_;  // per tracked robot
  JointHeuristic heuristic_;
  std::vector<std::size_t> movable_;  // objects that may be picked, in index order
  std::vector<int> slot_;             // per object: its index in movable_, or -1

  KeyLayout layout_;
  std::vector<std::size_t> dfaLimit_;  // per tracked robot: automaton states its field holds
  TaskTables tables_;
  bool reduce_ = false;  // the partial-order reduction is on (order_)
  ActionOrder order_;
  std::optional<WalkBound> walkBound_;  // with order_ and the heuristic
  bool overflow_ = false;
  std::size_t maxStates_ = 0;  // opt_.maxStates, within what 32-bit indices allow

  StateTable table_{1};
  OpenList open_{true};
  TeamState cur_;
  std::vector<ltl::Dfa::State> q_, savedQ_;
  const std::uint64_t* base_ = nullptr;  // key of the state being expanded
  bool curValid_ = false;                // cur_ and q_ hold base_'s state
  struct Pending {
    double g = 0.0;
    std::uint64_t hash = 0;
    std::uint32_t parent = 0;
  };
  std::vector<Pending> pending_;  // the batch's successors (pendingCount_ of them)
  std::size_t pendingCount_ = 0;
  std::vector<std::uint64_t> pendingKeys_;
  TeamState next_;  // a new successor's state, for its heuristic
  std::vector<ltl::Dfa::State> nextQ_;
  SearchStats stats_;
};

}  // namespace

SearchResult searchJoint(const Problem& problem, ltl::FormulaStore& store,
                         std::vector<ltl::Dfa>& dfas, const SearchTask& task,
                         const SearchOptions& options) {
  std::vector<ltl::Dfa*> dfaOf(problem.robots.size(), nullptr);
  for (std::size_t i = 0; i < dfas.size() && i < dfaOf.size(); ++i) dfaOf[i] = &dfas[i];
  return JointSearch(problem, store, std::move(dfaOf), task, options).run();
}

SearchResult searchRobot(const Problem& problem, ltl::FormulaStore& store, ltl::Dfa& dfa,
                         const SearchTask& task, const SearchOptions& options) {
  assert(task.tracked.size() == 1 && "one tracked robot");
  std::vector<ltl::Dfa*> dfaOf(problem.robots.size(), nullptr);
  dfaOf[task.tracked[0].index()] = &dfa;
  return JointSearch(problem, store, std::move(dfaOf), task, options).run();
}

}  // namespace lockstep::core::search

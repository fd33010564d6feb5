#include "core/search/joint_search.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/search/open_list.hpp"
#include "core/search/state_table.hpp"

namespace lockstep::core::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

unsigned bitsFor(std::size_t values) {
  return values <= 1 ? 1u : static_cast<unsigned>(std::bit_width(values - 1));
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
        dist_(task.distances ? *task.distances : ownDist_.emplace(p.workspace)) {
    slot_.assign(p.objects.size(), -1);
    if (task.movable.empty() && !task.restrictObjects) {
      for (std::size_t o = 0; o < p.objects.size(); ++o) movable_.push_back(o);
    } else {
      for (ObjectId o : task.movable) movable_.push_back(o.index());
      for (RobotId r : task.active)
        if (task.start.carrying[r.index()].valid())
          movable_.push_back(task.start.carrying[r.index()].index());
      std::sort(movable_.begin(), movable_.end());
      movable_.erase(std::unique(movable_.begin(), movable_.end()), movable_.end());
    }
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
  struct Field {
    std::uint16_t word = 0;
    std::uint8_t shift = 0;
    std::uint64_t mask = 0;
  };

  struct TrackedInfo {
    RobotId robot;
    std::vector<std::uint8_t> atRegion;   // per region: the spec mentions at(region)
    std::vector<std::uint8_t> objectUse;  // per object: the spec mentions it
  };

  // What expanding needs of one active robot, gathered once per search.
  struct Mover {
    std::size_t robot = 0;  // index in the problem
    Field pos, carry;
    int tracked = -1;                        // its slot in tracked_, or -1
    const std::uint8_t* atRegion = nullptr;  // per region: its spec mentions at(region)
    const std::uint8_t* avoid = nullptr;     // per region: it may not enter
    double move = 0.0, pick = 0.0, drop = 0.0;
  };

  // --- packing -------------------------------------------------------------------------------

  bool layout() {
    std::size_t word = 0;
    unsigned used = 0;
    auto field = [&](unsigned bits) {
      if (used + bits > 64) {
        ++word;
        used = 0;
      }
      Field f;
      f.word = static_cast<std::uint16_t>(word);
      f.shift = static_cast<std::uint8_t>(used);
      f.mask = bits >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << bits) - 1);
      used += bits;
      totalBits_ += bits;
      return f;
    };
    const std::size_t R = p_.workspace.regionCount();
    const unsigned regionBits = bitsFor(R);
    for (std::size_t i = 0; i < task_.active.size(); ++i) {
      robotField_.push_back(field(regionBits));
      carryField_.push_back(field(bitsFor(p_.objects.size() + 1)));
    }
    for (std::size_t k = 0; k < movable_.size(); ++k) placeField_.push_back(field(bitsFor(R + 1)));
    for (RobotId r : task_.tracked) {
      const ltl::Dfa& d = dfa(r.index());
      const unsigned bits = d.complete() ? bitsFor(d.size()) : 16u;
      dfaLimit_.push_back(std::size_t{1} << bits);
      dfaField_.push_back(field(bits));
    }
    words_ = word + 1;
    return words_ <= kMaxWords;
  }

  static std::uint64_t get(const std::uint64_t* key, const Field& f) {
    return (key[f.word] >> f.shift) & f.mask;
  }
  static void set(std::uint64_t* key, const Field& f, std::uint64_t v) {
    key[f.word] = (key[f.word] & ~(f.mask << f.shift)) | (v << f.shift);
  }

  void pack(const TeamState& s, const std::vector<ltl::Dfa::State>& q, std::uint64_t* key) const {
    std::fill(key, key + words_, 0);
    const std::size_t R = p_.workspace.regionCount();
    for (std::size_t i = 0; i < task_.active.size(); ++i) {
      const RobotId r = task_.active[i];
      set(key, robotField_[i], s.robotAt[r.index()].value);
      const ObjectId c = s.carrying[r.index()];
      set(key, carryField_[i], c.valid() ? c.value + 1 : 0);
    }
    for (std::size_t k = 0; k < movable_.size(); ++k) {
      const RegionId at = s.objectAt[movable_[k]];
      set(key, placeField_[k], at.valid() ? at.value : R);
    }
    for (std::size_t t = 0; t < q.size(); ++t) set(key, dfaField_[t], q[t]);
  }

  void unpack(const std::uint64_t* key, TeamState& s, std::vector<ltl::Dfa::State>& q) const {
    const std::size_t R = p_.workspace.regionCount();
    for (std::size_t i = 0; i < task_.active.size(); ++i) {
      const RobotId r = task_.active[i];
      s.robotAt[r.index()] = RegionId(static_cast<RegionId::Rep>(get(key, robotField_[i])));
      const auto c = get(key, carryField_[i]);
      s.carrying[r.index()] = c == 0 ? ObjectId() : ObjectId(static_cast<ObjectId::Rep>(c - 1));
    }
    for (std::size_t k = 0; k < movable_.size(); ++k) {
      const auto v = get(key, placeField_[k]);
      s.objectAt[movable_[k]] = v == R ? RegionId() : RegionId(static_cast<RegionId::Rep>(v));
    }
    for (std::size_t t = 0; t < q.size(); ++t)
      q[t] = static_cast<ltl::Dfa::State>(get(key, dfaField_[t]));
  }

  // --- heuristic -----------------------------------------------------------------------------

  double heuristic(const TeamState& s, const std::vector<ltl::Dfa::State>& q) {
    if (!opt_.useHeuristic) return 0.0;
    // Three admissible bounds: robots' own costs add up over robots, object-attributable costs
    // add up over objects, and any single spec needs its team bound.
    // objectNeed_ is all zeros between calls; only the objects some spec mentions are
    // touched, summed in index order and reset (teams carry many objects, specs mention few).
    double ownSum = 0.0, teamMax = 0.0;
    bool infinite = false;
    for (std::size_t t = 0; t < q.size() && !infinite; ++t) {
      const ltl::Dfa& d = dfa(tracked_[t].robot.index());
      if (d.accepting(q[t])) continue;
      const ltl::FormulaId f = d.formula(q[t]);
      const Bound b = lowerBound(p_, store_, f, tracked_[t].robot, s, task_.active, dist_);
      ownSum += b.own;
      teamMax = std::max(teamMax, b.team);
      if (std::isinf(teamMax) || std::isinf(ownSum)) {
        infinite = true;
        break;
      }
      for (ObjectId o : objectsOf(t, q[t])) {
        const double need =
            objectLowerBound(p_, store_, f, tracked_[t].robot, s, task_.active, dist_, o);
        if (!objectTouched_[o.index()]) {
          objectTouched_[o.index()] = 1;
          touched_.push_back(o.index());
        }
        objectNeed_[o.index()] = std::max(objectNeed_[o.index()], need);
      }
    }
    std::sort(touched_.begin(), touched_.end());
    double objectSum = 0.0;
    for (std::size_t o : touched_) {
      objectSum += objectNeed_[o];
      objectNeed_[o] = 0.0;
      objectTouched_[o] = 0;
    }
    touched_.clear();
    if (infinite) return kInf;
    return std::max({ownSum, teamMax, objectSum});
  }

  // Objects mentioned by a tracked robot's automaton state, cached per state.
  const std::vector<ObjectId>& objectsOf(std::size_t t, ltl::Dfa::State q) {
    auto& cache = objectsOf_[t];
    if (cache.size() <= q) cache.resize(q + 1);
    auto& entry = cache[q];
    if (!entry.first) {
      entry.first = true;
      const ltl::Dfa& d = dfa(tracked_[t].robot.index());
      for (ltl::AtomId a : store_.atomsOf(d.formula(q))) {
        const ltl::Atom& atom = store_.atomInfo(a);
        if (atom.kind != ltl::AtomKind::At &&
            std::find(entry.second.begin(), entry.second.end(), atom.object) == entry.second.end())
          entry.second.push_back(atom.object);
      }
    }
    return entry.second;
  }

  // --- successors ----------------------------------------------------------------------------

  // Advances tracked robot t on the current state; false when its automaton died.
  bool advance(std::size_t t, const TeamState& s, std::vector<ltl::Dfa::State>& q) {
    ltl::Dfa& d = dfa(tracked_[t].robot.index());
    const ltl::Dfa::State next = d.step(q[t], letterOf(store_, d, tracked_[t].robot, s));
    if (next >= dfaLimit_[t]) {
      overflow_ = true;
      return false;
    }
    q[t] = next;
    return !d.dead(next);
  }

  // Writes the automaton states of the robots whose specs mention object o into a key.
  void setDfaFields(std::uint64_t* key, std::size_t o) const {
    for (std::size_t t = 0; t < tracked_.size(); ++t)
      if (tracked_[t].objectUse[o]) set(key, dfaField_[t], q_[t]);
  }

  // Looks up the successors a batch of expansions buffered (their hash slots were prefetched
  // as they were generated: the lookups are memory-bound, and issuing them together overlaps
  // the misses), stores the new and improved ones and opens them.
  void flush() {
    if (table_.readsEntries())
      for (std::size_t k = 0; k < pendingCount_; ++k) table_.prefetchEntry(pending_[k].hash);
    for (std::size_t k = 0; k < pendingCount_; ++k) {
      const Pending& e = pending_[k];
      const std::uint64_t* key = pendingKeys_.data() + k * words_;
      const StateTable::Found found = table_.find(key, e.hash);
      if (!found.inserted && table_.noBetter(found, e.g)) continue;
      table_.setPath(found, e.g, e.parent);
      const std::uint32_t idx = found.idx;
      if (!opt_.useHeuristic) {
        open_.push(e.g, idx);
        continue;
      }
      if (found.inserted) {  // new states start with h = 0
        unpack(key, next_, nextQ_);
        table_.setH(idx, heuristic(next_, nextQ_));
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
    unpack(base_, cur_, q_);
    curValid_ = true;
  }

  // Steps the mover's automaton for a move here -> to; false when it died.
  bool moveAutomaton(const Mover& m, RegionId here, RegionId to, std::uint64_t* key) {
    ensureUnpacked();
    const auto ts = static_cast<std::size_t>(m.tracked);
    cur_.robotAt[m.robot] = to;
    const ltl::Dfa::State saved = q_[ts];
    const bool alive = advance(ts, cur_, q_);
    set(key, dfaField_[ts], q_[ts]);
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
    const std::size_t W = kWords != 0 ? kWords : words_;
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
    for (const Mover& m : movers_) {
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
        if (atRegion && (atRegion[here.index()] | atRegion[nb.index()]) &&
            !moveAutomaton(m, here, nb, key))
          continue;
        if (nb.value == back && std::equal(key, key + W, parentKey)) {
          ++generated;
          continue;
        }
        commit(move);
      }
      const std::uint64_t carried = get(base, carry);
      if (carried == 0) {
        for (std::size_t k = 0; k < movable_.size(); ++k) {
          if (get(base, placeField_[k]) != hereValue) continue;
          const std::size_t o = movable_[k];
          std::uint64_t* key = begin();
          set(key, carry, o + 1);
          set(key, placeField_[k], none);
          if (objectTracked_[o] && !objectAutomata(m, o, true, here, key)) continue;
          commit(m.pick);
        }
      } else {
        const std::size_t o = carried - 1;
        assert(slot_[o] >= 0 && "a carried object is movable");
        std::uint64_t* key = begin();
        set(key, carry, 0);
        set(key, placeField_[static_cast<std::size_t>(slot_[o])], hereValue);
        if (objectTracked_[o] && !objectAutomata(m, o, false, here, key)) continue;
        commit(m.drop);
      }
    }
    pendingCount_ = static_cast<std::size_t>(pend - pending_.data());
    stats_.generated += generated;
  }

  // Advances every tracked robot whose spec mentions object o; keeps a copy to restore.
  bool advanceObject(std::size_t o) {
    savedQ_ = q_;
    for (std::size_t t = 0; t < tracked_.size(); ++t) {
      if (!tracked_[t].objectUse[o]) continue;
      if (!advance(t, cur_, q_)) return false;
    }
    return true;
  }
  void restore() { q_ = savedQ_; }

  bool goal(const std::uint64_t* key) const {
    for (std::size_t t = 0; t < tracked_.size(); ++t)
      if (!trackedDfa_[t]->accepting(static_cast<ltl::Dfa::State>(get(key, dfaField_[t]))))
        return false;
    return true;
  }

  // The run to `idx`: each step is the one robot whose fields differ between a state's key and
  // its parent's (a changed region is a move; a changed carried object, a pick or a drop).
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
      Event e;
      for (std::size_t a = 0; a < task_.active.size() && !e.robot.valid(); ++a) {
        const auto r0 = get(before, robotField_[a]), r1 = get(after, robotField_[a]);
        const auto c0 = get(before, carryField_[a]), c1 = get(after, carryField_[a]);
        if (r0 == r1 && c0 == c1) continue;
        e.robot = task_.active[a];
        e.from = s.robotAt[e.robot.index()];
        if (r0 != r1) {
          e.kind = ActionKind::Move;
          e.to = RegionId(static_cast<RegionId::Rep>(r1));
        } else {
          e.kind = c1 != 0 ? ActionKind::Pick : ActionKind::Drop;
          e.to = e.from;
          e.object = ObjectId(static_cast<ObjectId::Rep>((c1 != 0 ? c1 : c0) - 1));
        }
      }
      assert(e.robot.valid() && "every step changes one robot");
      [[maybe_unused]] auto err = applyEvent(p_, s, e);
      assert(!err && "reconstructed runs are legal");
      events.push_back(e);
    }
    return events;
  }

  SearchResult search() {
    SearchResult res;
    if (!layout()) {
      res.status = SearchStatus::Unsupported;
      res.reason = "the joint state of " + std::to_string(task_.active.size()) + " robots and " +
                   std::to_string(movable_.size()) + " movable objects on " +
                   std::to_string(p_.workspace.regionCount()) + " regions needs " +
                   std::to_string(totalBits_) + " bits in " + std::to_string(words_) +
                   " words of 64 (a field does not straddle two words), more than the " +
                   std::to_string(kMaxWords) + " words the exact planner packs a state into";
      return res;
    }
    res.stats.keyBits = totalBits_;
    if (!task_.avoid.empty()) {
      avoidOf_.assign(task_.active.size(),
                      std::vector<std::uint8_t>(p_.workspace.regionCount(), 0));
      for (const auto& [robot, region] : task_.avoid)
        for (std::size_t a = 0; a < task_.active.size(); ++a)
          if (task_.active[a] == robot) avoidOf_[a][region.index()] = 1;
    }
    trackedSlot_.assign(p_.robots.size(), -1);
    for (std::size_t t = 0; t < task_.tracked.size(); ++t) {
      const RobotId r = task_.tracked[t];
      trackedSlot_[r.index()] = static_cast<int>(t);
      TrackedInfo info;
      info.robot = r;
      info.atRegion.assign(p_.workspace.regionCount(), 0);
      info.objectUse.assign(p_.objects.size(), 0);
      for (ltl::AtomId a : dfa(r.index()).atoms()) {
        const ltl::Atom& atom = store_.atomInfo(a);
        if (atom.kind == ltl::AtomKind::At)
          info.atRegion[atom.region.index()] = 1;
        else
          info.objectUse[atom.object.index()] = 1;
      }
      tracked_.push_back(std::move(info));
      trackedDfa_.push_back(&dfa(r.index()));
    }
    objectTracked_.assign(p_.objects.size(), 0);
    for (const TrackedInfo& info : tracked_)
      for (std::size_t o = 0; o < p_.objects.size(); ++o)
        if (info.objectUse[o]) objectTracked_[o] = 1;
    std::size_t maxDegree = 0;
    for (std::size_t r = 0; r < p_.workspace.regionCount(); ++r)
      maxDegree = std::max(maxDegree, p_.workspace.neighbours(RegionId::fromIndex(r)).size());
    for (std::size_t a = 0; a < task_.active.size(); ++a) {
      Mover m;
      m.robot = task_.active[a].index();
      m.pos = robotField_[a];
      m.carry = carryField_[a];
      m.tracked = trackedSlot_[m.robot];
      if (m.tracked >= 0) {
        const auto& at = tracked_[static_cast<std::size_t>(m.tracked)].atRegion;
        if (std::find(at.begin(), at.end(), 1) != at.end()) m.atRegion = at.data();
      }
      if (!avoidOf_.empty()) m.avoid = avoidOf_[a].data();
      const Costs& w = p_.robot(task_.active[a]).costs;
      m.move = w.move;
      m.pick = w.pick;
      m.drop = w.drop;
      movers_.push_back(m);
    }
    const std::size_t perExpansion = task_.active.size() * (maxDegree + movable_.size() + 1);
    pending_.assign(kBatch * perExpansion, Pending{});
    pendingKeys_.assign(kBatch * perExpansion * words_, 0);
    bool integral = true;
    for (RobotId r : task_.active) {
      const Costs& c = p_.robot(r).costs;
      for (double w : {c.move, c.pick, c.drop})
        if (w != std::floor(w) || w > 1e6) integral = false;
    }
    open_ = OpenList(integral);
    objectNeed_.assign(p_.objects.size(), 0.0);
    objectTouched_.assign(p_.objects.size(), 0);
    objectsOf_.assign(task_.tracked.size(), {});
    // The table may pass the limit by one batch before the search checks.
    maxStates_ =
        std::min<std::size_t>(opt_.maxStates, StateTable::kNoParent - 2 - pending_.size() - 1);
    table_ = StateTable(words_, totalBits_, maxStates_ + pending_.size() + 1, opt_.useHeuristic);
    scratch_.assign(words_, 0);
    cur_ = task_.start;
    q_ = task_.dfaStart;
    next_ = cur_;
    nextQ_ = q_;

    for (std::size_t t = 0; t < q_.size(); ++t) {
      if (q_[t] >= dfaLimit_[t]) overflow_ = true;
    }
    pack(cur_, q_, scratch_.data());
    auto [root, inserted] = table_.insert(scratch_.data());
    (void)inserted;
    table_.setPath(root, 0.0, StateTable::kNoParent);
    if (opt_.useHeuristic) table_.setH(root, heuristic(cur_, q_));
    const double h0 = table_.h(root);
    if (!std::isinf(h0)) open_.push(h0, root);

    // States are expanded in small batches so that the table lookups of a whole batch overlap
    // in memory. Expanding a state slightly out of order is safe (a state whose cost improves
    // later is reopened); a goal is accepted only when it is the first of its batch, i.e. the
    // minimum of the open list, which keeps the result optimal.
    std::uint32_t batch[kBatch];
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
        if (words_ == 1)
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
    }
    if (open_.empty() && res.status != SearchStatus::Found &&
        res.status != SearchStatus::LimitReached) {
      res.status = SearchStatus::Exhausted;
      res.reason = "all " + std::to_string(table_.size()) + " reachable joint states were explored";
    }
    stats_.stored = table_.size();
    stats_.bytes = table_.bytes() + open_.bytes();
    res.stats = SearchStats{stats_.expanded, stats_.generated, stats_.stored,
                            stats_.bytes,    totalBits_,       0.0};
    return res;
  }

  static constexpr std::size_t kMaxWords = 8;
  static constexpr std::size_t kBatch = 8;

  ltl::Dfa& dfa(std::size_t robot) const {
    assert(dfaOf_[robot] && "tracked robots have an automaton");
    return *dfaOf_[robot];
  }

  const Problem& p_;
  ltl::FormulaStore& store_;
  std::vector<ltl::Dfa*> dfaOf_;  // per robot of the problem; null for untracked robots
  const SearchTask& task_;
  SearchOptions opt_;
  std::optional<DistanceCache> ownDist_;  // when the task brings no distance tables
  DistanceCache& dist_;
  std::vector<std::size_t> movable_;  // objects that may be picked, in index order
  std::vector<int> slot_;             // per object: its index in movable_, or -1

  std::vector<Field> robotField_, carryField_, placeField_, dfaField_;
  std::vector<std::size_t> dfaLimit_;
  std::size_t totalBits_ = 0;
  std::size_t words_ = 1;
  std::vector<TrackedInfo> tracked_;
  std::vector<ltl::Dfa*> trackedDfa_;        // per tracked robot
  std::vector<Mover> movers_;                // per active robot
  std::vector<std::uint8_t> objectTracked_;  // per object: some tracked spec mentions it
  std::vector<int> trackedSlot_;
  std::vector<std::vector<std::uint8_t>> avoidOf_;  // per active robot, per region: avoid it
  bool overflow_ = false;
  std::size_t maxStates_ = 0;  // opt_.maxStates, within what 32-bit indices allow

  StateTable table_{1};
  OpenList open_{true};
  std::vector<std::uint64_t> scratch_;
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
  TeamState next_;
  std::vector<ltl::Dfa::State> nextQ_;
  std::vector<double> objectNeed_;           // per object, see heuristic()
  std::vector<std::uint8_t> objectTouched_;  // per object: in touched_
  std::vector<std::size_t> touched_;
  std::vector<std::vector<std::pair<bool, std::vector<ObjectId>>>> objectsOf_;
  SearchStats stats_;
};

// --- lower bounds --------------------------------------------------------------------------

struct BoundContext {
  const Problem& p;
  const ltl::FormulaStore& store;
  RobotId robot;
  const TeamState& s;
  const std::vector<RobotId>& active;
  DistanceCache& dist;
  std::string* why;
  bool robotActive = false;

  double d(RegionId a, RegionId b) {
    const std::uint32_t v = dist.distance(a, b);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  }
  void explain(const std::string& text) {
    if (why && why->empty()) *why = text;
  }
  const std::string& rname(RobotId r) const { return p.robot(r).name; }
  std::string region(RegionId r) const { return p.workspace.regionName(r); }

  Bound atom(const ltl::Atom& a, bool positive) {
    const std::size_t ri = robot.index();
    const Costs& w = p.robot(robot).costs;
    const RegionId here = s.robotAt[ri];
    switch (a.kind) {
      case ltl::AtomKind::At: {
        if (positive) {
          if (here == a.region) return {0, 0};
          const double c = robotActive ? d(here, a.region) * w.move : kInf;
          if (std::isinf(c))
            explain(rname(robot) + " cannot reach region " + region(a.region) + " from " +
                    region(here));
          return {c, c};
        }
        if (here != a.region) return {0, 0};
        const double c = robotActive && !p.workspace.neighbours(here).empty() ? w.move : kInf;
        if (std::isinf(c)) explain(rname(robot) + " cannot leave region " + region(here));
        return {c, c};
      }
      case ltl::AtomKind::Carry: {
        const ObjectId held = s.carrying[ri];
        const std::string& on = p.object(a.object).name;
        if (positive) {
          if (held == a.object) return {0, 0};
          if (!robotActive) {
            explain(rname(robot) + " must carry " + on + " but may not act");
            return {kInf, kInf};
          }
          // The robot picks the object itself (after putting down what it holds). On the
          // floor, the object and the robot must also meet: the robot walks to it, or other
          // robots bring it part of the way (a first one walks to it, picks and drops it, and
          // the distance left is covered at no less than the cheapest move of anyone). Only
          // the pick and the drop are the robot's own for certain while others could help.
          const RegionId at = s.objectAt[a.object.index()];
          const double fixed = w.pick + (held.valid() ? w.drop : 0.0);
          double own = fixed, team = fixed;
          if (at.valid()) {
            const double walk = d(here, at) * w.move;
            double firstCarrier = kInf, cheapestMove = w.move;
            for (RobotId j : active) {
              if (j == robot) continue;
              const Costs& wj = p.robot(j).costs;
              firstCarrier =
                  std::min(firstCarrier, d(s.robotAt[j.index()], at) * wj.move + wj.pick + wj.drop);
              cheapestMove = std::min(cheapestMove, wj.move);
            }
            const double helped = firstCarrier + d(here, at) * cheapestMove;
            team += std::min(walk, helped);
            if (std::isinf(helped)) own += walk;
          }
          if (std::isinf(team))
            explain(rname(robot) + " cannot reach object " + on + " from " + region(here));
          return {team, own};
        }
        if (held != a.object) return {0, 0};
        const double c = robotActive ? w.drop : kInf;
        return {c, c};
      }
      case ltl::AtomKind::In: {
        const RegionId at = s.objectAt[a.object.index()];
        const std::string& on = p.object(a.object).name;
        double best = kInf;
        if (positive) {
          if (at == a.region) return {0, 0};
          // On the floor: a first robot walks to the object and picks it; the object then
          // travels to the region, perhaps handed from robot to robot, so its moves cost at
          // least the cheapest move each, and a last robot drops it.
          double firstPick = kInf, cheapestMove = kInf, cheapestDrop = kInf;
          for (RobotId j : active) {
            const Costs& wj = p.robot(j).costs;
            const RegionId rj = s.robotAt[j.index()];
            double c;
            if (at.valid()) {
              firstPick = std::min(firstPick, d(rj, at) * wj.move + wj.pick);
              cheapestMove = std::min(cheapestMove, wj.move);
              cheapestDrop = std::min(cheapestDrop, wj.drop);
              continue;
            }
            if (s.carrying[j.index()] == a.object) {
              c = d(rj, a.region) * wj.move + wj.drop;
            } else {
              // Carried by someone else: that robot drops it first, then someone brings it.
              c = wj.pick + wj.drop;
            }
            best = std::min(best, c);
          }
          if (at.valid()) best = firstPick + d(at, a.region) * cheapestMove + cheapestDrop;
          if (std::isinf(best))
            explain("no robot can bring " + on + " to region " + region(a.region));
          return {best, 0};
        }
        if (at != a.region) return {0, 0};
        for (RobotId j : active) {
          const Costs& wj = p.robot(j).costs;
          best = std::min(best, d(s.robotAt[j.index()], at) * wj.move + wj.pick);
        }
        if (std::isinf(best))
          explain("no robot can take " + on + " out of region " + region(a.region));
        return {best, 0};
      }
    }
    return {0, 0};
  }

  // Cost attributable to object `o` that making atom `a` (or its negation) true requires.
  double objectAtom(const ltl::Atom& a, bool positive, ObjectId o) {
    if (a.kind == ltl::AtomKind::At || a.object != o) return 0.0;
    const RegionId at = s.objectAt[o.index()];
    const ObjectId held = s.carrying[robot.index()];
    double pick = kInf, drop = kInf, move = kInf;
    for (RobotId j : active) {
      const Costs& w = p.robot(j).costs;
      pick = std::min(pick, w.pick);
      drop = std::min(drop, w.drop);
      move = std::min(move, w.move);
    }
    if (a.kind == ltl::AtomKind::Carry) {
      if (positive) return held == o ? 0.0 : (robotActive ? p.robot(robot).costs.pick : kInf);
      return held == o ? p.robot(robot).costs.drop : 0.0;
    }
    if (!positive) return at == a.region ? pick : 0.0;
    if (at == a.region) return 0.0;
    if (at.valid()) return pick + drop + d(at, a.region) * move;
    const RobotId h = s.holder(o);
    if (std::find(active.begin(), active.end(), h) == active.end()) return kInf;
    // The holder carries it all the way, or hands it on (a pick and a drop more) to robots
    // that move it no cheaper than the cheapest move.
    const Costs& wh = p.robot(h).costs;
    const double far = d(s.robotAt[h.index()], a.region);
    return wh.drop + std::min(far * wh.move, pick + drop + far * move);
  }

  double objectEval(ltl::FormulaId f, ObjectId o) {
    using ltl::Op;
    switch (store.op(f)) {
      case Op::True:
        return 0.0;
      case Op::False:
        return kInf;
      case Op::Atom:
        return objectAtom(store.atomInfo(store.atomOf(f)), true, o);
      case Op::NotAtom:
        return objectAtom(store.atomInfo(store.atomOf(f)), false, o);
      case Op::And: {
        double b = 0.0;
        for (ltl::FormulaId k : store.kids(f)) b = std::max(b, objectEval(k, o));
        return b;
      }
      case Op::Or: {
        double b = kInf;
        for (ltl::FormulaId k : store.kids(f)) b = std::min(b, objectEval(k, o));
        return b;
      }
      case Op::Finally:
        return objectEval(store.kids(f)[0], o);
      case Op::Until:
        return objectEval(store.kids(f)[1], o);
    }
    return 0.0;
  }

  Bound eval(ltl::FormulaId f) {
    using ltl::Op;
    switch (store.op(f)) {
      case Op::True:
        return {0, 0};
      case Op::False:
        return {kInf, kInf};
      case Op::Atom:
        return atom(store.atomInfo(store.atomOf(f)), true);
      case Op::NotAtom:
        return atom(store.atomInfo(store.atomOf(f)), false);
      case Op::And: {
        Bound b{0, 0};
        for (ltl::FormulaId k : store.kids(f)) {
          const Bound c = eval(k);
          b.team = std::max(b.team, c.team);
          b.own = std::max(b.own, c.own);
        }
        return b;
      }
      case Op::Or: {
        Bound b{kInf, kInf};
        // Explanations from one branch are only meaningful when every branch fails.
        for (ltl::FormulaId k : store.kids(f)) {
          const Bound c = eval(k);
          b.team = std::min(b.team, c.team);
          b.own = std::min(b.own, c.own);
        }
        return b;
      }
      case Op::Finally:
        return withChain(store.kids(f)[0]);
      case Op::Until:
        return withChain(store.kids(f)[1]);
    }
    return {0, 0};
  }

  // `F (a & F g)`: once the anchor atom `a` first becomes true the robot stands in a known
  // region L, and g must hold from then on, so the costs before and after add up:
  // bound(a) + bound(g from L). Used when g only mentions the robot's own `at` atoms and L is
  // certain: `at(L)`, or `in(o, L)` / `carry(o)` when this robot is the only one acting (it
  // must make the drop or the pick itself).
  Bound withChain(ltl::FormulaId f) {
    Bound b = eval(f);
    if (store.op(f) != ltl::Op::And || !robotActive) return b;
    const bool alone = active.size() == 1;
    const auto kids = store.kids(f);
    for (ltl::FormulaId a : kids) {
      if (store.op(a) != ltl::Op::Atom) continue;
      const ltl::Atom& atom = store.atomInfo(store.atomOf(a));
      if (holds(atom, robot, s)) continue;
      RegionId at;
      if (atom.kind == ltl::AtomKind::At)
        at = atom.region;
      else if (alone && atom.kind == ltl::AtomKind::In)
        at = atom.region;
      else if (alone && atom.kind == ltl::AtomKind::Carry)
        at = s.objectAt[atom.object.index()];
      if (!at.valid()) continue;
      double after = 0.0;
      for (ltl::FormulaId g : kids)
        if (g != a && store.op(g) == ltl::Op::Finally && onlyOwnAt(g))
          after = std::max(after, fromRegion(g, at));
      if (after == 0.0) continue;
      const Bound first = eval(a);
      b.team = std::max(b.team, first.team + after);
      b.own = std::max(b.own, first.own + after);
    }
    return b;
  }

  bool onlyOwnAt(ltl::FormulaId f) const {
    const ltl::Op op = store.op(f);
    if (op == ltl::Op::Atom || op == ltl::Op::NotAtom)
      return store.atomInfo(store.atomOf(f)).kind == ltl::AtomKind::At;
    for (ltl::FormulaId k : store.kids(f))
      if (!onlyOwnAt(k)) return false;
    return true;
  }

  // The robot's own cost of an `at`-only formula if it stood in region `from`.
  double fromRegion(ltl::FormulaId f, RegionId from) {
    using ltl::Op;
    const double move = p.robot(robot).costs.move;
    switch (store.op(f)) {
      case Op::True:
        return 0.0;
      case Op::False:
        return kInf;
      case Op::Atom: {
        const RegionId r = store.atomInfo(store.atomOf(f)).region;
        return from == r ? 0.0 : d(from, r) * move;
      }
      case Op::NotAtom:
        return from == store.atomInfo(store.atomOf(f)).region ? move : 0.0;
      case Op::And: {
        double v = 0.0;
        for (ltl::FormulaId k : store.kids(f)) v = std::max(v, fromRegion(k, from));
        return v;
      }
      case Op::Or: {
        double v = kInf;
        for (ltl::FormulaId k : store.kids(f)) v = std::min(v, fromRegion(k, from));
        return v;
      }
      case Op::Finally:
        return fromRegion(store.kids(f)[0], from);
      case Op::Until:
        return fromRegion(store.kids(f)[1], from);
    }
    return 0.0;
  }
};

}  // namespace

Bound lowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                 RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                 DistanceCache& distances, std::string* why) {
  BoundContext ctx{problem, store, robot, state, active, distances, why};
  ctx.robotActive = std::find(active.begin(), active.end(), robot) != active.end();
  Bound b = ctx.eval(f);
  if (why && !std::isinf(b.team) && !std::isinf(b.own)) why->clear();
  return b;
}

double objectLowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                        RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                        DistanceCache& distances, ObjectId object) {
  BoundContext ctx{problem, store, robot, state, active, distances, nullptr};
  ctx.robotActive = std::find(active.begin(), active.end(), robot) != active.end();
  return ctx.objectEval(f, object);
}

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

#include "tests/support/reference_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "core/ltl/syntax.hpp"

namespace lockstep::testing {
namespace {

using core::ltl::SyntaxOp;

// Formulas of the reference, kept apart from core/ltl: a small hash-consed tree whose And/Or
// operands are flattened, sorted and unique, so that progression reaches finitely many forms.
class Formulas {
 public:
  enum class Op : std::uint8_t { True, False, Atom, Not, And, Or, Until, Finally };
  static constexpr int kTrue = 0;
  static constexpr int kFalse = 1;

  Formulas() {
    make(Op::True, -1, {});
    make(Op::False, -1, {});
  }

  int atom(int a) { return make(Op::Atom, a, {}); }
  int negate(int x) {
    if (x == kTrue) return kFalse;
    if (x == kFalse) return kTrue;
    if (op(x) == Op::Not) return kids(x)[0];
    return make(Op::Not, -1, {x});
  }
  // Conjunction (isAnd) or disjunction of `xs`.
  int junction(bool isAnd, const std::vector<int>& xs) {
    const Op self = isAnd ? Op::And : Op::Or;
    const int unit = isAnd ? kTrue : kFalse, zero = isAnd ? kFalse : kTrue;
    std::vector<int> flat;
    for (int x : xs) {
      if (x == zero) return zero;
      if (x == unit) continue;
      if (op(x) == self)
        flat.insert(flat.end(), kids(x).begin(), kids(x).end());
      else
        flat.push_back(x);
    }
    std::sort(flat.begin(), flat.end());
    flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
    if (flat.empty()) return unit;
    if (flat.size() == 1) return flat[0];
    return make(self, -1, std::move(flat));
  }
  int until(int a, int b) {
    if (b == kTrue || b == kFalse) return b;
    if (a == kFalse) return b;
    return make(Op::Until, -1, {a, b});
  }
  int eventually(int a) {
    if (a == kTrue || a == kFalse) return a;
    return make(Op::Finally, -1, {a});
  }

  // f after reading one letter (bit k: atom k holds): the word a.w satisfies f iff w satisfies
  // progress(f, a).
  int progress(int f, std::uint64_t letter) {
    const auto key = std::make_pair(f, letter);
    if (auto it = progressed_.find(key); it != progressed_.end()) return it->second;
    int out = f;
    const std::vector<int> k = kids(f);
    switch (op(f)) {
      case Op::True:
      case Op::False:
        break;
      case Op::Atom:
        out = (letter >> node(f).atom) & 1u ? kTrue : kFalse;
        break;
      case Op::Not:
        out = negate(progress(k[0], letter));
        break;
      case Op::And:
      case Op::Or: {
        std::vector<int> next;
        for (int x : k) next.push_back(progress(x, letter));
        out = junction(op(f) == Op::And, next);
        break;
      }
      case Op::Until:  // a U b == b | (a & X(a U b))
        out =
            junction(false, {progress(k[1], letter), junction(true, {progress(k[0], letter), f})});
        break;
      case Op::Finally:  // F a == a | X F a
        out = junction(false, {progress(k[0], letter), f});
        break;
    }
    progressed_.emplace(key, out);
    return out;
  }

  // Does f hold on `letter` repeated forever?
  bool holdsForever(int f, std::uint64_t letter) const {
    const std::vector<int>& k = kids(f);
    switch (op(f)) {
      case Op::True:
        return true;
      case Op::False:
        return false;
      case Op::Atom:
        return (letter >> node(f).atom) & 1u;
      case Op::Not:
        return !holdsForever(k[0], letter);
      case Op::And:
        for (int x : k)
          if (!holdsForever(x, letter)) return false;
        return true;
      case Op::Or:
        for (int x : k)
          if (holdsForever(x, letter)) return true;
        return false;
      case Op::Until:  // on a constant word, a U b holds iff b does
        return holdsForever(k[1], letter);
      case Op::Finally:
        return holdsForever(k[0], letter);
    }
    return false;
  }

 private:
  struct Node {
    Op op;
    int atom;
    std::vector<int> kids;
  };
  int make(Op o, int a, std::vector<int> k) {
    auto key = std::make_tuple(o, a, k);
    if (auto it = ids_.find(key); it != ids_.end()) return it->second;
    nodes_.push_back({o, a, std::move(k)});
    const int id = static_cast<int>(nodes_.size() - 1);
    ids_.emplace(std::move(key), id);
    return id;
  }
  const Node& node(int f) const { return nodes_[static_cast<std::size_t>(f)]; }
  Op op(int f) const { return node(f).op; }
  const std::vector<int>& kids(int f) const { return node(f).kids; }

  std::vector<Node> nodes_;
  std::map<std::tuple<Op, int, std::vector<int>>, int> ids_;
  struct PairHash {
    std::size_t operator()(const std::pair<int, std::uint64_t>& k) const {
      return std::hash<std::uint64_t>()(k.second * 0x9e3779b97f4a7c15ull ^
                                        static_cast<std::uint64_t>(k.first));
    }
  };
  std::unordered_map<std::pair<int, std::uint64_t>, int, PairHash> progressed_;
};

// An atom of one robot's spec, resolved to indices; -1 for a name the problem does not have.
struct Atom {
  SyntaxOp op;
  int region = -1;
  int object = -1;
};

struct RobotSpec {
  std::vector<Atom> atoms;
  int formula = Formulas::kTrue;
};

// Translates a parsed spec into `fs`, collecting its atoms. Returns false for operators that
// co-safe specs cannot contain.
bool translate(const core::Problem& p, const core::ltl::SyntaxTree& t, int node, Formulas& fs,
               RobotSpec& spec, int& out) {
  const core::ltl::SyntaxNode& n = t.node(node);
  int l = -1, r = -1;
  if (n.left >= 0 && !translate(p, t, n.left, fs, spec, l)) return false;
  if (n.right >= 0 && !translate(p, t, n.right, fs, spec, r)) return false;
  auto region = [&](const std::string& name) {
    auto id = p.workspace.findRegion(name);
    return id ? static_cast<int>(id->index()) : -1;
  };
  auto object = [&](const std::string& name) {
    auto id = p.findObject(name);
    return id ? static_cast<int>(id->index()) : -1;
  };
  switch (n.op) {
    case SyntaxOp::True:
      out = Formulas::kTrue;
      return true;
    case SyntaxOp::False:
      out = Formulas::kFalse;
      return true;
    case SyntaxOp::At:
    case SyntaxOp::In:
    case SyntaxOp::Carry: {
      Atom a{n.op};
      if (n.op == SyntaxOp::At) a.region = region(n.name1);
      if (n.op != SyntaxOp::At) a.object = object(n.name1);
      if (n.op == SyntaxOp::In) a.region = region(n.name2);
      spec.atoms.push_back(a);
      if (spec.atoms.size() > 64) return false;
      out = fs.atom(static_cast<int>(spec.atoms.size() - 1));
      return true;
    }
    case SyntaxOp::Not:
      out = fs.negate(l);
      return true;
    case SyntaxOp::And:
    case SyntaxOp::Or:
      out = fs.junction(n.op == SyntaxOp::And, {l, r});
      return true;
    case SyntaxOp::Implies:
      out = fs.junction(false, {fs.negate(l), r});
      return true;
    case SyntaxOp::Until:
      out = fs.until(l, r);
      return true;
    case SyntaxOp::Finally:
      out = fs.eventually(l);
      return true;
    default:
      return false;
  }
}

// A team state: [robot regions | robot loads | object places | spec formulas], -1 for none.
using Key = std::vector<int>;

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

class Reference {
 public:
  Reference(const core::Problem& p, const ReferenceOptions& o) : p_(p), o_(o) {
    n_ = p.robots.size();
    m_ = p.objects.size();
    for (std::size_t r = 0; r < p.workspace.regionCount(); ++r) {
      const core::Cell c = p.workspace.cellOf(core::RegionId::fromIndex(r));
      std::vector<int> next;
      for (auto [dr, dc] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}})
        if (auto q = p.workspace.regionAt({c.row + dr, c.col + dc}))
          next.push_back(static_cast<int>(q->index()));
      adjacent_.push_back(next);
    }
  }

  ReferenceResult run() {
    ReferenceResult res;
    if (!p_.disturbances.empty()) return unsupported(res);
    Key start;
    for (const auto& r : p_.robots) {
      if (!r.initiallyPresent) return unsupported(res);
      start.push_back(static_cast<int>(r.start.index()));
    }
    start.insert(start.end(), n_, -1);
    for (const auto& o : p_.objects) start.push_back(static_cast<int>(o.start.index()));
    for (const auto& r : p_.robots) {
      const auto tree = core::ltl::parseLtl(r.specText);
      RobotSpec spec;
      if (!tree.ok() || !translate(p_, tree, tree.root, fs_, spec, spec.formula))
        return unsupported(res);
      start.push_back(spec.formula);
      specs_.push_back(std::move(spec));
    }
    return search(std::move(start), res);
  }

 private:
  // The event that led to a state: a move from `region` to `other`, or a pick or drop of
  // object `other` in `region`.
  struct Step {
    enum Kind : std::uint8_t { Move, Pick, Drop };
    int robot = 0;
    Kind kind = Move;
    int region = 0, other = 0;
  };
  struct Record {
    const Key* key;  // owned by index_ (node-based: stable)
    double g;
    int parent;
    Step step;
  };

  ReferenceResult& unsupported(ReferenceResult& res) {
    res.status = ReferenceStatus::Unsupported;
    return res;
  }

  std::uint64_t letter(const Key& s, std::size_t robot) const {
    std::uint64_t bits = 0;
    const auto& atoms = specs_[robot].atoms;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
      const Atom& a = atoms[k];
      bool holds = false;
      if (a.op == SyntaxOp::At) holds = a.region >= 0 && s[robot] == a.region;
      if (a.op == SyntaxOp::Carry) holds = a.object >= 0 && s[n_ + robot] == a.object;
      if (a.op == SyntaxOp::In)
        holds = a.object >= 0 && a.region >= 0 && s[2 * n_ + a.object] == a.region;
      if (holds) bits |= std::uint64_t{1} << k;
    }
    return bits;
  }

  std::string regionName(int r) const {
    return p_.workspace.regionName(core::RegionId::fromIndex(static_cast<std::size_t>(r)));
  }

  ReferenceResult& search(Key start, ReferenceResult& res) {
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    reach_ = [&](Key key, double g, int parent, Step step) {
      auto [it, fresh] = index_.try_emplace(std::move(key), static_cast<int>(records_.size()));
      Record rec{&it->first, g, parent, step};
      if (fresh)
        records_.push_back(rec);
      else if (g < records_[static_cast<std::size_t>(it->second)].g)
        records_[static_cast<std::size_t>(it->second)] = rec;
      else
        return;
      open.emplace(g, it->second);
    };
    reach_(std::move(start), 0.0, -1, {});
    std::vector<bool> closed;
    while (!open.empty()) {
      const auto [g, idx] = open.top();
      open.pop();
      if (closed.size() < records_.size()) closed.resize(records_.size(), false);
      if (closed[static_cast<std::size_t>(idx)]) continue;
      closed[static_cast<std::size_t>(idx)] = true;
      const Key& s = *records_[static_cast<std::size_t>(idx)].key;
      // Every robot reads this state's letter: its spec holds now, or its formula progresses.
      Key next = s;
      bool done = true, dead = false;
      for (std::size_t i = 0; i < n_; ++i) {
        const std::uint64_t a = letter(s, i);
        const int f = s[2 * n_ + m_ + i];
        done = done && fs_.holdsForever(f, a);
        next[2 * n_ + m_ + i] = fs_.progress(f, a);
        // `false` holds on no word: nothing reached from here can satisfy this robot.
        dead = dead || next[2 * n_ + m_ + i] == Formulas::kFalse;
      }
      if (done) return finish(idx, res);
      if (records_.size() > o_.maxStates ||
          ((++polls_ & 1023) == 0 && std::chrono::steady_clock::now() >= o_.deadline)) {
        res.status = ReferenceStatus::TooLarge;
        res.states = records_.size();
        return res;
      }
      if (dead) continue;
      for (std::size_t i = 0; i < n_; ++i) expand(next, g, idx, i);
    }
    res.status = ReferenceStatus::Infeasible;
    res.states = records_.size();
    return res;
  }

  void expand(const Key& next, double g, int idx, std::size_t i) {
    const core::Costs& c = p_.robots[i].costs;
    const int robot = static_cast<int>(i), at = next[i], held = next[n_ + i];
    for (int to : adjacent_[static_cast<std::size_t>(at)]) {
      Key k = next;
      k[i] = to;
      reach_(std::move(k), g + c.move, idx, {robot, Step::Move, at, to});
    }
    if (held >= 0) {
      Key k = next;
      k[n_ + i] = -1;
      k[2 * n_ + static_cast<std::size_t>(held)] = at;
      reach_(std::move(k), g + c.drop, idx, {robot, Step::Drop, at, held});
      return;
    }
    for (std::size_t o = 0; o < m_; ++o) {
      if (next[2 * n_ + o] != at) continue;
      Key k = next;
      k[n_ + i] = static_cast<int>(o);
      k[2 * n_ + o] = -1;
      reach_(std::move(k), g + c.pick, idx, {robot, Step::Pick, at, static_cast<int>(o)});
    }
  }

  NamedEvent named(const Step& s) const {
    NamedEvent e;
    e.robot = p_.robots[static_cast<std::size_t>(s.robot)].name;
    e.action = s.kind == Step::Move ? "move" : s.kind == Step::Pick ? "pick" : "drop";
    if (s.kind == Step::Move) {
      e.from = regionName(s.region);
      e.to = regionName(s.other);
    } else {
      e.object = p_.objects[static_cast<std::size_t>(s.other)].name;
      e.region = regionName(s.region);
    }
    return e;
  }

  ReferenceResult& finish(int idx, ReferenceResult& res) {
    res.cost = records_[static_cast<std::size_t>(idx)].g;
    res.states = records_.size();
    for (int k = idx; records_[static_cast<std::size_t>(k)].parent >= 0;
         k = records_[static_cast<std::size_t>(k)].parent)
      res.events.insert(res.events.begin(), named(records_[static_cast<std::size_t>(k)].step));
    const ReplayVerdict v = checkReplay(p_, res.events);
    res.status = ReferenceStatus::Optimal;
    if (!v.legal || !v.allSatisfied() || std::abs(v.cost - res.cost) > 1e-9) {
      res.status = ReferenceStatus::Inconsistent;
      res.detail =
          v.legal ? "the witness does not satisfy every spec or costs " + std::to_string(v.cost)
                  : v.error;
    }
    return res;
  }

  const core::Problem& p_;
  ReferenceOptions o_;
  std::size_t n_ = 0, m_ = 0;
  std::vector<std::vector<int>> adjacent_;
  Formulas fs_;
  std::vector<RobotSpec> specs_;
  std::vector<Record> records_;
  std::uint64_t polls_ = 0;  // expansions, to look at the clock every 1024 of them
  std::unordered_map<Key, int, KeyHash> index_;
  std::function<void(Key, double, int, Step)> reach_;
};

}  // namespace

ReferenceResult referenceOptimum(const core::Problem& problem, const ReferenceOptions& options) {
  return Reference(problem, options).run();
}

const char* statusName(ReferenceStatus s) {
  switch (s) {
    case ReferenceStatus::Optimal:
      return "optimal";
    case ReferenceStatus::Infeasible:
      return "infeasible";
    case ReferenceStatus::TooLarge:
      return "too large";
    case ReferenceStatus::Unsupported:
      return "unsupported";
    case ReferenceStatus::Inconsistent:
      return "inconsistent";
  }
  return "?";
}

}  // namespace lockstep::testing

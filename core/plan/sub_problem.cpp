#include "core/plan/sub_problem.hpp"

#include <algorithm>
#include <cassert>

namespace lockstep::core::plan {

Event SubProblem::widen(const Event& e) const {
  Event w = e;
  w.robot = robots[e.robot.index()];
  if (e.object.valid()) w.object = objects[e.object.index()];
  return w;
}

ltl::FormulaId copyFormula(const ltl::FormulaStore& from, ltl::FormulaId f, ltl::FormulaStore& to,
                           std::span<const ObjectId> object) {
  using ltl::Op;
  auto atom = [&] {
    ltl::Atom a = from.atomInfo(from.atomOf(f));
    if (a.object.valid()) {
      assert(a.object.index() < object.size() && object[a.object.index()].valid());
      a.object = object[a.object.index()];
    }
    return a;
  };
  auto kid = [&](std::size_t i) { return copyFormula(from, from.kids(f)[i], to, object); };
  switch (from.op(f)) {
    case Op::False:
      return to.falseF();
    case Op::True:
      return to.trueF();
    case Op::Atom:
      return to.atom(atom());
    case Op::NotAtom:
      return to.notAtom(atom());
    case Op::And:
    case Op::Or: {
      std::vector<ltl::FormulaId> kids;
      for (std::size_t i = 0; i < from.kids(f).size(); ++i) kids.push_back(kid(i));
      return from.op(f) == Op::And ? to.andOf(kids) : to.orOf(kids);
    }
    case Op::Until:
      return to.until(kid(0), kid(1));
    case Op::Finally:
      return to.finally(kid(0));
    case Op::Release:
      return to.release(kid(0), kid(1));
  }
  return to.falseF();
}

std::vector<ObjectId> objectsOf(const ltl::FormulaStore& store, ltl::FormulaId f) {
  std::vector<ObjectId> out;
  for (ltl::AtomId a : store.atomsOf(f))
    if (store.atomInfo(a).object.valid()) out.push_back(store.atomInfo(a).object);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

bool propositional(const ltl::FormulaStore& store, ltl::FormulaId f) {
  switch (store.op(f)) {
    case ltl::Op::False:
    case ltl::Op::True:
    case ltl::Op::Atom:
    case ltl::Op::NotAtom:
      return true;
    case ltl::Op::And:
    case ltl::Op::Or:
      for (ltl::FormulaId k : store.kids(f))
        if (!propositional(store, k)) return false;
      return true;
    default:
      return false;
  }
}

// An invariant over object places only, `G p`: what other robots' moves could break.
bool placeInvariant(const ltl::FormulaStore& store, ltl::FormulaId f) {
  if (store.op(f) != ltl::Op::Release || store.kids(f)[0] != store.falseF()) return false;
  if (!propositional(store, store.kids(f)[1])) return false;
  for (ltl::AtomId a : store.atomsOf(f))
    if (store.atomInfo(a).kind != ltl::AtomKind::In) return false;
  return true;
}

}  // namespace

SpecParts specParts(const ltl::FormulaStore& store, ltl::FormulaId spec) {
  SpecParts parts;
  std::vector<ltl::FormulaId> conjuncts{spec};
  if (store.op(spec) == ltl::Op::And)
    conjuncts.assign(store.kids(spec).begin(), store.kids(spec).end());
  for (ltl::FormulaId c : conjuncts) {
    if (placeInvariant(store, c)) {
      parts.invariants.push_back(c);
      continue;
    }
    for (ObjectId o : objectsOf(store, c)) parts.moved.push_back(o);
  }
  std::sort(parts.moved.begin(), parts.moved.end());
  parts.moved.erase(std::unique(parts.moved.begin(), parts.moved.end()), parts.moved.end());
  return parts;
}

SubProblem subProblem(const Problem& whole, const ltl::FormulaStore& store,
                      std::span<const RobotId> robots, std::span<const ltl::FormulaId> specs,
                      std::span<const ObjectId> objects, const TeamState& from) {
  assert(robots.size() == specs.size());
  SubProblem sub{whole, {}, {}};
  sub.problem.robots.clear();
  sub.problem.objects.clear();
  sub.problem.formulas = ltl::FormulaStore();
  sub.problem.disturbances.clear();
  sub.problem.faults.clear();
  sub.robots.assign(robots.begin(), robots.end());
  sub.objects.assign(objects.begin(), objects.end());
  Problem& p = sub.problem;
  std::vector<ObjectId> image(whole.objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectId o = objects[i];
    image[o.index()] = ObjectId::fromIndex(i);
    assert(from.objectAt[o.index()].valid() && "objects of a part lie in a region");
    p.objects.push_back({whole.object(o).name, from.objectAt[o.index()]});
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotId r = robots[i];
    assert(!from.carrying[r.index()].valid() && "robots of a part start empty-handed");
    RobotDef def = whole.robot(r);
    def.start = from.robotAt[r.index()];
    def.initiallyPresent = true;
    def.spec = copyFormula(store, specs[i], p.formulas, image);
    p.robots.push_back(std::move(def));
  }
  return sub;
}

}  // namespace lockstep::core::plan

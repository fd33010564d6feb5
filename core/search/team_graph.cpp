#include "core/search/team_graph.hpp"

namespace lockstep::core::search {

std::size_t TeamGraph::KeyHash::operator()(const std::vector<std::uint32_t>& k) const noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint32_t v : k) h = (h ^ v) * 0x100000001b3ull;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

TeamGraph::Index TeamGraph::intern(const TeamState& s) {
  std::vector<std::uint32_t> key;
  key.reserve(s.robotAt.size() * 3 + s.objectAt.size());
  for (RegionId r : s.robotAt) key.push_back(r.value);
  for (ObjectId o : s.carrying) key.push_back(o.value);
  for (RegionId r : s.objectAt) key.push_back(r.value);
  for (std::uint8_t v : s.present) key.push_back(v);
  auto [it, fresh] = index_.emplace(std::move(key), static_cast<Index>(states_.size()));
  if (fresh) {
    states_.push_back(s);
    steps_.emplace_back();
    expanded_.push_back(false);
  }
  return it->second;
}

const std::vector<TeamGraph::Step>& TeamGraph::steps(Index i) {
  if (expanded_[i]) return steps_[i];
  std::vector<Step> out;
  const TeamState s = states_[i];  // copy: intern may reallocate
  auto add = [&](const Event& e) {
    TeamState t = s;
    if (applyEvent(*p_, t, e)) return;  // illegal
    out.push_back({e, actionCost(p_->robot(e.robot).costs, e.kind), 0});
    out.back().to = intern(t);
  };
  for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
    if (s.present[r] == 0) continue;
    const RobotId robot = RobotId::fromIndex(r);
    const RegionId at = s.robotAt[r];
    for (RegionId n : p_->workspace.neighbours(at)) add({robot, ActionKind::Move, at, n, {}});
    if (!s.carrying[r].valid()) {
      for (std::size_t o = 0; o < s.objectAt.size(); ++o)
        if (s.objectAt[o] == at && (movable_.empty() || movable_[o]))
          add({robot, ActionKind::Pick, at, at, ObjectId::fromIndex(o)});
    } else if (dropAllowed_.empty() || dropAllowed_[at.index()]) {
      add({robot, ActionKind::Drop, at, at, s.carrying[r]});
    }
  }
  steps_[i] = std::move(out);
  expanded_[i] = true;
  return steps_[i];
}

}  // namespace lockstep::core::search

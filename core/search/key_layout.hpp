#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::search {

/// A bit field of a packed key: `mask` (its width, all ones) at bit `shift` of word `word`.
struct Field {
  std::uint16_t word = 0;
  std::uint8_t shift = 0;
  std::uint64_t mask = 0;
};

/// The value of field `f` in `key`.
inline std::uint64_t get(const std::uint64_t* key, const Field& f) {
  return (key[f.word] >> f.shift) & f.mask;
}

/// Sets field `f` of `key` to `v` (which must fit the field).
inline void set(std::uint64_t* key, const Field& f, std::uint64_t v) {
  key[f.word] = (key[f.word] & ~(f.mask << f.shift)) | (v << f.shift);
}

/// Bits that tell `values` distinct values apart (at least 1).
inline unsigned bitsFor(std::size_t values) {
  return values <= 1 ? 1u : static_cast<unsigned>(std::bit_width(values - 1));
}

/// Where each part of a joint state lies in its packed key of 64-bit words: per active robot
/// its region and carried object (0 for none, else the object's index + 1), per movable object
/// its region (the region count while carried), per tracked robot its automaton state, and
/// optionally some search context fields after them (zero in a packed team state). No field
/// straddles two words. The objects that are not movable and the robots that are not active are
/// not part of the key: they keep their place in the search's start state.
class KeyLayout {
 public:
  /// Most words of a key.
  static constexpr std::size_t kMaxWords = 8;

  KeyLayout() = default;
  /// Fields for `active` robots and `movable` objects (indices in the problem, ascending) of
  /// `problem`, one automaton field per entry of `automatonBits` (its width) and one context
  /// field per entry of `contextBits`.
  KeyLayout(const Problem& problem, std::vector<RobotId> active, std::vector<std::size_t> movable,
            const std::vector<unsigned>& automatonBits,
            const std::vector<unsigned>& contextBits = {})
      : regions_(problem.workspace.regionCount()),
        active_(std::move(active)),
        movable_(std::move(movable)) {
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
      bits_ += bits;
      return f;
    };
    const unsigned regionBits = bitsFor(regions_);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      robot_.push_back(field(regionBits));
      carry_.push_back(field(bitsFor(problem.objects.size() + 1)));
    }
    for (std::size_t k = 0; k < movable_.size(); ++k)
      place_.push_back(field(bitsFor(regions_ + 1)));
    for (unsigned bits : automatonBits) automaton_.push_back(field(bits));
    for (unsigned bits : contextBits) context_.push_back(field(bits));
    words_ = word + 1;
  }

  /// Whether a key takes at most kMaxWords words.
  [[nodiscard]] bool fits() const { return words_ <= kMaxWords; }
  /// Words of a key.
  [[nodiscard]] std::size_t words() const { return words_; }
  /// Bits of all fields.
  [[nodiscard]] std::size_t bits() const { return bits_; }

  /// The region field of active robot `a` (its position in the active list).
  [[nodiscard]] const Field& robot(std::size_t a) const { return robot_[a]; }
  /// The carried-object field of active robot `a`.
  [[nodiscard]] const Field& carry(std::size_t a) const { return carry_[a]; }
  /// The region field of movable object `k` (its position in the movable list).
  [[nodiscard]] const Field& place(std::size_t k) const { return place_[k]; }
  /// The automaton field of tracked robot `t`.
  [[nodiscard]] const Field& automaton(std::size_t t) const { return automaton_[t]; }

  /// Context field `k` (in the order of the constructor's `contextBits`).
  [[nodiscard]] const Field& context(std::size_t k) const { return context_[k]; }

  /// Writes team state `s` with automaton states `q` (one per automaton field) to `key`; the
  /// context fields are zero.
  void pack(const TeamState& s, const std::vector<ltl::Dfa::State>& q, std::uint64_t* key) const {
    std::fill(key, key + words_, 0);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const RobotId r = active_[i];
      set(key, robot_[i], s.robotAt[r.index()].value);
      const ObjectId c = s.carrying[r.index()];
      set(key, carry_[i], c.valid() ? c.value + 1 : 0);
    }
    for (std::size_t k = 0; k < movable_.size(); ++k) {
      const RegionId at = s.objectAt[movable_[k]];
      set(key, place_[k], at.valid() ? at.value : regions_);
    }
    for (std::size_t t = 0; t < q.size(); ++t) set(key, automaton_[t], q[t]);
  }

  /// Reads `key` into `s` (only the parts the key holds) and `q` (sized by the caller).
  void unpack(const std::uint64_t* key, TeamState& s, std::vector<ltl::Dfa::State>& q) const {
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const RobotId r = active_[i];
      s.robotAt[r.index()] = RegionId(static_cast<RegionId::Rep>(get(key, robot_[i])));
      const auto c = get(key, carry_[i]);
      s.carrying[r.index()] = c == 0 ? ObjectId() : ObjectId(static_cast<ObjectId::Rep>(c - 1));
    }
    for (std::size_t k = 0; k < movable_.size(); ++k) {
      const auto v = get(key, place_[k]);
      s.objectAt[movable_[k]] =
          v == regions_ ? RegionId() : RegionId(static_cast<RegionId::Rep>(v));
    }
    for (std::size_t t = 0; t < q.size(); ++t)
      q[t] = static_cast<ltl::Dfa::State>(get(key, automaton_[t]));
  }

  /// The action from key `before` (team state `s`) to key `after`, which one robot's action
  /// leads to: the robot whose fields differ (a changed region is a move; a changed carried
  /// object, a pick or a drop).
  [[nodiscard]] Event step(const std::uint64_t* before, const std::uint64_t* after,
                           const TeamState& s) const {
    Event e;
    for (std::size_t a = 0; a < active_.size() && !e.robot.valid(); ++a) {
      const auto r0 = get(before, robot_[a]), r1 = get(after, robot_[a]);
      const auto c0 = get(before, carry_[a]), c1 = get(after, carry_[a]);
      if (r0 == r1 && c0 == c1) continue;
      e.robot = active_[a];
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
    return e;
  }

 private:
  std::size_t regions_ = 0;
  std::vector<RobotId> active_;
  std::vector<std::size_t> movable_;
  std::vector<Field> robot_, carry_, place_, automaton_, context_;
  std::size_t words_ = 1;
  std::size_t bits_ = 0;
};

}  // namespace lockstep::core::search

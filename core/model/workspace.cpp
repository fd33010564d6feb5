#include "core/model/workspace.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <deque>
#include <limits>
#include <tuple>

namespace lockstep::core {

Workspace::Workspace(std::string name, std::vector<std::vector<bool>> rows, double cellSize,
                     const std::vector<std::pair<std::string, Cell>>& aliases,
                     Eigen::Vector2d origin)
    : name_(std::move(name)),
      rows_(static_cast<int>(rows.size())),
      cellSize_(cellSize),
      origin_(origin) {
  for (const auto& row : rows) cols_ = std::max(cols_, static_cast<int>(row.size()));
  cellToRegion_.assign(static_cast<std::size_t>(rows_) * cols_, -1);
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < static_cast<int>(rows[r].size()); ++c) {
      if (!rows[r][c]) continue;
      cellToRegion_[static_cast<std::size_t>(r) * cols_ + c] = static_cast<int>(cells_.size());
      cells_.push_back({r, c});
    }
  }
  // Default names are computed, not stored: maps of millions of cells stay cheap to load.
  for (const auto& [alias, cell] : aliases) {
    auto id = regionAt(cell);
    assert(id && "alias targets are validated by the loader");
    if (alias == defaultName(cell)) continue;
    aliasOf_[id->value] = alias;
    byAlias_[alias] = *id;
    replaced_[defaultName(cell)] = *id;
  }

  offsets_.reserve(cells_.size() + 1);
  offsets_.push_back(0);
  constexpr int dr[4] = {-1, 0, 0, 1};
  constexpr int dc[4] = {0, -1, 1, 0};
  for (const Cell& cell : cells_) {
    for (int k = 0; k < 4; ++k) {
      if (auto n = regionAt({cell.row + dr[k], cell.col + dc[k]})) adjacency_.push_back(*n);
    }
    offsets_.push_back(static_cast<std::uint32_t>(adjacency_.size()));
  }
}

void Workspace::block(RegionId r) {
  if (blocked_.empty()) blocked_.assign(cells_.size(), 0);
  if (blocked_[r.index()]) return;
  blocked_[r.index()] = 1;
  std::vector<std::uint32_t> offsets;
  std::vector<RegionId> adjacency;
  offsets.reserve(offsets_.size());
  adjacency.reserve(adjacency_.size());
  offsets.push_back(0);
  for (std::size_t u = 0; u < cells_.size(); ++u) {
    for (RegionId v : neighbours(RegionId::fromIndex(u)))
      if (!blocked_[v.index()]) adjacency.push_back(v);
    offsets.push_back(static_cast<std::uint32_t>(adjacency.size()));
  }
  offsets_ = std::move(offsets);
  adjacency_ = std::move(adjacency);
}

bool Workspace::isFree(Cell c) const {
  return regionAt(c).has_value();
}

std::optional<RegionId> Workspace::regionAt(Cell c) const {
  if (c.row < 0 || c.col < 0 || c.row >= rows_ || c.col >= cols_) return std::nullopt;
  const int v = cellToRegion_[static_cast<std::size_t>(c.row) * cols_ + c.col];
  if (v < 0) return std::nullopt;
  return RegionId::fromIndex(v);
}

std::string Workspace::regionName(RegionId r) const {
  if (!aliasOf_.empty()) {
    if (auto it = aliasOf_.find(r.value); it != aliasOf_.end()) return it->second;
  }
  return defaultName(cells_[r.index()]);
}

std::optional<RegionId> Workspace::findRegion(std::string_view name) const {
  if (auto it = byAlias_.find(std::string(name)); it != byAlias_.end()) return it->second;
  // A default name: 'p' and the 1-based row-major index, without leading zeros.
  if (name.size() < 2 || name[0] != 'p' || name[1] == '0' || name.size() > 12) return std::nullopt;
  long long k = 0;
  for (char ch : name.substr(1)) {
    if (ch < '0' || ch > '9') return std::nullopt;
    k = k * 10 + (ch - '0');
  }
  if (cols_ == 0 || k < 1 || k > static_cast<long long>(rows_) * cols_) return std::nullopt;
  const auto r = regionAt({static_cast<int>((k - 1) / cols_), static_cast<int>((k - 1) % cols_)});
  if (!r || aliasOf_.count(r->value)) return std::nullopt;  // a wall, or renamed by an alias
  return r;
}

std::optional<RegionId> Workspace::findReplacedDefault(std::string_view name) const {
  auto it = replaced_.find(std::string(name));
  if (it == replaced_.end()) return std::nullopt;
  return it->second;
}

std::string Workspace::defaultName(Cell c) const {
  return "p" + std::to_string(static_cast<long long>(c.row) * cols_ + c.col + 1);
}

Eigen::Vector2d Workspace::centre(RegionId r) const {
  const Cell c = cellOf(r);
  return {origin_.x() + (c.col + 0.5) * cellSize_,
          origin_.y() + (rows_ - 1 - c.row + 0.5) * cellSize_};
}

Box Workspace::bounds() const {
  return {origin_.x(), origin_.y(), origin_.x() + cols_ * cellSize_,
          origin_.y() + rows_ * cellSize_};
}

std::vector<std::uint32_t> Workspace::bfs(RegionId from) const {
  std::vector<std::uint32_t> dist(cells_.size(), kUnreachable);
  std::vector<RegionId> queue;
  queue.reserve(cells_.size());
  dist[from.index()] = 0;
  queue.push_back(from);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const RegionId u = queue[head];
    for (RegionId v : neighbours(u)) {
      if (dist[v.index()] != kUnreachable) continue;
      dist[v.index()] = dist[u.index()] + 1;
      queue.push_back(v);
    }
  }
  return dist;
}

std::vector<std::uint32_t> Workspace::components() const {
  std::vector<std::uint32_t> comp(cells_.size(), kUnreachable);
  std::uint32_t next = 0;
  std::vector<RegionId> stack;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (comp[i] != kUnreachable) continue;
    comp[i] = next;
    stack.push_back(RegionId::fromIndex(i));
    while (!stack.empty()) {
      RegionId u = stack.back();
      stack.pop_back();
      for (RegionId v : neighbours(u)) {
        if (comp[v.index()] == kUnreachable) {
          comp[v.index()] = next;
          stack.push_back(v);
        }
      }
    }
    ++next;
  }
  return comp;
}

DistanceCache::DistanceCache(const Workspace& ws, std::size_t maxTableBytes)
    : ws_(&ws), narrow_(ws.regionCount() < kNarrowUnreachable), maxTableBytes_(maxTableBytes) {
  if (narrow_)
    narrowOf_.assign(ws.regionCount(), nullptr);
  else
    wideOf_.assign(ws.regionCount(), nullptr);
  used_.assign(ws.regionCount(), 0);
  pinned_.assign(ws.regionCount(), 0);
  if (ws.regionCount() < kLargeMap) effortFor_.assign(ws.regionCount(), 0);
}

DistanceCache::Row DistanceCache::table(RegionId from) {
  pinned_[from.index()] = 1;
  Row row;
  if (narrow_) {
    row.narrow_ = narrowOf_[from.index()];
    if (!row.narrow_) row.narrow_ = makeTable(from, narrowOf_, narrowTables_, kNarrowUnreachable);
  } else {
    row.wide_ = wideOf_[from.index()];
    if (!row.wide_) row.wide_ = makeTable(from, wideOf_, wideTables_, Workspace::kUnreachable);
  }
  return row;
}

std::uint32_t DistanceCache::missing(RegionId from, RegionId to) {
  if (from == to) return 0;
  const std::size_t n = ws_->regionCount();
  const std::size_t bytes = n * (narrow_ ? 2 : 4);
  const std::uint64_t lo = std::min(from.value, to.value), hi = std::max(from.value, to.value);
  const std::uint64_t key = (lo << 32) | hi;
  if (n >= kLargeMap) {
    // A table costs a search of the whole map: on large maps it is made for a region that
    // keeps being asked for, and the first questions are answered point to point.
    if (++askedFor_[to.value] >= kTableAfterQuestions && tableBytes_ + bytes <= maxTableBytes_)
      return narrow_
                 ? widen(makeTable(to, narrowOf_, narrowTables_, kNarrowUnreachable)[from.index()])
                 : makeTable(to, wideOf_, wideTables_, Workspace::kUnreachable)[from.index()];
  } else if (effortFor_[to.index()] >= n / kEffortPerRegion) {
    // Rent or buy: once the point-to-point searches about `to` have cost as much as its table
    // would, it gets one (a new one within the bound, past it one not used lately).
    effortFor_[to.index()] = 0;
    if (tableBytes_ + bytes <= maxTableBytes_) {
      return narrow_
                 ? widen(makeTable(to, narrowOf_, narrowTables_, kNarrowUnreachable)[from.index()])
                 : makeTable(to, wideOf_, wideTables_, Workspace::kUnreachable)[from.index()];
    }
    if (narrow_ ? moveTable(to, narrowOf_, narrowTables_, kNarrowUnreachable)
                : moveTable(to, wideOf_, wideTables_, Workspace::kUnreachable))
      return distance(from, to);
  }
  if (auto it = pairs_.find(key); it != pairs_.end()) return it->second;
  std::size_t reached = 0;
  const std::uint32_t d = pointToPoint(from, to, reached);
  if (n < kLargeMap)
    effortFor_[to.index()] = static_cast<std::uint32_t>(std::min<std::size_t>(
        effortFor_[to.index()] + reached, std::numeric_limits<std::uint32_t>::max()));
  if (pairs_.size() >= (std::size_t{1} << 20)) pairs_.clear();
  pairs_.emplace(key, d);
  return d;
}

std::uint32_t DistanceCache::blockedDistance(RegionId from, RegionId to) {
  if (from == to) return 0;
  if (ws_->blocked(to)) return Workspace::kUnreachable;
  std::uint32_t best = Workspace::kUnreachable;
  for (RegionId n : ws_->neighbours(from)) {
    if (ws_->blocked(n)) continue;
    const std::uint32_t d = distance(n, to);
    if (d != Workspace::kUnreachable) best = std::min(best, d + 1);
  }
  return best;
}

template <class T>
bool DistanceCache::moveTable(RegionId to, std::vector<const T*>& of,
                              std::vector<std::unique_ptr<T[]>>& owned, T unreachable) {
  // Second chance: a table used since the hand last passed is passed again (its mark
  // cleared); two full turns without an unused one leave the tables as they are.
  for (std::size_t step = 0; step < 2 * owned.size(); ++step) {
    const std::size_t k = hand_++ % owned.size();
    const RegionId owner = ownerOf_[k];
    if (pinned_[owner.index()]) continue;
    if (used_[owner.index()]) {
      used_[owner.index()] = 0;
      continue;
    }
    of[owner.index()] = nullptr;
    fill(to, owned[k].get(), unreachable);
    of[to.index()] = owned[k].get();
    ownerOf_[k] = to;
    used_[to.index()] = 1;
    return true;
  }
  return false;
}

template <class T>
const T* DistanceCache::makeTable(RegionId from, std::vector<const T*>& of,
                                  std::vector<std::unique_ptr<T[]>>& owned, T unreachable) {
  const std::size_t n = ws_->regionCount();
  auto table = std::make_unique_for_overwrite<T[]>(n);
  T* t = table.get();
  fill(from, t, unreachable);
  of[from.index()] = t;
  owned.push_back(std::move(table));
  ownerOf_.push_back(from);
  tableBytes_ += n * sizeof(T);
  return t;
}

template <class T>
void DistanceCache::fill(RegionId from, T* t, T unreachable) {
  // The breadth-first search of Workspace::bfs, written straight into the table's width with
  // a queue kept between tables.
  const std::size_t n = ws_->regionCount();
  std::fill(t, t + n, unreachable);
  queue_.clear();
  queue_.push_back(from);
  t[from.index()] = 0;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const RegionId u = queue_[head];
    const T next = static_cast<T>(t[u.index()] + 1);
    for (RegionId v : ws_->neighbours(u)) {
      if (t[v.index()] != unreachable) continue;
      t[v.index()] = next;
      queue_.push_back(v);
    }
  }
}

std::uint32_t DistanceCache::pointToPoint(RegionId from, RegionId to, std::size_t& reached) {
  // A* over the 4-connected grid: the Manhattan distance between cells is a consistent bound
  // on the moves left, so the first time `to` is taken from the queue its distance is exact.
  const std::size_t n = ws_->regionCount();
  if (seenBy_.empty()) {
    seenBy_.assign(n, 0);
    seenAt_.assign(n, 0);
  }
  if (++searchNo_ == 0) {  // wrapped: forget every mark
    std::fill(seenBy_.begin(), seenBy_.end(), 0);
    searchNo_ = 1;
  }
  const Cell goal = ws_->cellOf(to);
  auto bound = [&](RegionId r) {
    const Cell c = ws_->cellOf(r);
    return static_cast<std::uint32_t>(std::abs(c.row - goal.row) + std::abs(c.col - goal.col));
  };
  // (f, g, region), smallest f first, then largest g (deepest first among equals).
  using Entry = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;
  auto later = [](const Entry& a, const Entry& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::get<1>(a) < std::get<1>(b);
  };
  std::vector<Entry> open;
  auto push = [&](RegionId r, std::uint32_t g) {
    ++reached;
    seenBy_[r.index()] = searchNo_;
    seenAt_[r.index()] = g;
    open.emplace_back(g + bound(r), g, r.value);
    std::push_heap(open.begin(), open.end(), later);
  };
  push(from, 0);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const auto [f, g, u] = open.back();
    open.pop_back();
    const RegionId ur(u);
    if (seenAt_[ur.index()] != g) continue;  // superseded
    if (ur == to) return g;
    for (RegionId v : ws_->neighbours(ur)) {
      if (seenBy_[v.index()] == searchNo_ && seenAt_[v.index()] <= g + 1) continue;
      push(v, g + 1);
    }
  }
  return Workspace::kUnreachable;
}

}  // namespace lockstep::core

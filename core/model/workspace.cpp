#include "core/model/workspace.hpp"

#include <algorithm>
#include <cassert>
#include <deque>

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

DistanceCache::Row DistanceCache::table(RegionId from) {
  Row row;
  if (narrow_)
    row.narrow_ = narrowTable(from).data();
  else
    row.wide_ = wideTable(from).data();
  return row;
}

template <class T>
void DistanceCache::fill(RegionId from, std::vector<T>& t, T unreachable) {
  // The breadth-first search of Workspace::bfs, written straight into the table's width with
  // a queue kept between tables.
  t.assign(ws_->regionCount(), unreachable);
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

const std::vector<std::uint16_t>& DistanceCache::narrowTable(RegionId from) {
  auto& t = narrowTables_[from.index()];
  if (t.empty()) fill<std::uint16_t>(from, t, kNarrowUnreachable);
  return t;
}

const std::vector<std::uint32_t>& DistanceCache::wideTable(RegionId from) {
  auto& t = wideTables_[from.index()];
  if (t.empty()) fill<std::uint32_t>(from, t, Workspace::kUnreachable);
  return t;
}

}  // namespace lockstep::core

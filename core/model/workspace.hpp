#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/base/ids.hpp"

namespace lockstep::core {

// World coordinates, velocities and the controllers' vector arithmetic use Eigen::Vector2d, a
// fixed-size value type. With SSE2 Eigen aligns it to EIGEN_MAX_STATIC_ALIGN_BYTES = 16, which
// is no more than alignof(std::max_align_t): operator new, std::vector and std::make_unique
// give enough alignment, so plain Eigen::Vector2d is used in containers and structs (no
// aligned_allocator, no Eigen::DontAlign). The assertion keeps that true on other targets.
static_assert(alignof(Eigen::Vector2d) <= alignof(std::max_align_t),
              "Eigen::Vector2d in std containers needs an aligned allocator here");

/// A grid cell position, 0-based, row 0 at the top.
struct Cell {
  int row = 0;
  int col = 0;
  auto operator<=>(const Cell&) const = default;
};

/// Axis-aligned rectangle in world coordinates (metres, x right, y up).
struct Box {
  double minX = 0, minY = 0, maxX = 0, maxY = 0;
};

/// The workspace graph: free cells of a grid map are regions, 4-connected.
/// Immutable once built; cheap to copy ids out of, expensive to copy whole.
class Workspace {
 public:
  /// Builds the workspace from a grid of free (`true`) and blocked cells. `rows[r][c]` is the
  /// cell at row r, column c; shorter rows are padded with blocked cells. `cellSize` is in metres.
  /// Region names default to `p{r*W+c+1}`; `aliases` replaces some of them (validated by the
  /// caller: each target must be a free cell, names unique).
  /// `origin` is the world position (metres) of the grid's lower-left corner.
  Workspace(std::string name, std::vector<std::vector<bool>> rows, double cellSize,
            const std::vector<std::pair<std::string, Cell>>& aliases = {},
            Eigen::Vector2d origin = {0.0, 0.0});

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] int cols() const { return cols_; }
  /// Metres per cell side.
  [[nodiscard]] double cellSize() const { return cellSize_; }
  [[nodiscard]] std::size_t regionCount() const { return cells_.size(); }

  [[nodiscard]] bool isFree(Cell c) const;
  /// The region at a cell, or nullopt for a wall or a cell outside the grid.
  [[nodiscard]] std::optional<RegionId> regionAt(Cell c) const;
  [[nodiscard]] Cell cellOf(RegionId r) const { return cells_[r.index()]; }
  /// The region's name: its alias, or its default name `p{r*W+c+1}`.
  [[nodiscard]] std::string regionName(RegionId r) const;
  /// The region with this name (default or alias), or nullopt.
  [[nodiscard]] std::optional<RegionId> findRegion(std::string_view name) const;
  /// The region whose default name `name` was replaced by an alias (for error hints).
  [[nodiscard]] std::optional<RegionId> findReplacedDefault(std::string_view name) const;
  /// The default `p{r*W+c+1}` name of a cell, whether or not an alias replaces it.
  [[nodiscard]] std::string defaultName(Cell c) const;

  /// Adjacent regions (4-connected), in the fixed order up, left, right, down.
  [[nodiscard]] std::span<const RegionId> neighbours(RegionId r) const {
    return {adjacency_.data() + offsets_[r.index()], adjacency_.data() + offsets_[r.index() + 1]};
  }

  /// World position (metres) of the grid's lower-left corner; (0, 0) unless a map sets it.
  /// Closes region `r` to everyone (a stalled robot's body stands in it): no region lists it
  /// as a neighbour any more, so no move enters it, while a robot inside may still leave (its
  /// own neighbours are kept). Distances to `r` become unreachable, see DistanceCache.
  void block(RegionId r);
  /// Whether region `r` was closed by block().
  [[nodiscard]] bool blocked(RegionId r) const {
    return !blocked_.empty() && blocked_[r.index()] != 0;
  }
  /// Whether any region was closed by block().
  [[nodiscard]] bool anyBlocked() const { return !blocked_.empty(); }

  [[nodiscard]] Eigen::Vector2d origin() const { return origin_; }
  /// Centre of a region in world coordinates (metres).
  [[nodiscard]] Eigen::Vector2d centre(RegionId r) const;
  /// World-coordinate extent of the whole grid (metres).
  [[nodiscard]] Box bounds() const;

  /// Number of moves from `from` to every region (`kUnreachable` where there is no path).
  /// Computed by breadth-first search; not cached here (see DistanceCache).
  [[nodiscard]] std::vector<std::uint32_t> bfs(RegionId from) const;
  static constexpr std::uint32_t kUnreachable = 0xffffffffu;

  /// Connected component index of each region (components numbered in region order).
  [[nodiscard]] std::vector<std::uint32_t> components() const;

 private:
  std::string name_;
  int rows_ = 0;
  int cols_ = 0;
  double cellSize_ = 1.0;
  Eigen::Vector2d origin_{0.0, 0.0};
  std::vector<std::int32_t> cellToRegion_;  // rows_*cols_, -1 for walls
  std::vector<Cell> cells_;
  std::unordered_map<std::uint32_t, std::string> aliasOf_;  // region -> alias
  std::unordered_map<std::string, RegionId> byAlias_;
  std::unordered_map<std::string, RegionId> replaced_;  // default name -> aliased region
  std::vector<std::uint32_t> offsets_;
  std::vector<RegionId> adjacency_;
  std::vector<std::uint8_t> blocked_;  // per region, once block() was called
};

/// Lazily computed, cached BFS distance tables (moves between regions), one per source.
/// Maps of fewer than 65,535 regions keep 16-bit tables (a shortest path visits a region at
/// most once, so every distance fits), larger ones 32-bit tables. A distance between two
/// regions that have no table is found by a point-to-point A* search on the grid (Manhattan
/// bound; exact, kept in a pair cache). Rent or buy: a region gets a table once the
/// point-to-point searches about it have reached as many regions as 1/16 of the map (a
/// table's breadth-first search costs about that many of their steps), so a place where an
/// object was put down in one search, asked about from next door, costs a few short searches
/// instead of a search of the whole map, while a target every state asks about soon has its
/// table. The tables' memory is bounded (`maxTableBytes`): past it, such a region takes the
/// table of one not used since the clock hand last passed it (second-chance eviction), so the
/// tables follow what a run keeps asking for. On maps of 2^18 regions or more a table is made
/// only for a region asked for 32 times, so multi-million-region maps answer in time and
/// memory proportional to what is asked. Every answer is the exact distance whichever way it
/// is found. Not thread-safe. The workspace must outlive the cache.
class DistanceCache {
 public:
  /// Default bound of the tables' memory: 256 MiB (a 5,699-region warehouse never reaches it;
  /// a 1,024 x 1,024 open grid keeps 64 tables of 4 MiB).
  static constexpr std::size_t kDefaultTableBytes = std::size_t{256} << 20;

  explicit DistanceCache(const Workspace& ws, std::size_t maxTableBytes = kDefaultTableBytes);

  /// Moves from `from` to `to`, or Workspace::kUnreachable. Adjacency is symmetric, so a
  /// table of either end answers. Callers pass the more stable end (a target region, an
  /// object) second: its table is preferred, and it is the one made when neither end has one
  /// and the questions about it have cost enough (see above), so that lookups keep hitting a
  /// few tables that stay in cache.
  std::uint32_t distance(RegionId from, RegionId to) {
    if (ws_->anyBlocked() && (ws_->blocked(from) || ws_->blocked(to)))
      return blockedDistance(from, to);
    if (narrow_) {
      if (const std::uint16_t* t = narrowOf_[to.index()]) {
        used_[to.index()] = 1;
        return widen(t[from.index()]);
      }
      if (const std::uint16_t* t = narrowOf_[from.index()]) {
        used_[from.index()] = 1;
        return widen(t[to.index()]);
      }
    } else {
      if (const std::uint32_t* t = wideOf_[to.index()]) {
        used_[to.index()] = 1;
        return t[from.index()];
      }
      if (const std::uint32_t* t = wideOf_[from.index()]) {
        used_[from.index()] = 1;
        return t[to.index()];
      }
    }
    return missing(from, to);
  }

  /// Distances from one region: `row[r]` is the distance to region r (or kUnreachable).
  class Row {
   public:
    std::uint32_t operator[](std::size_t r) const { return narrow_ ? widen(narrow_[r]) : wide_[r]; }

   private:
    friend class DistanceCache;
    const std::uint16_t* narrow_ = nullptr;
    const std::uint32_t* wide_ = nullptr;
  };
  /// All distances from `from` (valid as long as the cache lives: such a table is never
  /// evicted). Always computes the table, past the memory bound too.
  Row table(RegionId from);

  /// Whether `r` has a table now (tables move between regions once the bound is reached).
  [[nodiscard]] bool hasTable(RegionId r) const {
    return narrow_ ? narrowOf_[r.index()] != nullptr : wideOf_[r.index()] != nullptr;
  }

  /// Bytes held by distance tables.
  [[nodiscard]] std::size_t tableBytes() const { return tableBytes_; }

 private:
  static constexpr std::uint16_t kNarrowUnreachable = 0xffff;
  static std::uint32_t widen(std::uint16_t d) {
    return d == kNarrowUnreachable ? Workspace::kUnreachable : d;
  }
  std::uint32_t missing(RegionId from, RegionId to);
  // Distances with a closed end: into a closed region is unreachable, out of one is a move to
  // its nearest open neighbour (tables only hold distances between open regions both ways).
  std::uint32_t blockedDistance(RegionId from, RegionId to);
  template <class T>
  const T* makeTable(RegionId from, std::vector<const T*>& of,
                     std::vector<std::unique_ptr<T[]>>& owned, T unreachable);
  // Gives the table of a region not used lately (nor pinned) to `to`; false when none is.
  template <class T>
  bool moveTable(RegionId to, std::vector<const T*>& of, std::vector<std::unique_ptr<T[]>>& owned,
                 T unreachable);
  template <class T>
  void fill(RegionId from, T* t, T unreachable);
  // Exact distance by A*; adds to `reached` the regions it put on its queue (its effort).
  std::uint32_t pointToPoint(RegionId from, RegionId to, std::size_t& reached);

  const Workspace* ws_;
  bool narrow_;
  std::size_t maxTableBytes_;
  std::size_t tableBytes_ = 0;
  std::vector<const std::uint16_t*> narrowOf_;  // per region: its table, or null
  std::vector<const std::uint32_t*> wideOf_;
  std::vector<std::unique_ptr<std::uint16_t[]>> narrowTables_;
  std::vector<std::unique_ptr<std::uint32_t[]>> wideTables_;
  std::vector<RegionId> queue_;  // breadth-first search scratch
  // Point-to-point search scratch, allocated on first use: per region the search that last
  // reached it and its distance then.
  std::vector<std::uint32_t> seenBy_, seenAt_;
  std::uint32_t searchNo_ = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> pairs_;  // (min, max) region -> distance
  // Maps from this many regions make a table only for a region asked for this many times.
  static constexpr std::size_t kLargeMap = std::size_t{1} << 18;
  static constexpr std::uint32_t kTableAfterQuestions = 32;
  std::unordered_map<std::uint32_t, std::uint32_t> askedFor_;  // region -> questions, large maps
  // Maps below kLargeMap: per region, whether its table answered since the clock hand last
  // passed it (eviction once the bound is reached), whether it is pinned (made by table()),
  // and the regions the point-to-point searches about it reached since it last got a table;
  // per owned table, its region; the clock hand. A point-to-point step (a heap push) costs
  // about kEffortPerRegion steps of a breadth-first search.
  std::vector<std::uint8_t> used_, pinned_;
  std::vector<std::uint32_t> effortFor_;
  std::vector<RegionId> ownerOf_;
  std::size_t hand_ = 0;
  static constexpr std::size_t kEffortPerRegion = 16;
};

}  // namespace lockstep::core

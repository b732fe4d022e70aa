#pragma once
/// @file dstar_lite.hpp
/// @brief D* Lite, the optimized version (Koenig & Likhachev, "D* Lite", AAAI 2002, Fig. 4), on the
/// 8-connected grid of a CostGrid: the convoy's global planner (paper section IV.C).
///
/// The search runs from the goal, so that when the convoy moves only the key modifier km changes
/// and when cells change only their neighbourhood is repaired. Keys are integer pairs: no
/// floating-point tie can make a path look cheaper than it is. The priority queue is an indexed
/// binary heap (each cell knows its slot), so a cell is in it at most once and its key is updated
/// or removed in place: no stale entries to pop or compact.
///
/// Usage: construct once; each tick call moveStart() if the convoy moved, cellsChanged() with the
/// cells whose CellCost changed (with their old CellCost when known: the edge update of Fig. 4,
/// which recomputes a neighbour's rhs only when its best successor got dearer),
/// weightsChanged() when the weights did, then plan().
#include <cstdint>
#include <limits>
#include <vector>

#include "escort/core/planner.hpp"

namespace escort {

/// @brief Incremental shortest paths from any start to a fixed goal.
class DStarLite final : public IncrementalPlanner {
 public:
  /// @brief Plans on @p grid (kept by reference; it must outlive the planner) towards @p goal.
  DStarLite(const CostGrid& grid, Cell start, Cell goal);

  /// @brief The convoy is now at @p start.
  void moveStart(Cell start) override;
  /// @brief The CellCost of these cells (indices) changed since the last plan().
  void cellsChanged(const std::vector<std::uint32_t>& cells);
  /// @brief The same, knowing each cell's CellCost before the change.
  void cellsChanged(const std::vector<CellChange>& changes) override;
  /// @brief The weights changed: every edge cost may have, so the search restarts from scratch.
  void weightsChanged() override;

  /// @brief Repairs the plan and returns the path from the current start and its cost. With
  /// @p max_steps the path holds only its first max_steps steps (what a robot needs to move; the
  /// walk down a whole path costs as much as a small repair), and the cost is still the whole
  /// path's, rhs(start).
  PlanResult plan(std::size_t max_steps = SIZE_MAX) override;
  /// @brief The path of the last repair, without repairing (the same as plan(max_steps) returned
  /// when nothing changed since).
  PlanResult currentPlan(std::size_t max_steps = SIZE_MAX) const override;

  /// @brief g of a cell after plan(): its cost to the goal as far as the search knows.
  Cost costToGoal(Cell c) const { return std::min(g_[grid_.index(c)], rhs_[grid_.index(c)]); }
  Cell start() const { return start_; }
  Cell goal() const { return goal_; }
  /// @brief Bytes held per cell, heap included (for the memory target).
  double bytesPerCell() const override;

 private:
  struct Key {
    Cost k1, k2;
    friend bool operator<(const Key& a, const Key& b) { return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2); }
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct Entry {
    Key key;
    std::uint32_t cell;
  };
  static constexpr std::uint32_t kNotQueued = 0xffffffffu;

  void reset();
  Key calculateKey(std::uint32_t s) const;
  void updateVertex(std::uint32_t u);
  void push(std::uint32_t u, Key k);  // insert, or change the key in place
  void remove(std::uint32_t u);
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::uint32_t>(i);
  }
  Cost bestSuccessor(std::uint32_t u) const;  // min over succ of c(u, s') + g(s')
  // f(k, v) for each neighbour v of u inside the map, in the order of kNeighbourDx/Dy. Cells off
  // the border (nearly all) use index offsets: no division, no bounds test.
  template <typename F>
  void forNeighbours(std::uint32_t u, F&& f) const {
    if (!border_[u]) {
      for (int k = 0; k < 8; ++k) f(k, static_cast<std::uint32_t>(static_cast<std::int64_t>(u) + offset_[k]));
      return;
    }
    const Cell cu = grid_.cellOf(u);
    for (int k = 0; k < 8; ++k) {
      const Cell c{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
      if (grid_.inside(c)) f(k, static_cast<std::uint32_t>(grid_.index(c)));
    }
  }
  Cell cellOf(std::uint32_t u) const {  // grid_.cellOf without a hardware division
    const std::uint32_t w = static_cast<std::uint32_t>(grid_.width());
    const std::uint32_t y = magic_ ? static_cast<std::uint32_t>((u * magic_) >> 37) : u / w;
    return {static_cast<int>(u - y * w), static_cast<int>(y)};
  }
  void computeShortestPath();

  const CostGrid& grid_;
  Cell start_, goal_, last_;
  std::uint32_t start_i_ = 0, goal_i_ = 0;
  Cost km_ = 0;
  std::vector<Cost> g_, rhs_;
  std::vector<std::uint32_t> pos_;    // slot in heap_, or kNotQueued
  std::vector<std::uint8_t> border_;  // 1 on the map's border rows and columns
  std::int64_t offset_[8] = {};       // index offset of neighbour k
  std::uint64_t magic_ = 0;           // ceil(2^37 / width): exact division for < 2^24 cells, width < 2^13
  std::vector<Entry> heap_;
  std::vector<std::uint32_t> touched_;  // scratch for cellsChanged
  std::vector<std::uint8_t> mark_;
  std::size_t expanded_ = 0;
};

}  // namespace escort

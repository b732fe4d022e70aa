#include "escort/core/dstar_lite.hpp"

#include <algorithm>

namespace escort {

DStarLite::DStarLite(const CostGrid& grid, Cell start, Cell goal)
    : grid_(grid), start_(start), goal_(goal), last_(start) {
  start_i_ = static_cast<std::uint32_t>(grid_.index(start_));
  goal_i_ = static_cast<std::uint32_t>(grid_.index(goal_));
  g_.assign(grid_.size(), kInfiniteCost);
  rhs_.assign(grid_.size(), kInfiniteCost);
  stamp_.assign(grid_.size(), 0);
  open_.assign(grid_.size(), 0);
  mark_.assign(grid_.size(), 0);
  reset();
}

void DStarLite::reset() {  // Initialize() of Fig. 4
  std::fill(g_.begin(), g_.end(), kInfiniteCost);
  std::fill(rhs_.begin(), rhs_.end(), kInfiniteCost);
  std::fill(open_.begin(), open_.end(), 0);
  open_count_ = 0;
  heap_.clear();
  km_ = 0;
  last_ = start_;
  rhs_[goal_i_] = 0;
  push(goal_i_, calculateKey(goal_i_));
}

DStarLite::Key DStarLite::calculateKey(std::uint32_t s) const {
  const Cost m = std::min(g_[s], rhs_[s]);
  if (m >= kInfiniteCost) return {kInfiniteCost, kInfiniteCost};
  return {m + grid_.heuristic(start_, grid_.cellOf(s)) + km_, m};
}

void DStarLite::push(std::uint32_t u, Key k) {
  if (!open_[u]) open_[u] = 1, ++open_count_;
  heap_.push_back({k, u, ++stamp_[u]});
  std::push_heap(heap_.begin(), heap_.end(), Later{});
  if (heap_.size() >
      open_count_ + std::max<std::size_t>(open_count_ / 2, 4096)) {  // a third stale: compact (amortised O(1))
    std::erase_if(heap_, [&](const Entry& e) { return !open_[e.cell] || e.stamp != stamp_[e.cell]; });
    std::make_heap(heap_.begin(), heap_.end(), Later{});
    if (heap_.capacity() > 2 * heap_.size() + 8192) heap_.shrink_to_fit();
  }
}

bool DStarLite::topEntry(Entry& e) {
  while (!heap_.empty()) {
    const Entry& top = heap_.front();
    if (open_[top.cell] && top.stamp == stamp_[top.cell]) {
      e = top;
      return true;
    }
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    heap_.pop_back();
  }
  return false;
}

void DStarLite::updateVertex(std::uint32_t u) {
  if (g_[u] != rhs_[u])
    push(u, calculateKey(u));  // insert or update (the old entry goes stale)
  else if (open_[u])
    remove(u);
}

Cost DStarLite::bestSuccessor(std::uint32_t u) const {
  const Cell cu = grid_.cellOf(u);
  Cost best = kInfiniteCost;
  for (int k = 0; k < 8; ++k) {
    const Cell cv{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
    if (!grid_.inside(cv)) continue;
    const auto v = grid_.index(cv);
    if (g_[v] >= kInfiniteCost) continue;
    const Cost c = grid_.edgeTo(u, v, k >= 4);
    if (c < kInfiniteCost) best = std::min(best, c + g_[v]);
  }
  return best;
}

void DStarLite::computeShortestPath() {
  Entry top;
  while (topEntry(top) && (top.key < calculateKey(start_i_) || rhs_[start_i_] > g_[start_i_])) {
    const std::uint32_t u = top.cell;
    const Key k_old = top.key, k_new = calculateKey(u);
    ++expanded_;
    if (k_old < k_new) {
      push(u, k_new);
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      remove(u);
      const Cell cu = grid_.cellOf(u);
      for (int k = 0; k < 8; ++k) {  // predecessors s of u: rhs(s) = min(rhs(s), c(s, u) + g(u))
        const Cell cs{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
        if (!grid_.inside(cs)) continue;
        const auto s = static_cast<std::uint32_t>(grid_.index(cs));
        if (s == goal_i_) continue;
        const Cost c = grid_.edgeTo(s, u, k >= 4);
        if (c < kInfiniteCost && c + g_[u] < rhs_[s]) {
          rhs_[s] = c + g_[u];
          updateVertex(s);
        }
      }
    } else {
      const Cost g_old = g_[u];
      g_[u] = kInfiniteCost;
      const Cell cu = grid_.cellOf(u);
      auto repair = [&](std::uint32_t s, Cost c_su) {
        if (s != goal_i_ && (s == u || (c_su < kInfiniteCost && rhs_[s] == c_su + g_old))) rhs_[s] = bestSuccessor(s);
        updateVertex(s);
      };
      for (int k = 0; k < 8; ++k) {
        const Cell cs{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
        if (!grid_.inside(cs)) continue;
        const auto s = static_cast<std::uint32_t>(grid_.index(cs));
        repair(s, grid_.edgeTo(s, u, k >= 4));
      }
      repair(u, 0);
    }
  }
}

void DStarLite::moveStart(Cell start) {
  if (start == start_) return;
  start_ = start;
  start_i_ = static_cast<std::uint32_t>(grid_.index(start_));
  km_ += grid_.heuristic(last_, start_);
  last_ = start_;
}

void DStarLite::cellsChanged(const std::vector<std::uint32_t>& cells) {
  // A changed cell x changes the edges into x (its blocked/terrain/danger terms) and the edges out
  // of x (the gradient term): the out-edges of x and of its 8 neighbours. Recompute their rhs.
  // An edge into x only matters to a neighbour's rhs through c(n, x) + g(x): while g(x) is
  // infinite (x not reached by the search) the neighbours need no repair.
  touched_.clear();
  auto touch = [&](std::uint32_t u) {
    if (!mark_[u]) mark_[u] = 1, touched_.push_back(u);
  };
  for (auto x : cells) {
    touch(x);
    if (g_[x] >= kInfiniteCost) continue;
    const Cell cx = grid_.cellOf(x);
    for (int k = 0; k < 8; ++k) {
      const Cell cn{cx.x + kNeighbourDx[k], cx.y + kNeighbourDy[k]};
      if (grid_.inside(cn)) touch(static_cast<std::uint32_t>(grid_.index(cn)));
    }
  }
  for (auto u : touched_) {
    mark_[u] = 0;
    if (u != goal_i_) rhs_[u] = bestSuccessor(u);
    updateVertex(u);
  }
}

void DStarLite::weightsChanged() { reset(); }

PlanResult DStarLite::plan() {
  PlanResult r;
  if (grid_.blocked(start_i_)) return r.status = PlanStatus::START_BLOCKED, r;
  if (grid_.blocked(goal_i_)) return r.status = PlanStatus::GOAL_BLOCKED, r;
  expanded_ = 0;
  computeShortestPath();
  r.expanded = expanded_;
  if (rhs_[start_i_] >= kInfiniteCost) return r;  // NO_PATH
  // Walk down the cost-to-goal: from s go to argmin c(s, s') + g(s').
  Cell s = start_;
  r.path.push_back(s);
  Cost total = 0;
  for (std::size_t steps = 0; !(s == goal_) && steps < grid_.size(); ++steps) {
    Cost best = kInfiniteCost, best_c = 0;
    Cell next = s;
    const auto si = grid_.index(s);
    for (int k = 0; k < 8; ++k) {
      const Cell n{s.x + kNeighbourDx[k], s.y + kNeighbourDy[k]};
      if (!grid_.inside(n)) continue;
      const auto ni = grid_.index(n);
      if (g_[ni] >= kInfiniteCost) continue;
      const Cost c = grid_.edgeTo(si, ni, k >= 4);
      if (c < kInfiniteCost && c + g_[ni] < best) best = c + g_[ni], best_c = c, next = n;
    }
    if (best >= kInfiniteCost) return PlanResult{PlanStatus::NO_PATH, kInfiniteCost, {}, r.expanded};
    total += best_c;
    s = next;
    r.path.push_back(s);
  }
  if (!(s == goal_)) return PlanResult{PlanStatus::NO_PATH, kInfiniteCost, {}, r.expanded};
  r.status = PlanStatus::OK;
  r.cost = total;
  return r;
}

double DStarLite::bytesPerCell() const {
  const double per_cell = sizeof(Cost) * 2 + sizeof(std::uint32_t) + 2 * sizeof(std::uint8_t);
  return per_cell + static_cast<double>(heap_.capacity() * sizeof(Entry)) / grid_.size();
}

}  // namespace escort

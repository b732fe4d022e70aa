#include "escort/core/belief_map.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "escort/core/error.hpp"
#include "escort/core/intruder_layer.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

UnknownPolicy unknownPolicyFrom(const std::string& s) {
  if (s == "optimistic") return UnknownPolicy::OPTIMISTIC;
  if (s == "pessimistic") return UnknownPolicy::PESSIMISTIC;
  throw ConfigError("planner.unknown = '" + s + "': expected optimistic or pessimistic");
}

DangerModel dangerModelFrom(const std::string& s) {
  if (s == "bounded") return DangerModel::BOUNDED;
  if (s == "paper") return DangerModel::PAPER;
  throw ConfigError("planner.danger_model = '" + s + "': expected paper or bounded");
}

BeliefMap::BeliefMap(int width, int height, const BeliefParams& params)
    : params_(params),
      terrain_(width, height, 0),
      known_(width, height, 0),
      obstacles_near_(width, height, 0),
      danger_(width, height, 0),
      dirty_(width, height, 0),
      costs_(width, height, params.weights) {
  const int r = params_.inflation;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r) disc_.push_back({dx, dy});
  // A new CostGrid holds CellCost{} everywhere: what an unknown cell is to the optimist.
  if (params_.unknown != UnknownPolicy::OPTIMISTIC)
    for (std::size_t i = 0; i < costs_.size(); ++i) refreshCell(i);
  changes_.clear();
  std::fill(dirty_.values().begin(), dirty_.values().end(), 0);
}

namespace {
// H(v) in levels 0..127 of each terrain value (cost_grid.hpp), computed once.
const std::array<std::uint8_t, 256>& heightLevels() {
  static const auto table = [] {
    std::array<std::uint8_t, 256> t{};
    for (int v = 0; v < 256; ++v)
      t[v] = static_cast<std::uint8_t>(std::lround(heightOf(static_cast<std::uint8_t>(v)) * 127.0));
    return t;
  }();
  return table;
}
}  // namespace

void BeliefMap::refreshCell(std::size_t i) {
  CellCost c;
  const bool pess = params_.unknown == UnknownPolicy::PESSIMISTIC;
  if (known_.at(i)) {
    const auto v = terrain_.at(i);
    c.known = true;
    c.off_street = traversabilityOf(v) == Traversability::OFF_STREET;
    c.height = heightLevels()[v];
    c.danger = danger_.at(i);
  } else {
    // The paper model's danger is that of sensed cells only (Fig. 12 d).
    c.off_street = pess;
    c.danger = pess ? 255 : (params_.danger_model == DangerModel::PAPER ? 0 : danger_.at(i));
  }
  c.blocked = obstacles_near_.at(i) > 0;
  recordChange(i, [&] { return costs_.set(i, c); });
}

void BeliefMap::refreshDanger(std::size_t i) {
  // An unknown cell is at full danger anyway (pessimistic), or masked out (paper model).
  if (!known_.at(i) && (params_.unknown == UnknownPolicy::PESSIMISTIC || params_.danger_model == DangerModel::PAPER))
    return;
  recordChange(i, [&] { return costs_.setDanger(i, danger_.at(i)); });
}

void BeliefMap::addObstacle(Cell c, int delta) {
  for (const auto& d : disc_) {
    const Cell n{c.x + d.x, c.y + d.y};
    if (!terrain_.inside(n)) continue;
    const auto i = terrain_.index(n);
    const bool before = obstacles_near_.at(i) > 0;
    obstacles_near_.at(i) = static_cast<std::uint16_t>(obstacles_near_.at(i) + delta);
    if (before != (obstacles_near_.at(i) > 0)) refreshCell(i);
  }
}

bool BeliefMap::applyPatch(const std::vector<std::uint32_t>& cells, const std::vector<std::uint8_t>& values) {
  if (cells.size() != values.size()) return false;
  for (auto i : cells)
    if (i >= terrain_.size()) return false;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const auto i = cells[k];
    const auto v = values[k];
    const bool was_known = known_.at(i);
    const bool was_obstacle = was_known && isObstacle(terrain_.at(i));
    if (was_known && terrain_.at(i) == v) continue;
    terrain_.at(i) = v;
    if (!was_known) known_.at(i) = 1, ++known_count_;
    if (was_obstacle && !isObstacle(v)) addObstacle(terrain_.cellOf(i), -1);
    if (!was_obstacle && isObstacle(v)) addObstacle(terrain_.cellOf(i), +1);
    refreshCell(i);
  }
  return true;
}

void BeliefMap::applySightings(long tick, const std::vector<IntruderSighting>& sightings) {
  for (const auto& s : sightings) {
    const Cell c{static_cast<int>(std::floor(s.x)), static_cast<int>(std::floor(s.y))};
    if (!terrain_.inside(c)) continue;
    auto it = intruders_.find(s.id);
    if (it != intruders_.end() && it->second.last_seen > tick) continue;  // a newer sighting is kept
    intruders_[s.id] = {c, tick};
  }
}

std::vector<Cell> BeliefMap::intrudersInView(long tick) const {
  std::vector<Cell> cells;
  for (const auto& [id, k] : intruders_)
    if (k.last_seen >= tick - 1) cells.push_back(k.cell);
  std::sort(cells.begin(), cells.end(), [](Cell a, Cell b) { return a.y < b.y || (a.y == b.y && a.x < b.x); });
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

void BeliefMap::updatePaper(long tick) {
  std::erase_if(intruders_, [&](const auto& kv) { return kv.second.last_seen < tick - 1; });  // no memory
  auto now = intrudersInView(tick);
  if (now == paper_drawn_) return;
  paper_drawn_.swap(now);
  recomputePaperDanger(now);
}

void BeliefMap::recomputePaperDanger(const std::vector<Cell>& before) {
  // Only cells within reach of an intruder drawn before or now can change: their bounding box.
  int x0 = width(), y0 = height(), x1 = -1, y1 = -1;
  auto grow = [&](const std::vector<Cell>& cells) {
    for (const auto& c : cells)
      x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  };
  grow(before);
  grow(paper_drawn_);
  if (x1 < 0) return;
  x0 = std::max(0, x0 - kPaperDangerReach), y0 = std::max(0, y0 - kPaperDangerReach);
  x1 = std::min(width() - 1, x1 + kPaperDangerReach), y1 = std::min(height() - 1, y1 + kPaperDangerReach);
  const auto window = paperDangerWindow(width(), height(), paper_drawn_, x0, y0, x1, y1);
  const auto n = static_cast<std::size_t>(x1 - x0 + 1);
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* now = &window(0, y - y0);
    const std::size_t row = danger_.index(x0, y);
    if (std::equal(now, now + n, &danger_.at(row))) continue;  // an unchanged row at memcmp speed
    for (std::size_t j = 0; j < n; ++j) {
      if (danger_.at(row + j) == now[j]) continue;
      danger_.at(row + j) = now[j];
      refreshDanger(row + j);
    }
  }
}

void BeliefMap::update(long tick) {
  if (params_.danger_model == DangerModel::PAPER) return updatePaper(tick);
  std::erase_if(intruders_, [&](const auto& kv) { return kv.second.last_seen < tick - params_.intruder_memory; });
  // Which drawn positions moved, appeared or vanished: recompute the windows around both ends.
  const int R = static_cast<int>(std::ceil(params_.danger_radius));
  std::vector<Cell> moved;
  std::map<int, Cell> drawn;
  for (const auto& [id, k] : intruders_) {
    auto it = drawn_.find(id);
    // A known intruder is redrawn only once it has moved danger_hysteresis cells (Chebyshev) from
    // where the layer shows it: a 0.5 cell/tick walker then changes the layer every few ticks
    // instead of every other tick, for an error of at most that many cells.
    if (it != drawn_.end() && std::max(std::abs(it->second.x - k.cell.x), std::abs(it->second.y - k.cell.y)) <
                                  std::max(1, params_.danger_hysteresis)) {
      drawn[id] = it->second;
      continue;
    }
    if (it != drawn_.end()) moved.push_back(it->second);
    moved.push_back(k.cell);
    drawn[id] = k.cell;
  }
  for (const auto& [id, cell] : drawn_)
    if (!drawn.count(id)) moved.push_back(cell);  // forgotten
  drawn_.swap(drawn);
  // Merge nearby windows so that a moving intruder costs one window, not two.
  std::vector<std::array<int, 4>> boxes;
  for (const auto& c : moved) {
    std::array<int, 4> b{c.x - R, c.y - R, c.x + R, c.y + R};
    bool merged = false;
    for (auto& o : boxes)
      if (b[0] <= o[2] + 1 && o[0] <= b[2] + 1 && b[1] <= o[3] + 1 && o[1] <= b[3] + 1) {
        o = {std::min(o[0], b[0]), std::min(o[1], b[1]), std::max(o[2], b[2]), std::max(o[3], b[3])};
        merged = true;
        break;
      }
    if (!merged) boxes.push_back(b);
  }
  for (const auto& b : boxes) recomputeDanger(b[0], b[1], b[2], b[3]);
}

void BeliefMap::recomputeDanger(int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width() - 1), y1 = std::min(y1, height() - 1);
  if (x0 > x1 || y0 > y1) return;
  // Every intruder within R of the window can influence it: rasterise them into a window grown
  // by R, take the exact distance transform there, and read back the inner window.
  const int R = static_cast<int>(std::ceil(params_.danger_radius));
  const int wx0 = std::max(0, x0 - R), wy0 = std::max(0, y0 - R);
  const int wx1 = std::min(width() - 1, x1 + R), wy1 = std::min(height() - 1, y1 + R);
  std::vector<Cell> sources;
  for (const auto& [id, c] : drawn_)
    if (c.x >= wx0 && c.x <= wx1 && c.y >= wy0 && c.y <= wy1) sources.push_back(c);
  // The exact Euclidean distance transform of the sources in the window. With a few sources the
  // direct minimum over them is cheaper than a transform of the whole window; with many, OpenCV's.
  cv::Mat dist;
  const bool direct = sources.size() <= 12;
  if (!sources.empty() && !direct) {
    cv::Mat src(wy1 - wy0 + 1, wx1 - wx0 + 1, CV_8UC1, cv::Scalar(255));
    for (const auto& c : sources) src.at<std::uint8_t>(c.y - wy0, c.x - wx0) = 0;
    cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  }
  const double R2 = params_.danger_radius * params_.danger_radius;
  auto level = [&](double dt) {
    return static_cast<std::uint8_t>(std::lround(std::max(0.0, 1.0 - dt / params_.danger_radius) * 255.0));
  };
  // The direct method's level of each squared distance below R^2, computed once per radius
  // (the same expressions as per cell, so the same values).
  if (danger_levels_.empty() && R2 > 0) {
    for (int d2 = 0; d2 < R2; ++d2) danger_levels_.push_back(level(std::sqrt(static_cast<float>(d2))));
  }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      std::uint8_t d = 0;
      if (!sources.empty()) {
        if (direct) {
          int best = INT32_MAX;
          for (const auto& c : sources) best = std::min(best, (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y));
          d = best < static_cast<int>(danger_levels_.size()) ? danger_levels_[static_cast<std::size_t>(best)]
                                                             : level(params_.danger_radius);
        } else {
          d = level(dist.at<float>(y - wy0, x - wx0));
        }
      }
      const auto i = danger_.index(x, y);
      if (danger_.at(i) != d) {
        danger_.at(i) = d;
        refreshDanger(i);
      }
    }
}

std::vector<CellChange> BeliefMap::takeChanges() {
  for (const auto& ch : changes_) dirty_.at(ch.cell) = 0;
  std::vector<CellChange> out;
  out.swap(changes_);
  return out;
}

}  // namespace escort

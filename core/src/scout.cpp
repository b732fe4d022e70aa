#include "escort/core/scout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "escort/core/terrain.hpp"

namespace escort {
namespace {

constexpr double kTwoPi = 2 * M_PI;

// Every cell the continuous segment (ax, ay) -> (bx, by) passes, sampled every 0.1 cell.
template <typename F>
bool forSwept(double ax, double ay, double bx, double by, F&& f) {
  const double len = std::hypot(bx - ax, by - ay);
  const int n = std::max(1, static_cast<int>(std::ceil(len / 0.1)));
  Cell last = cellAt(ax, ay);
  for (int i = 1; i <= n; ++i) {
    const Cell c = cellAt(ax + (bx - ax) * i / n, ay + (by - ay) * i / n);
    if (c == last) continue;
    last = c;
    if (!f(c)) return false;
  }
  return true;
}

// A window of the scout's memory as gridAStar() sees it (paper IV.B.5): unknown cells count as
// free, known obstacles and the outside of the window are blocked, and no step cuts a corner.
class MemoryWindow {
 public:
  using CostType = float;
  static constexpr float kInfinity = std::numeric_limits<float>::infinity();

  MemoryWindow(const Grid<std::uint8_t>& memory, const Grid<std::uint8_t>& known, int x0, int y0, int x1, int y1)
      : memory_(memory), known_(known), x0_(x0), y0_(y0), x1_(x1), y1_(y1), w_(x1 - x0 + 1) {}

  bool blocked(int x, int y) const {
    if (x < x0_ || y < y0_ || x > x1_ || y > y1_) return true;
    return known_(x, y) && isObstacle(memory_(x, y));
  }
  std::size_t size() const { return static_cast<std::size_t>(w_) * (y1_ - y0_ + 1); }
  std::uint32_t index(Cell c) const { return static_cast<std::uint32_t>((c.y - y0_) * w_ + (c.x - x0_)); }
  Cell cellOf(std::uint32_t v) const {
    const auto w = static_cast<std::uint32_t>(w_);
    return {static_cast<int>(v % w) + x0_, static_cast<int>(v / w) + y0_};
  }
  float edge(Cell u, int k) const {
    const int vx = u.x + kNeighbourDx[k], vy = u.y + kNeighbourDy[k];
    if (blocked(vx, vy)) return kInfinity;
    if (k < 4) return 1.0f;
    return blocked(vx, u.y) || blocked(u.x, vy) ? kInfinity : 1.41421356f;
  }
  float heuristic(Cell c, Cell goal) const {  // octile distance
    const float dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    return std::max(dx, dy) + 0.41421356f * std::min(dx, dy);
  }
  // A free cell of the window near @p c. Each distance is measured from the latest pick, not from
  // c: a quirk of the original search, kept so that missions replay bit for bit.
  Cell nearFree(Cell c) const {
    int best = 1 << 30;
    for (int y = y0_; y <= y1_; ++y)
      for (int x = x0_; x <= x1_; ++x)
        if (!blocked(x, y)) {
          const int d = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
          if (d < best) best = d, c = {x, y};
        }
    return c;
  }

 private:
  const Grid<std::uint8_t>& memory_;
  const Grid<std::uint8_t>& known_;
  int x0_, y0_, x1_, y1_, w_;
};

}  // namespace

ScoutControllers ScoutControllers::load(const std::string& dir) {
  return {FuzzyController(dir + "/scout_speed.fll"), FuzzyController(dir + "/scout_turn_cf.fll"),
          FuzzyController(dir + "/scout_turn_mc.fll")};
}

double formationAngle(int self_id, double cx, double cy, const std::vector<RobotState>& ring) {
  std::vector<std::pair<double, int>> angles;
  double own = 0;
  for (const auto& r : ring) {
    const double a = std::atan2(r.pose.y - cy, r.pose.x - cx);
    angles.emplace_back(a, r.id);
    if (r.id == self_id) own = a;
  }
  if (angles.size() <= 1) return own;
  std::sort(angles.begin(), angles.end());
  const auto it = std::find_if(angles.begin(), angles.end(), [&](const auto& a) { return a.second == self_id; });
  const std::size_t i = static_cast<std::size_t>(it - angles.begin()), n = angles.size();
  const double prev = angles[(i + n - 1) % n].first, next = angles[(i + 1) % n].first;
  double gap = std::fmod(next - prev + 2 * kTwoPi, kTwoPi);
  if (gap < 1e-9) gap = kTwoPi;  // two scouts: prev == next, go opposite
  return wrapAngle(prev + gap / 2);
}

ScoutBrain::ScoutBrain(int id, Pose initial, const MissionParams& params, int w, int h, ScoutControllers c)
    : id_(id),
      pose_(initial),
      p_(params),
      fz_(std::move(c)),
      sensor_(w, h),
      memory_(w, h, 0),
      known_(w, h, 0),
      known_bits_((static_cast<std::size_t>(w) * h + 63) / 64, 0) {}

void ScoutBrain::sense(const ScoutInputs& in, ScoutOutputs& out) {
  const auto& terrain = *in.terrain;
  const Cell here = cellAt(pose_.x, pose_.y);
  if (!(here == sensed_from_)) {
    sensed_from_ = here;
    sensor_.visit(terrain, here, p_.r_scout, [&](std::size_t i) {  // the memory de-duplicates
      std::uint64_t& word = known_bits_[i >> 6];
      const std::uint64_t bit = std::uint64_t{1} << (i & 63);
      if (word & bit) return;
      word |= bit;
      known_.at(i) = 1;
      memory_.at(i) = terrain.at(i);
      out.patch.cells.push_back(static_cast<std::uint32_t>(i));
      out.patch.values.push_back(terrain.at(i));
    });
  }
  for (const auto& intr : *in.intruders) {
    if (std::hypot(intr.x - pose_.x, intr.y - pose_.y) > p_.r_scout_detect) continue;
    const Cell c = cellAt(intr.x, intr.y);
    if (terrain.inside(c) && lineOfSight(terrain, here, c)) out.sightings.push_back({intr.id, intr.x, intr.y});
  }
}

bool ScoutBrain::stepFree(double nx, double ny) const {
  auto free = [&](Cell c) { return known_.inside(c) && known_[c] && !isObstacle(memory_[c]); };
  return forSwept(pose_.x, pose_.y, nx, ny, free);
}

bool ScoutBrain::wayBlocked(double tx, double ty, double lookahead) const {
  const double dx = tx - pose_.x, dy = ty - pose_.y, d = std::hypot(dx, dy);
  if (d < 0.5) return false;
  const double look = std::min(d, lookahead);
  auto clear = [&](Cell c) { return known_.inside(c) && (!known_[c] || !isObstacle(memory_[c])); };
  return !forSwept(pose_.x, pose_.y, pose_.x + dx / d * look, pose_.y + dy / d * look, clear);
}

bool ScoutBrain::planAround(double gx, double gy) {
  // A* on the scout's own memory (paper IV.B.5), in a window around the scout and its goal:
  // small first, larger when the small one does not reach the goal (a big building).
  for (const auto& [reach, margin] : {std::pair{150.0, 12}, std::pair{150.0, 40}, std::pair{150.0, 100}})
    if (planInWindow(gx, gy, reach, margin)) return true;
  return ao_path_.size() > 1;
}

bool ScoutBrain::planInWindow(double gx, double gy, double reach, int margin) {
  // A far goal is brought to `reach` cells along the straight line; the plan is redone as the
  // scout moves.
  const Cell s = cellAt(pose_.x, pose_.y);
  {
    const double dx = gx - pose_.x, dy = gy - pose_.y, d = std::hypot(dx, dy);
    if (d > reach) gx = pose_.x + dx / d * reach, gy = pose_.y + dy / d * reach;
  }
  Cell g = cellAt(std::clamp(gx, 0.0, memory_.width() - 1.0), std::clamp(gy, 0.0, memory_.height() - 1.0));
  const int x0 = std::max(0, std::min(s.x, g.x) - margin), y0 = std::max(0, std::min(s.y, g.y) - margin);
  const int x1 = std::min(memory_.width() - 1, std::max(s.x, g.x) + margin);
  const int y1 = std::min(memory_.height() - 1, std::max(s.y, g.y) + margin);
  const MemoryWindow window(memory_, known_, x0, y0, x1, y1);
  if (window.blocked(g.x, g.y)) g = window.nearFree(g);  // the goal lies inside an obstacle
  // When the goal cannot be reached: the path to the reached cell nearest to it.
  const AStarOutcome found = gridAStar<AStarTies::LOWER_INDEX_FIRST>(window, s, g, ao_search_);
  tracePath(window, ao_search_, found.nearest, ao_path_);
  return found.reached;
}

ScoutOutputs ScoutBrain::step(const ScoutInputs& in) {
  ScoutOutputs out;
  sense(in, out);
  chooseBehaviour(in.convoy.pose);
  const Point goal = goalPosition(in);
  out.goal_x = goal.x;
  out.goal_y = goal.y;
  enterOrLeaveAvoidance(goal);
  const Point target = ao_ ? avoidanceWaypoint(goal) : goal;
  move(control(in.convoy.pose, target));
  out.state = {id_, pose_, behaviour()};
  return out;
}

void ScoutBrain::chooseBehaviour(const Pose& convoy) {
  // Hysteresis: MC beyond mc_enter d_safety, back to CF only within mc_leave (< mc_enter) d_safety.
  const double ds = p_.dSafety(), dist_c = std::hypot(pose_.x - convoy.x, pose_.y - convoy.y);
  if (mode_ == Behaviour::NONE)
    mode_ = dist_c > p_.mc_enter * ds ? Behaviour::MOVE_TO_CONVOY : Behaviour::CIRCULAR_FORMATION;
  else if (mode_ == Behaviour::CIRCULAR_FORMATION && dist_c > p_.mc_enter * ds)
    mode_ = Behaviour::MOVE_TO_CONVOY;
  else if (mode_ == Behaviour::MOVE_TO_CONVOY && dist_c < p_.mc_leave * ds)
    mode_ = Behaviour::CIRCULAR_FORMATION;
}

ScoutBrain::Point ScoutBrain::goalPosition(const ScoutInputs& in) const {
  const double ds = p_.dSafety();
  const double cx = in.convoy.pose.x, cy = in.convoy.pose.y;
  double goal_angle;
  if (mode_ == Behaviour::CIRCULAR_FORMATION) {  // on the bisector between the ring's neighbours
    std::vector<RobotState> ring;
    for (const auto& s : in.scouts)
      if (s.id != id_ && std::hypot(s.pose.x - cx, s.pose.y - cy) <= p_.mc_enter * ds) ring.push_back(s);
    ring.push_back({id_, pose_, mode_});
    goal_angle = formationAngle(id_, cx, cy, ring);
  } else {  // where the line scout-convoy meets the circle of radius d_safety
    goal_angle = std::atan2(pose_.y - cy, pose_.x - cx);
  }
  return {cx + ds * std::cos(goal_angle), cy + ds * std::sin(goal_angle)};
}

void ScoutBrain::enterOrLeaveAvoidance(Point goal) {
  // Enter when the way is blocked, leave once it has been clear for 3 ticks. Like a bug algorithm,
  // AO is left only once the scout is nearer the goal than where it met the obstacle, or the whole
  // straight way is clear: no ping-pong at a concave building.
  const double goal_dist = std::hypot(goal.x - pose_.x, goal.y - pose_.y);
  const bool blocked = wayBlocked(goal.x, goal.y, p_.ao_lookahead + pose_.v) || stuck_ticks_ > 0;
  if (blocked) {
    ao_clear_ticks_ = 0;
    if (!ao_) ao_ = true, ao_replan_in_ = 0, ao_entry_dist_ = goal_dist;
  } else if (ao_ && ++ao_clear_ticks_ >= 3 &&
             (goal_dist < ao_entry_dist_ - 1.0 || !wayBlocked(goal.x, goal.y, goal_dist))) {
    ao_ = false;
  }
}

ScoutBrain::Point ScoutBrain::avoidanceWaypoint(Point goal) {
  // The plan starts at the scout's cell and is redone every 5 ticks, and whenever the scout is no
  // longer on it.
  const Cell here = cellAt(pose_.x, pose_.y);
  std::size_t at = std::find(ao_path_.begin(), ao_path_.end(), here) - ao_path_.begin();
  if (--ao_replan_in_ <= 0 || at >= ao_path_.size() || stuck_ticks_ > 2) {
    planAround(goal.x, goal.y);
    ao_replan_in_ = 5;
    at = 0;
  }
  // Aim at the farthest of the next waypoints in straight reach through known free cells; the
  // next one always is (A* moves cut no corner).
  auto free = [&](Cell c) { return known_.inside(c) && known_[c] && !isObstacle(memory_[c]); };
  Point target{here.x + 0.5, here.y + 0.5};
  for (std::size_t k = at + 1; k < ao_path_.size() && k <= at + 2 + static_cast<std::size_t>(p_.v_scout); ++k) {
    if (k == at + 1 || forSwept(pose_.x, pose_.y, ao_path_[k].x + 0.5, ao_path_[k].y + 0.5, free))
      target = {ao_path_[k].x + 0.5, ao_path_[k].y + 0.5};
  }
  return target;
}

ScoutBrain::Command ScoutBrain::control(const Pose& convoy, Point target) {
  Command cmd{speedControl(convoy, target), 0};
  if (ao_) {
    // AO follows its A* path by pure pursuit: turn towards the waypoint, drive once aligned.
    const double dx = target.x - pose_.x, dy = target.y - pose_.y;
    const double err = wrapAngle(std::atan2(dy, dx) - pose_.heading);
    cmd.omega = std::clamp(err, -p_.omega_max, p_.omega_max);
    const double align = std::max(0.0, std::cos(err));
    cmd.v = std::min(p_.v_scout, std::hypot(dx, dy)) * align * align;
    prev_theta_.reset();
  } else if (mode_ == Behaviour::MOVE_TO_CONVOY) {
    cmd.omega = moveToConvoyTurn(convoy);
  } else {
    prev_theta_.reset();
    cmd.omega = formationTurn(convoy, target);
  }
  return cmd;
}

double ScoutBrain::speedControl(const Pose& convoy, Point target) {
  // d is signed, the goal's distance along the heading: integral action, no steady lag behind a
  // moving slot.
  const double dx = target.x - pose_.x, dy = target.y - pose_.y, d = std::hypot(dx, dy);
  const double d_along = dx * std::cos(pose_.heading) + dy * std::sin(pose_.heading);
  const double dd = prev_d_ ? d_along - *prev_d_ : 0.0;
  prev_d_ = d_along;
  double v = pose_.v + fz_.speed(d_along / (2 * p_.v_scout), dd / p_.v_scout) * 0.5 * p_.v_scout;
  const double goal_speed = ao_ ? p_.v_scout : convoy.v;
  v = std::clamp(v, 0.0, std::min(p_.v_scout, d + goal_speed));
  const bool near_slot = !ao_ && mode_ == Behaviour::CIRCULAR_FORMATION && d < 2 * p_.v_scout + 2;
  if (!near_slot)  // a unicycle drives towards what is ahead: turn first, then go
    v = std::min(v, p_.v_scout * std::max(0.0, std::cos(wrapAngle(std::atan2(dy, dx) - pose_.heading))));
  return v;
}

double ScoutBrain::moveToConvoyTurn(const Pose& convoy) {
  const double bearing_c = std::atan2(convoy.y - pose_.y, convoy.x - pose_.x);
  const double theta = wrapAngle(bearing_c - pose_.heading);
  const double dtheta = prev_theta_ ? wrapAngle(theta - *prev_theta_) : 0.0;
  prev_theta_ = theta;
  return std::clamp(pose_.omega + fz_.turn_mc(theta / M_PI, dtheta / p_.omega_max) * 0.5 * p_.omega_max, -p_.omega_max,
                    p_.omega_max);
}

double ScoutBrain::formationTurn(const Pose& convoy, Point target) {
  const double dx = target.x - pose_.x, dy = target.y - pose_.y, d = std::hypot(dx, dy);
  const bool convoy_moving = convoy.v > 0.05;
  double ref = std::atan2(dy, dx), lateral = 0;
  if (convoy_moving && d < 2 * p_.v_scout + 2) {
    ref = convoy.heading;  // near the slot: keep pace with the convoy, fix the lateral offset
    lateral = -dx * std::sin(ref) + dy * std::cos(ref);
  }
  const double theta = wrapAngle(pose_.heading - ref);
  return (d < 0.3 && !convoy_moving) ? 0.0 : fz_.turn_cf(theta / (M_PI / 2), lateral / (2 * p_.v_scout)) * p_.omega_max;
}

void ScoutBrain::move(Command cmd) {
  // The whole step if every cell it crosses is known and free, else half of it, a quarter, none.
  Pose next = pose_;
  next.heading = wrapAngle(pose_.heading + cmd.omega);
  next.omega = cmd.omega;
  for (double scale : {1.0, 0.5, 0.25, 0.0}) {
    const double step = cmd.v * scale;
    const double nx = pose_.x + step * std::cos(next.heading), ny = pose_.y + step * std::sin(next.heading);
    if (scale == 0.0 || stepFree(nx, ny)) {
      next.x = scale == 0.0 ? pose_.x : nx;
      next.y = scale == 0.0 ? pose_.y : ny;
      next.v = step;
      break;
    }
  }
  stuck_ticks_ = (cmd.v > 0.05 && next.v < 1e-9) ? stuck_ticks_ + 1 : 0;
  pose_ = next;
}

Pose initialScoutPose(const TerrainMap& map, double sx, double sy, int id, int n) {
  const double a = 2 * M_PI * (id - 1) / std::max(1, n);
  for (double r = 4; r < 60; r += 1) {
    for (double da = 0; da < M_PI; da += 0.2) {
      for (double sgn : {1.0, -1.0}) {
        const double aa = a + sgn * da;
        const double x = sx + r * std::cos(aa), y = sy + r * std::sin(aa);
        const Cell c = cellAt(x, y);
        if (map.cells.inside(c) && !isObstacle(map.cells[c])) return {x, y, aa, 0, 0};
      }
    }
  }
  return {sx, sy, a, 0, 0};
}

}  // namespace escort

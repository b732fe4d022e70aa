#pragma once
/// @file scout.hpp
/// @brief A scout's brain (paper III.C, IV.B): sensing, the three behaviours and the fuzzy
/// controllers, as a pure step function. The same class runs in escort-sim and in escort-scout.
///
/// Behaviours (IV.B.1), with hysteresis so that they do not chatter:
/// - CF circular formation: the goal Rc' lies at d_safety = r_convoy + r_scout from the convoy, on
///   the bisector of the angle between the previous and next neighbour around the convoy. The
///   neighbours are the scouts alive now within mc_enter d_safety of the convoy, ordered by angle,
///   so the ring re-balances by itself when a scout disappears or appears.
/// - MC move to convoy: beyond mc_enter d_safety; back to CF once within mc_leave d_safety. The
///   goal is where the line scout-convoy meets the circle of radius d_safety.
/// - AO avoid obstacle: when a known obstacle lies within ao_lookahead cells on the way to the
///   goal, follow an A* path on the scout's own memory (pure pursuit of its waypoints) until the
///   way has been clear for 3 ticks and the scout is nearer the goal than where it met the
///   obstacle (or the whole straight way is clear), as a bug algorithm leaves a wall.
///
/// Motion: unicycle, speed in [0, v_scout], turn rate in [-omega_max, omega_max]; the speed change
/// and turn rate come from the Takagi-Sugeno controllers of fuzzy.hpp (IV.B.2-4):
/// dv = f(d, dd); omega = f(theta, d_omega) in CF; domega = f(theta, dtheta) in MC. d is signed
/// (the goal's distance along the heading), which gives the speed law integral action: a scout
/// keeps pace with a moving slot without a steady lag. A scout never enters an obstacle cell:
/// every cell its step crosses must be known and free in its memory.
#include <optional>
#include <vector>

#include "escort/core/belief_map.hpp"
#include "escort/core/fuzzy.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/planner.hpp"
#include "escort/core/terrain.hpp"
#include "escort/core/visibility.hpp"

namespace escort {

/// @brief What a scout receives at tick k.
struct ScoutInputs {
  long tick = 0;
  const Grid<std::uint8_t>* terrain = nullptr;            ///< true terrain, the sensors' source
  const std::vector<IntruderState>* intruders = nullptr;  ///< true intruder states at tick k
  RobotState convoy;                                      ///< the convoy at tick k-1
  std::vector<RobotState> scouts;                         ///< alive scouts at tick k-1 (self may be among them)
};

/// @brief What a scout publishes for tick k.
struct ScoutOutputs {
  RobotState state;                         ///< pose and behaviour at tick k
  MapPatch patch;                           ///< cells seen for the first time
  std::vector<IntruderSighting> sightings;  ///< intruders seen within r_scout_detect
  double goal_x = 0, goal_y = 0;            ///< Rc', cells (for monitors and tests)
};

/// @brief The three fuzzy controllers of a scout, loaded from config/fuzzy.
struct ScoutControllers {
  FuzzyController speed;    ///< dv = f(d, dd)
  FuzzyController turn_cf;  ///< omega = f(theta, d_omega)
  FuzzyController turn_mc;  ///< domega = f(theta, dtheta)
  /// @brief Loads the three rule bases from @p dir. @throws ConfigError.
  static ScoutControllers load(const std::string& dir = fuzzyRuleDir());
};

/// @brief The goal angle of circular formation for scout @p self_id: the bisector between its
/// previous and next neighbour (by angle around @p convoy). @p ring holds the participating
/// scouts, self included.
double formationAngle(int self_id, double cx, double cy, const std::vector<RobotState>& ring);

/// @brief One scout.
class ScoutBrain {
 public:
  ScoutBrain(int id, Pose initial, const MissionParams& params, int map_width, int map_height,
             ScoutControllers controllers = ScoutControllers::load());

  /// @brief Senses, chooses a behaviour, runs the controllers and moves one tick.
  ScoutOutputs step(const ScoutInputs& in);

  int id() const { return id_; }
  const Pose& pose() const { return pose_; }
  Behaviour behaviour() const { return ao_ ? Behaviour::AVOID_OBSTACLE : mode_; }
  /// @brief The scout's local map memory: terrain values, and which cells are known.
  const Grid<std::uint8_t>& memory() const { return memory_; }
  const Grid<std::uint8_t>& known() const { return known_; }

 private:
  struct Point {  // cells
    double x, y;
  };
  struct Command {
    double v;      // cells/tick
    double omega;  // radians/tick
  };

  // The parts of a step, in the order of paper IV.B.
  void sense(const ScoutInputs& in, ScoutOutputs& out);
  void chooseBehaviour(const Pose& convoy);                // IV.B.1: CF or MC, with hysteresis
  Point goalPosition(const ScoutInputs& in) const;         // IV.B.1: Rc'
  void enterOrLeaveAvoidance(Point goal);                  // IV.B.5: AO on and off
  Point avoidanceWaypoint(Point goal);                     // IV.B.5: along the A* path
  Command control(const Pose& convoy, Point target);       // IV.B.2-4: the fuzzy controllers
  double speedControl(const Pose& convoy, Point target);   // dv = f(d, dd)
  double moveToConvoyTurn(const Pose& convoy);             // IV.B.4: domega = f(theta, dtheta)
  double formationTurn(const Pose& convoy, Point target);  // IV.B.3: omega = f(theta, d_omega)
  void move(Command cmd);                                  // unicycle, never into an unknown or obstacle cell

  bool wayBlocked(double tx, double ty, double lookahead) const;
  bool planAround(double gx, double gy);
  bool planInWindow(double gx, double gy, double reach, int margin);
  bool stepFree(double nx, double ny) const;

  int id_;
  Pose pose_;
  MissionParams p_;
  ScoutControllers fz_;
  FootprintSensor sensor_;
  Cell sensed_from_{-1, -1};  // the terrain is static: from the same cell nothing new is seen
  Grid<std::uint8_t> memory_, known_;
  // known_ as bits, for sensing: 1/8 of the bytes, so a scout's whole map stays in the L2 cache
  // while it scans its footprint of thousands of cells (most of them known).
  std::vector<std::uint64_t> known_bits_;
  Behaviour mode_ = Behaviour::NONE;
  bool ao_ = false;
  int ao_clear_ticks_ = 0;
  double ao_entry_dist_ = 0;
  std::vector<Cell> ao_path_;
  AStarBuffers<float> ao_search_;  // reused: a fresh window each tick would cost page faults
  int ao_replan_in_ = 0;
  int stuck_ticks_ = 0;
  std::optional<double> prev_d_, prev_theta_;
};

/// @brief Scout @p id's start pose (1-based of @p n): on a small circle around (@p cx, @p cy), on
/// the nearest free cell.
Pose initialScoutPose(const TerrainMap& map, double cx, double cy, int id, int n);
/// @brief Scout @p id's start pose around the convoy's start.
inline Pose initialScoutPose(const TerrainMap& map, int id, int n) {
  return initialScoutPose(map, map.start.x + 0.5, map.start.y + 0.5, id, n);
}

}  // namespace escort

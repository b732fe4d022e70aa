#include "escort/core/mission_params.hpp"

#include <cmath>

namespace escort {

MissionParams missionParams(const Config& c) {
  MissionParams p;
  p.seed = static_cast<std::uint64_t>(c.getInt("mission.seed"));
  p.max_ticks = c.getInt("mission.max_ticks");
  p.scouts = static_cast<int>(c.getInt("mission.scouts"));
  p.goal_tolerance = c.getDouble("mission.goal_tolerance");
  p.v_convoy = c.getDouble("convoy.v_convoy");
  p.r_convoy = c.getDouble("convoy.r_convoy");
  p.convoy_size = static_cast<int>(c.getInt("convoy.size"));
  p.v_scout = c.getDouble("scout.v_scout");
  p.r_scout = c.getDouble("scout.r_scout");
  p.r_scout_detect = c.getDouble("scout.r_scout_detect");
  p.omega_max = c.getDouble("scout.omega_max");
  p.mc_enter = c.getDouble("scout.mc_enter");
  p.mc_leave = std::min(c.getDouble("scout.mc_leave"), p.mc_enter);
  p.ao_lookahead = c.getDouble("scout.ao_lookahead");
  p.intruders = static_cast<int>(c.getInt("intruders.count"));
  p.r_I = c.getDouble("intruders.r_I");
  p.v_I = c.getDouble("intruders.v_I");
  p.wander_turn = c.getDouble("intruders.wander_turn");
  p.belief.unknown = unknownPolicyFrom(c.getString("planner.unknown"));
  p.belief.danger_model = dangerModelFrom(c.getString("planner.danger_model"));
  p.belief.danger_radius = c.getDouble("planner.danger_radius");
  p.belief.danger_hysteresis = static_cast<int>(c.getInt("planner.danger_hysteresis"));
  p.belief.intruder_memory = c.getInt("planner.intruder_memory");
  p.belief.inflation = p.convoy_size;
  p.belief.weights = {c.getDouble("weights.distance"), c.getDouble("weights.gradient"),
                      c.getDouble("weights.distance_transform"), c.getDouble("weights.traversability")};
  return p;
}

const char* toString(Behaviour b) {
  switch (b) {
    case Behaviour::CIRCULAR_FORMATION:
      return "CF";
    case Behaviour::MOVE_TO_CONVOY:
      return "MC";
    case Behaviour::AVOID_OBSTACLE:
      return "AO";
    case Behaviour::FOLLOW_PLAN:
      return "follow_plan";
    case Behaviour::STOPPED:
      return "stopped";
    case Behaviour::NONE:
      break;
  }
  return "none";
}

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a <= 0) a += 2 * M_PI;
  return a - M_PI;
}

}  // namespace escort

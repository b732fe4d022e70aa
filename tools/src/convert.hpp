#pragma once
/// @file convert.hpp
/// @brief The tools' adapter: IDL samples to JSON (escort-spy echo) and back.
#include <nlohmann/json.hpp>

#include "escort/msg/escort.h"

namespace escort::tools {

nlohmann::ordered_json toJson(const msg::Clock& m);
nlohmann::ordered_json toJson(const msg::Intruders& m);
nlohmann::ordered_json toJson(const msg::TerrainTile& m);  ///< header only, plus the cell count
nlohmann::ordered_json toJson(const msg::RobotPose& m);
nlohmann::ordered_json toJson(const msg::TeamPoses& m);
nlohmann::ordered_json toJson(const msg::Report& m);  ///< header, cell count and the sightings
nlohmann::ordered_json toJson(const msg::Plan& m);    ///< header, length and first waypoints
nlohmann::ordered_json toJson(const msg::Params& m);
nlohmann::ordered_json toJson(const msg::Status& m);
/// the digest and every key with its value (a number or boolean when the text is one)
nlohmann::ordered_json toJson(const msg::MissionConfig& m);
nlohmann::ordered_json toJson(const msg::BeliefTile& m);  ///< header and the known-cell count
nlohmann::ordered_json toJson(const msg::RobotRejections& m);

}  // namespace escort::tools

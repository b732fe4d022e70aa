#pragma once
/// @file view_draw.hpp
/// @brief escort-view's frame: a status bar over the mission's picture (core/render.hpp's colours:
/// convoy blue, scouts green with their sensor circles, intruders red, the path driven blue, the
/// plan red), optionally dimmed where the team has not sensed and tinted by the danger layer.
#include <opencv2/core.hpp>

#include "escort/core/mission_params.hpp"
#include "view_state.hpp"

namespace escort::tools::view {

/// @brief Height of the status bar above the map (pixels).
inline constexpr int kBarHeight = 48;
/// @brief Smallest frame width (pixels), so that the status bar has room on narrow maps.
inline constexpr int kMinWidth = 440;

/// @brief What the frame shows.
struct DrawOptions {
  bool known_overlay = false;     ///< dim cells no report has sensed yet (key k)
  bool danger = false;            ///< tint cells near sighted intruders (key d)
  int scale = 1;                  ///< pixels per cell
  bool convoy_at_status = false;  ///< the convoy where escort/status puts it, its path up to that tick
  MissionParams params;           ///< sensor ranges, danger radius, intruder memory
};

/// @brief The frame (BGR, 8 bits a channel): the status bar, then the map scaled by o.scale with
/// cell (x, y) at pixels [x * scale, (x + 1) * scale) x [kBarHeight + y * scale, ...).
cv::Mat drawFrame(const ViewState& s, const DrawOptions& o);

/// @brief The status bar's first line, e.g. "tick 120 running, convoy (121.5, 40.2), 880 cells to goal".
std::string statusText(const ViewState& s);

}  // namespace escort::tools::view

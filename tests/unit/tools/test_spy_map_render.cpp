// escort-spy map's picture (tools/src/spy_map_render.hpp): where the robots land, what ASCII shows.
#include <gtest/gtest.h>

#include "spy_map_render.hpp"

using escort::tools::spy::fitCamera;
using escort::tools::spy::MapCamera;
using escort::tools::spy::MapView;
using escort::tools::spy::renderMap;

namespace {

MapView smallMap() {
  MapView v;
  v.width = 40;
  v.height = 20;
  v.terrain.assign(800, 100);
  v.known.assign(800, 0);
  for (int x = 0; x < 40; ++x) v.terrain[10 * 40 + x] = 0;                 // a wall across row 10
  for (int i = 0; i < 440; ++i) v.known[static_cast<std::size_t>(i)] = 1;  // rows 0-10 are known
  v.robots = {{0, true, 20.5, 5.5}, {7, false, 5.5, 15.5}};
  return v;
}

}  // namespace

TEST(SpyMapRender, placesTheConvoyAndScoutsWhereTheyAre) {
  const auto v = smallMap();
  MapCamera cam{20, 10, 1};  // 40 x 20 cells in 40 columns x 10 rows
  const auto lines = renderMap(v, cam, 40, 10, false);
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_EQ(lines[2][20], 'C');  // y 5 -> pixel row 5 -> character row 2
  EXPECT_EQ(lines[7][5], '7');
  EXPECT_EQ(lines[5][0], '#');  // the known wall of row 10: character row 5
}

TEST(SpyMapRender, showsKnownTerrainAndLeavesTheUnknownBlank) {
  auto v = smallMap();
  v.robots.clear();
  const auto lines = renderMap(v, MapCamera{20, 10, 1}, 40, 10, false);
  EXPECT_EQ(lines[0], std::string(40, ':'));
  EXPECT_EQ(lines[9], std::string(40, ' '));
}

TEST(SpyMapRender, colourLinesUseHalfBlocksAndTheirGlyphs) {
  const auto v = smallMap();
  const auto lines = renderMap(v, MapCamera{20, 10, 1}, 40, 10, true);
  EXPECT_NE(lines[0].find("\u2580"), std::string::npos);
  EXPECT_NE(lines[2].find('C'), std::string::npos);
}

TEST(SpyMapRender, fitCameraShowsTheWholeMap) {
  MapView v;
  v.width = 250;
  v.height = 8000;
  const auto c = fitCamera(v, 120, 39);
  EXPECT_GE(c.scale * 120, 250);
  EXPECT_GE(c.scale * 2 * 39, 8000);
  EXPECT_DOUBLE_EQ(c.cy, 4000);
}

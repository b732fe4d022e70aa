#include <gtest/gtest.h>

#include "escort/core/map_generator.hpp"
#include "escort/core/render.hpp"

using namespace escort;

TEST(Render, marksStartAndGoal) {
  const auto m = generateMap({});
  const auto rgb = renderMap(m);
  ASSERT_EQ(rgb.width(), m.width());
  EXPECT_EQ(rgb[m.start], 0x1FA83Cu);
  EXPECT_EQ(rgb[m.goal], 0xD42A2Au);
}

TEST(Render, missionPictureDrawsTheConvoyBlue) {
  Config c;
  c.set("mission.scouts=2");
  MissionRunner mission(c);
  for (int t = 0; t < 20; ++t) mission.step();
  const auto pic = pictureOf(mission);
  const auto rgb = renderMission(pic);
  EXPECT_EQ(rgb[cellAt(pic.convoy.x, pic.convoy.y)], 0x1E5AE6u);
}

// escort-spy's --filter expressions (tools/src/spy_filter.hpp): what they select, and where a bad
// one is reported.
#include <gtest/gtest.h>

#include "spy_filter.hpp"

using escort::tools::spy::Filter;
using escort::tools::spy::FilterError;
using escort::tools::spy::lookupField;
using Json = nlohmann::ordered_json;

namespace {

const Json kPose = Json::parse(
    R"({"robot_id":3,"role":"scout","tick":120,"x":10.5,"y":-2,"behaviour":"MC",
        "pose":{"x":4.25,"behaviour":"CF"},"poses":[{"robot_id":0},{"robot_id":7}],
        "weights.distance":1.5,"finished":false})");

bool sel(const std::string& e) { return Filter::parse(e).matches(kPose); }

std::size_t errorAt(const std::string& e) {
  try {
    Filter::parse(e);
  } catch (const FilterError& err) {
    return err.position();
  }
  ADD_FAILURE() << "'" << e << "' parsed";
  return 9999;
}

}  // namespace

TEST(SpyFilter, comparesNumbersAndStrings) {
  EXPECT_TRUE(sel(R"(robot_id == 3 && behaviour == "MC")"));
  EXPECT_FALSE(sel(R"(robot_id == 3 && behaviour == "CF")"));
  EXPECT_TRUE(sel("x > 10 && x <= 10.5 && y < -1.5 && y >= -2"));
  EXPECT_TRUE(sel("robot_id != 4"));
  EXPECT_TRUE(sel(R"(role == 'scout')"));
  EXPECT_TRUE(sel(R"(behaviour < "MD")"));
  EXPECT_FALSE(sel("tick == 121"));
}

TEST(SpyFilter, combinesWithPrecedenceAndParentheses) {
  EXPECT_TRUE(sel("robot_id == 9 || robot_id == 3 && tick == 120"));  // && binds tighter
  EXPECT_FALSE(sel("(robot_id == 9 || robot_id == 3) && tick == 7"));
  EXPECT_TRUE(sel("!(robot_id == 9) && !finished"));
  EXPECT_TRUE(sel("((((tick > 100))))"));
}

TEST(SpyFilter, readsNestedFieldsArraysAndDottedKeys) {
  EXPECT_TRUE(sel(R"(pose.x == 4.25 && pose.behaviour == "CF")"));
  EXPECT_TRUE(sel("poses.1.robot_id == 7"));
  EXPECT_TRUE(sel("weights.distance == 1.5"));
  EXPECT_EQ(lookupField(kPose, "poses.0.robot_id"), Json(0));
  EXPECT_TRUE(lookupField(kPose, "poses.5.robot_id").is_null());
}

TEST(SpyFilter, missingFieldsAndMixedTypesAreFalse) {
  EXPECT_FALSE(sel("nosuch == 3"));
  EXPECT_TRUE(sel("nosuch == null"));
  EXPECT_FALSE(sel(R"(robot_id == "3")"));
  EXPECT_FALSE(sel(R"(robot_id < "a")"));
  EXPECT_FALSE(sel("nosuch"));
  EXPECT_TRUE(sel("robot_id"));
}

TEST(SpyFilter, reportsWhereABadExpressionFails) {
  EXPECT_EQ(errorAt("robot_id == "), 12u);    // nothing after the operator
  EXPECT_EQ(errorAt("robot_id = 3"), 9u);     // a single '='
  EXPECT_EQ(errorAt("(robot_id == 3"), 14u);  // no ')'
  EXPECT_EQ(errorAt("robot_id == 3 &&"), 16u);
  EXPECT_EQ(errorAt(R"(behaviour == "MC)"), 13u);  // unterminated string
  EXPECT_EQ(errorAt("tick == 3 4"), 10u);
  EXPECT_EQ(errorAt("1 < tick < 3"), 9u);  // comparisons do not chain
  EXPECT_EQ(errorAt(""), 0u);
  EXPECT_EQ(errorAt("x == 3abc"), 6u);
}

// The tools' one table of topics (tools/src/topic_table.hpp) against the wire contract: every topic
// name of escort::wire::topic (what the programs write and read) is in it, with its IDL struct, its
// QoS profiles, and a converter that decodes a sample of its type.
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "topic_table.hpp"

namespace xml = eprosima::fastrtps::xmlparser;
using escort::tools::topicTable;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The names of escort::wire::topic's constants, read from the header the programs include.
std::set<std::string> wireTopicNames() {
  const auto text = readFile(ESCORT_SOURCE_DIR "/idl/wire/include/escort/wire/dds.hpp");
  const auto begin = text.find("namespace topic {");
  const auto end = text.find("}  // namespace topic", begin);
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  const std::string block = text.substr(begin, end - begin);
  const std::regex name(R"re(constexpr const char\* k\w+ = "([^"]+)")re");
  std::set<std::string> names;
  for (std::sregex_iterator it(block.begin(), block.end(), name), stop; it != stop; ++it) names.insert((*it)[1]);
  return names;
}

template <class PST>
escort::tools::CdrBytes cdrOfDefault() {
  PST type;
  typename PST::type sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

// A default sample of each IDL type that is some topic's, by registered name.
std::map<std::string, std::function<escort::tools::CdrBytes()>> examples() {
  namespace m = escort::msg;
  std::map<std::string, std::function<escort::tools::CdrBytes()>> e;
  auto add = [&e](auto pst, std::function<escort::tools::CdrBytes()> f) { e[pst.getName()] = std::move(f); };
  add(m::ClockPubSubType(), cdrOfDefault<m::ClockPubSubType>);
  add(m::TerrainTilePubSubType(), cdrOfDefault<m::TerrainTilePubSubType>);
  add(m::IntrudersPubSubType(), cdrOfDefault<m::IntrudersPubSubType>);
  add(m::RobotPosePubSubType(), cdrOfDefault<m::RobotPosePubSubType>);
  add(m::ReportPubSubType(), cdrOfDefault<m::ReportPubSubType>);
  add(m::TeamPosesPubSubType(), cdrOfDefault<m::TeamPosesPubSubType>);
  add(m::PlanPubSubType(), cdrOfDefault<m::PlanPubSubType>);
  add(m::ParamsPubSubType(), cdrOfDefault<m::ParamsPubSubType>);
  add(m::StatusPubSubType(), cdrOfDefault<m::StatusPubSubType>);
  add(m::MissionConfigPubSubType(), cdrOfDefault<m::MissionConfigPubSubType>);
  add(m::BeliefTilePubSubType(), cdrOfDefault<m::BeliefTilePubSubType>);
  add(m::RobotRejectionsPubSubType(), cdrOfDefault<m::RobotRejectionsPubSubType>);
  return e;
}

}  // namespace

TEST(TopicTable, holdsEveryTopicOfTheWireContractAndNoOther) {
  const auto wire = wireTopicNames();
  ASSERT_GE(wire.size(), 12u);  // the parse found the constants
  std::set<std::string> table;
  for (const auto& e : topicTable()) EXPECT_TRUE(table.insert(e.name).second) << "twice: " << e.name;
  for (const auto& n : wire) EXPECT_TRUE(table.count(n)) << n << " (escort::wire::topic) is not in the tools' table";
  for (const auto& n : table) EXPECT_TRUE(wire.count(n)) << n << " is in the table but not in escort::wire::topic";
  for (const char* n : {"escort/mission", "escort/belief", "escort/belief_record"}) EXPECT_TRUE(table.count(n)) << n;
}

TEST(TopicTable, namesTypesAndProfilesMatchTheIdlAndTheQosFile) {
  const auto idl = readFile(ESCORT_SOURCE_DIR "/idl/escort.idl");
  ASSERT_EQ(xml::XMLProfileManager::loadXMLFile(ESCORT_SOURCE_DIR "/config/escort_qos.xml"), xml::XMLP_ret::XML_OK);
  for (const auto& e : topicTable()) {
    EXPECT_EQ("escort/" + e.short_name, e.name);
    EXPECT_EQ(e.type_name, "escort::msg::" + e.idl_type) << e.name;
    EXPECT_TRUE(std::regex_search(idl, std::regex("struct " + e.idl_type + " \\{"))) << e.idl_type << " not in the IDL";
    eprosima::fastrtps::PublisherAttributes w;
    eprosima::fastrtps::SubscriberAttributes r;
    EXPECT_EQ(xml::XMLProfileManager::fillPublisherAttributes(e.qos_profile, w, false), xml::XMLP_ret::XML_OK)
        << "no data_writer profile " << e.qos_profile;
    EXPECT_EQ(xml::XMLProfileManager::fillSubscriberAttributes(e.qos_profile, r, false), xml::XMLP_ret::XML_OK)
        << "no data_reader profile " << e.qos_profile;
  }
}

TEST(TopicTable, everyConverterDecodesASampleOfItsTypeAndRejectsGarbage) {
  const auto ex = examples();
  for (const auto& e : topicTable()) {
    const auto it = ex.find(e.type_name);
    ASSERT_NE(it, ex.end()) << "no example of " << e.type_name << " (" << e.name << "): add it to examples()";
    const auto cdr = it->second();
    EXPECT_TRUE(e.decodes(cdr)) << e.name;
    const auto j = e.to_json(cdr);
    ASSERT_TRUE(j.has_value()) << e.name;
    EXPECT_TRUE(j->is_object()) << e.name;
    EXPECT_FALSE(e.decodes({0, 1})) << e.name;  // shorter than the encapsulation header
    EXPECT_FALSE(e.to_json({0, 1}).has_value()) << e.name;
  }
}

TEST(TopicTable, resolvesShortAndFullNamesAndListsTheTopicsOtherwise) {
  EXPECT_EQ(escort::tools::topicEntry("mission").name, "escort/mission");
  EXPECT_EQ(escort::tools::topicEntry("escort/belief_record").type_name, "escort::msg::BeliefTile");
  EXPECT_EQ(escort::tools::findTopic("nosuch"), nullptr);
  try {
    escort::tools::topicEntry("nosuch");
    FAIL() << "no throw";
  } catch (const escort::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("belief_record"), std::string::npos) << e.what();
  }
  // record's default: every topic but escort/intruders (play makes it from the clock).
  for (const auto& e : topicTable()) EXPECT_EQ(e.recorded_by_default, e.name != "escort/intruders") << e.name;
}

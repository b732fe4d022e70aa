// config/escort_qos.xml: the writer settings whose loss would go unnoticed by the process tests
// (they change memory and failure modes, not results).
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

namespace xml = eprosima::fastrtps::xmlparser;

namespace {
eprosima::fastrtps::PublisherAttributes writerProfile(const std::string& topic) {
  static const bool loaded = xml::XMLProfileManager::loadXMLFile(ESCORT_QOS_FILE_FOR_TESTS) == xml::XMLP_ret::XML_OK;
  EXPECT_TRUE(loaded) << ESCORT_QOS_FILE_FOR_TESTS;
  eprosima::fastrtps::PublisherAttributes atts;
  EXPECT_EQ(xml::XMLProfileManager::fillPublisherAttributes(topic, atts), xml::XMLP_ret::XML_OK) << topic;
  return atts;
}
}  // namespace

// A Fast DDS writer defaults to transient local, and a transient-local keep-all writer keeps every
// sample it wrote: each scout held all its reports (memory +0.7 KB a tick).
TEST(QosProfiles, reportsAreVolatileKeepAll) {
  const auto w = writerProfile("escort/report");
  EXPECT_EQ(w.qos.m_durability.kind, eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.topic.historyQos.kind, eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.qos.m_reliability.kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
}

// Without positive ACKs Fast DDS 2.9 aborts (assertion) when a write's delivery outlasts the keep
// duration (200 ms killed the world once); longer than a few seconds keeps heartbeats flowing into
// just-killed peers (10 s lost the convoy after kills).
TEST(QosProfiles, clockKeepDurationIsAFewSeconds) {
  const auto w = writerProfile("escort/clock");
  ASSERT_TRUE(w.qos.m_disablePositiveACKs.enabled);
  EXPECT_GE(w.qos.m_disablePositiveACKs.duration.seconds, 2);
  EXPECT_LE(w.qos.m_disablePositiveACKs.duration.seconds, 5);
}

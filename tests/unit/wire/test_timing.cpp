// escort/wire/timing.hpp against config/escort_qos.xml: the code's copy of each DDS timing equals
// the profile's, so that changing either alone fails here rather than as a flaky process test.
#include <fastrtps/attributes/ParticipantAttributes.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "escort/wire/timing.hpp"

namespace xml = eprosima::fastrtps::xmlparser;
namespace timing = escort::wire::timing;
using std::chrono::milliseconds;

namespace {

void loadProfiles() {
  static const bool loaded = xml::XMLProfileManager::loadXMLFile(ESCORT_QOS_FILE_FOR_TESTS) == xml::XMLP_ret::XML_OK;
  ASSERT_TRUE(loaded) << ESCORT_QOS_FILE_FOR_TESTS;
}

milliseconds ms(const eprosima::fastrtps::Duration_t& d) {
  return std::chrono::duration_cast<milliseconds>(std::chrono::nanoseconds(d.to_ns()));
}

}  // namespace

TEST(Timing, participantLeaseAndAnnouncementMatchTheProfiles) {
  loadProfiles();
  for (const std::string profile : {"escort_participant", "escort_participant_udp"}) {
    eprosima::fastrtps::ParticipantAttributes atts;
    ASSERT_EQ(xml::XMLProfileManager::fillParticipantAttributes(profile, atts), xml::XMLP_ret::XML_OK) << profile;
    const auto& discovery = atts.rtps.builtin.discovery_config;
    EXPECT_EQ(ms(discovery.leaseDuration), timing::kParticipantLease) << profile;
    EXPECT_EQ(ms(discovery.leaseDuration_announcementperiod), timing::kLeaseAnnouncement) << profile;
  }
}

TEST(Timing, poseLivelinessAndDeadlineMatchTheProfiles) {
  loadProfiles();
  eprosima::fastrtps::PublisherAttributes w;
  ASSERT_EQ(xml::XMLProfileManager::fillPublisherAttributes("escort/pose", w), xml::XMLP_ret::XML_OK);
  EXPECT_EQ(w.qos.m_liveliness.kind, eprosima::fastdds::dds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(ms(w.qos.m_liveliness.lease_duration), timing::kPoseLiveliness);
  EXPECT_EQ(ms(w.qos.m_deadline.period), timing::kPoseDeadline);
  // The reader's must be the same: a reader asking for a shorter lease or deadline does not match.
  eprosima::fastrtps::SubscriberAttributes r;
  ASSERT_EQ(xml::XMLProfileManager::fillSubscriberAttributes("escort/pose", r), xml::XMLP_ret::XML_OK);
  EXPECT_EQ(r.qos.m_liveliness.kind, eprosima::fastdds::dds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(ms(r.qos.m_liveliness.lease_duration), timing::kPoseLiveliness);
  EXPECT_EQ(ms(r.qos.m_deadline.period), timing::kPoseDeadline);
}

TEST(Timing, clockKeepDurationMatchesTheProfile) {
  loadProfiles();
  eprosima::fastrtps::PublisherAttributes w;
  ASSERT_EQ(xml::XMLProfileManager::fillPublisherAttributes("escort/clock", w), xml::XMLP_ret::XML_OK);
  ASSERT_TRUE(w.qos.m_disablePositiveACKs.enabled);
  EXPECT_EQ(ms(w.qos.m_disablePositiveACKs.duration), timing::kClockKeepDuration);
}

TEST(PauseGauge, countsOnlyAGapLongerThanSelfPause) {
  timing::PauseGauge gauge;
  const timing::PauseGauge::Clock::time_point t0{std::chrono::seconds(100)};
  EXPECT_EQ(gauge.stopped(t0).count(), 0);  // the first turn has nothing to compare with
  EXPECT_EQ(gauge.stopped(t0 + milliseconds(100)).count(), 0);
  EXPECT_EQ(gauge.stopped(t0 + milliseconds(100) + timing::kSelfPause).count(), 0);  // at the bound: a slow turn
  EXPECT_EQ(gauge.stopped(t0 + milliseconds(12'100) + timing::kSelfPause), milliseconds(12'000));
  EXPECT_EQ(gauge.stopped(t0 + milliseconds(12'200) + timing::kSelfPause).count(), 0);  // measured from the last turn
}

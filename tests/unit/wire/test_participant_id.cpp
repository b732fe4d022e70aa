// pickParticipantId: a new participant's id skips ids whose ports a socket holds or whose Fast DDS
// shared-memory port file exists (what a SIGKILLed participant leaves), so that a restarted robot
// does not inherit a dead one's ports.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "escort/wire/dds.hpp"

namespace {

// A domain no test of escort uses, so that no live participant holds its ports, and low enough that
// its ports (32400-32649) lie below Linux's ephemeral range (32768-60999), where any process's
// sockets could hold one.
constexpr int kDomain = 100;

unsigned metaPort(const eprosima::fastrtps::rtps::PortParameters& p, int id) {
  return p.portBase + p.domainIDGain * kDomain + p.offsetd1 + p.participantIDGain * id;
}
unsigned userPort(const eprosima::fastrtps::rtps::PortParameters& p, int id) {
  return p.portBase + p.domainIDGain * kDomain + p.offsetd3 + p.participantIDGain * id;
}

struct BoundPort {
  int fd = -1;
  explicit BoundPort(unsigned port) {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) ::close(fd), fd = -1;
  }
  ~BoundPort() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

TEST(ParticipantId, startsFromTheSeed) {
  const eprosima::fastrtps::rtps::PortParameters p;
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 17), 17);
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 120 + 17), 17);  // ids 0..119
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 119), 119);
}

TEST(ParticipantId, skipsIdsWhosePortsAreBound) {
  const eprosima::fastrtps::rtps::PortParameters p;
  BoundPort meta(metaPort(p, 30)), user(userPort(p, 31));
  ASSERT_GE(meta.fd, 0);
  ASSERT_GE(user.fd, 0);
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 30), 32);
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 31), 32);
}

TEST(ParticipantId, skipsTheIdOfAKilledParticipant) {
  const eprosima::fastrtps::rtps::PortParameters p;
  const std::string file = "/dev/shm/fastrtps_port" + std::to_string(metaPort(p, 40));
  std::ofstream(file) << "";
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 40), 41);
  std::filesystem::remove(file);
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 40), 40);
}

TEST(ParticipantId, wrapsAroundAndKeepsPortsInTheDomainsRange) {
  const eprosima::fastrtps::rtps::PortParameters p;
  BoundPort last(metaPort(p, 119));
  ASSERT_GE(last.fd, 0);
  EXPECT_EQ(escort::wire::pickParticipantId(kDomain, p, 119), 0);
  // Domain 232: ids past 62 would need ports above 65535.
  const int id = escort::wire::pickParticipantId(232, p, 100);
  EXPECT_GE(id, 0);
  EXPECT_LE(p.portBase + p.domainIDGain * 232u + p.offsetd3 + p.participantIDGain * static_cast<unsigned>(id), 65535u);
}

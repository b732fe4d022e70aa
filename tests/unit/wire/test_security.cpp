// DDS Security's robot-id binding (issue 17): Fast DDS derives a secure participant's GUID prefix
// from its certificate's subject, and mayBeRobot() recomputes that prefix for every robot identity.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"

namespace wire = escort::wire;

TEST(Security, aScoutsCertificateMakesItThatRobotAndNoOther) {
  const auto dir = std::filesystem::temp_directory_path() / ("escort-test-security-" + std::to_string(::getpid()));
  const std::string pki = std::string(ESCORT_SOURCE_DIR) + "/scripts/escort-pki init " + dir.string() + " --scouts 2";
  ASSERT_EQ(std::system((pki + " >/dev/null").c_str()), 0);
  ::setenv("ESCORT_QOS_FILE", ESCORT_QOS_FILE_FOR_TESTS, 1);
  eprosima::fastrtps::rtps::GuidPrefix_t any;
  EXPECT_TRUE(wire::mayBeRobot(2, any));  // without security: any participant may be any robot

  wire::enableSecurity(dir.string(), "scout-1");
  {
    wire::Participant p(166, "test-security");
    const auto prefix = p.get()->guid().guidPrefix;
    EXPECT_TRUE(wire::mayBeRobot(1, prefix));
    EXPECT_FALSE(wire::mayBeRobot(2, prefix));
    EXPECT_FALSE(wire::mayBeRobot(0, prefix));  // nor the convoy
    EXPECT_FALSE(wire::mayBeRobot(65, prefix));
  }
  EXPECT_FALSE(wire::mayBeRobot(1, any));
  std::filesystem::remove_all(dir);
}

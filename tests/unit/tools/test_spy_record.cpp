// escort-spy's recordings: the SQLite layout written and read back, files that are not recordings,
// and the raw type that carries CDR bytes untouched (same bytes, same key as the generated type).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "spy_record.hpp"
#include "spy_record_db.hpp"
#include "spy_record_raw.hpp"

namespace fs = std::filesystem;
using escort::tools::rec::MessageRow;
using escort::tools::rec::RawType;
using escort::tools::rec::RecordingReader;
using escort::tools::rec::RecordingWriter;

namespace {

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("escort-test-" + std::to_string(getpid()) + "-" + name);
}

template <class PST>
std::vector<std::uint8_t> cdrOf(typename PST::type sample) {
  PST type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

}  // namespace

TEST(SpyRecording, writesAndReadsMessagesInReceptionOrder) {
  const auto file = tempFile("a.db");
  {
    RecordingWriter w(file, true);
    const auto clock = w.addTopic({0, "escort/clock", "escort::msg::Clock", "[]", "module escort {};"});
    const auto status = w.addTopic({0, "escort/status", "escort::msg::Status", "[]", "module escort {};"});
    w.setQos(status, R"([{"durability":"transient_local"}])");
    w.append({{clock, 20, 19, "w1", 2, {1, 2, 3}}, {status, 10, 9, "w2", 1, {4, 5}}});
  }
  RecordingReader r(file);
  const auto topics = r.topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[1].name, "escort/status");
  EXPECT_EQ(topics[1].qos, R"([{"durability":"transient_local"}])");
  EXPECT_EQ(topics[0].idl, "module escort {};");
  std::vector<MessageRow> rows;
  EXPECT_EQ(r.forEach(std::nullopt, [&](const MessageRow& m) { return rows.push_back(m), true; }), 2u);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].timestamp_ns, 10);  // reception order, not insertion order
  EXPECT_EQ(rows[0].writer, "w2");
  EXPECT_EQ(rows[1].seq, 2u);
  EXPECT_EQ(rows[1].data, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(r.forEach(topics[0].id, [](const MessageRow&) { return false; }), 1u);  // one topic, stops at once
  fs::remove(file);
}

TEST(SpyRecording, refusesAnExistingFileAndFilesThatAreNotRecordings) {
  const auto file = tempFile("b.db");
  { RecordingWriter w(file, true); }
  EXPECT_THROW(RecordingWriter(file, false), escort::UsageError);
  EXPECT_THROW(RecordingReader(tempFile("missing.db")), escort::UsageError);
  const auto text = tempFile("c.txt");
  std::ofstream(text) << "not a database\n";
  EXPECT_THROW(RecordingReader{text}, escort::UsageError);
  EXPECT_THROW(escort::tools::rec::readRecording(file, "escort/status", [](const auto&) { return true; }),
               escort::UsageError);  // a recording without that topic
  EXPECT_THROW(escort::tools::rec::missionTopic("nosuch"), escort::UsageError);
  EXPECT_EQ(escort::tools::rec::missionTopic("pose"), "escort/pose");
  fs::remove(file);
  fs::remove(text);
}

TEST(SpyRawType, carriesTheBytesAndTheKeyOfTheGeneratedType) {
  escort::msg::RobotPose pose;
  pose.robot_id(7);
  pose.x(12.5);
  const auto bytes = cdrOf<escort::msg::RobotPosePubSubType>(pose);
  RawType<escort::msg::RobotPosePubSubType> raw;
  escort::msg::RobotPosePubSubType real;
  EXPECT_STREQ(raw.getName(), real.getName());
  EXPECT_TRUE(raw.m_isGetKeyDefined);

  escort::tools::rec::RawSample s{bytes};
  eprosima::fastrtps::rtps::SerializedPayload_t payload(raw.getSerializedSizeProvider(&s)());
  ASSERT_TRUE(raw.serialize(&s, &payload));
  escort::tools::rec::RawSample back;
  ASSERT_TRUE(raw.deserialize(&payload, &back));
  EXPECT_EQ(back.bytes, bytes);

  eprosima::fastrtps::rtps::InstanceHandle_t from_raw, from_real;
  ASSERT_TRUE(raw.getKey(&s, &from_raw));
  ASSERT_TRUE(real.getKey(&pose, &from_real));
  EXPECT_EQ(from_raw, from_real);

  escort::msg::RobotPose decoded;
  ASSERT_TRUE(escort::tools::rec::decodeCdr(real, bytes, decoded));
  EXPECT_EQ(decoded, pose);
  EXPECT_FALSE(escort::tools::rec::decodeCdr(real, {0, 1, 0}, decoded));  // shorter than the header
}

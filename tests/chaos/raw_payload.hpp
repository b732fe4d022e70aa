#pragma once
/// @file raw_payload.hpp
/// @brief A TopicDataType that sends bytes as they are, under the type name of one of escort's IDL
/// types: how an outsider (another DDS implementation, a fuzzer) writes malformed CDR that escort's
/// readers match and try to decode. Shared by escort-rogue and test_validate.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cstdint>
#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <string>
#include <vector>

namespace escort::chaos {

/// @brief One raw sample: the whole serialized payload, its 4-byte encapsulation header first.
struct RawPayload {
  std::vector<char> bytes;
};

/// @brief Sends RawPayload samples as type @p type_name. Keyed types take the key hash from the
/// 4 bytes after the header (a leading `@key long` field, as RobotPose, TerrainTile and Report have),
/// as Fast DDS computes it for a key of at most 16 bytes: big-endian, zero-padded.
class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawPayloadType(const std::string& type_name, bool keyed) {
    setName(type_name.c_str());
    m_typeSize = 4 + (4u << 20);  // up to 4 MB, large enough for any attack
    m_isGetKeyDefined = keyed;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& raw = static_cast<RawPayload*>(data)->bytes;
    if (raw.size() < 4 || raw.size() > payload->max_size) return false;
    std::memcpy(payload->data, raw.data(), raw.size());
    payload->length = static_cast<std::uint32_t>(raw.size());
    payload->encapsulation = raw[1] == 0 ? CDR_BE : CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto& raw = static_cast<RawPayload*>(data)->bytes;
    raw.assign(reinterpret_cast<char*>(payload->data), reinterpret_cast<char*>(payload->data) + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<RawPayload*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawPayload(); }
  void deleteData(void* data) override { delete static_cast<RawPayload*>(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool /*force_md5*/) override {
    if (!m_isGetKeyDefined) return false;
    const auto& raw = static_cast<RawPayload*>(data)->bytes;
    std::uint32_t key = 0;
    if (raw.size() >= 8) std::memcpy(&key, raw.data() + 4, 4);  // little-endian on the wire (CDR_LE)
    for (int i = 0; i < 16; ++i) handle->value[i] = 0;
    for (int i = 0; i < 4; ++i) handle->value[i] = static_cast<std::uint8_t>(key >> (24 - 8 * i));
    return true;
  }
};

/// @brief A little-endian CDR payload (header included) written by @p fill, at most @p max bytes.
inline RawPayload cdrPayload(const std::function<void(eprosima::fastcdr::Cdr&)>& fill, std::size_t max = 4u << 20) {
  std::vector<char> buf(max);
  eprosima::fastcdr::FastBuffer fb(buf.data(), buf.size());
  eprosima::fastcdr::Cdr cdr(fb, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  fill(cdr);
  buf.resize(cdr.getSerializedDataLength());
  return {std::move(buf)};
}

}  // namespace escort::chaos

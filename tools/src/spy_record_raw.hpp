#pragma once
/// @file spy_record_raw.hpp
/// @brief A TopicDataType that carries a topic's serialized CDR bytes untouched: registered under
/// the generated type's name (and keyed like it), a reader gets each sample's payload as it
/// arrived, and a writer sends recorded bytes again, with no decoding or re-encoding on the way.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <vector>

namespace escort::tools::rec {

/// @brief One sample as bytes: the CDR payload with its 4-byte encapsulation header.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

/// @brief Decodes @p bytes (CDR with encapsulation) into @p out with @p type; false when malformed.
template <class PubSubType>
bool decodeCdr(PubSubType& type, const std::vector<std::uint8_t>& bytes, typename PubSubType::type& out) {
  if (bytes.size() < 4) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {  // Fast CDR throws on a malformed payload (an outsider's, or a damaged file)
    return false;
  }
}

/// @brief The raw twin of the generated @p PubSubType (same type name, size bound and key).
template <class PubSubType>
class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using type = RawSample;

  RawType() {
    setName(real_.getName());
    m_typeSize = real_.m_typeSize;
    m_isGetKeyDefined = real_.m_isGetKeyDefined;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& b = static_cast<RawSample*>(data)->bytes;
    if (b.size() < 4 || b.size() > payload->max_size) return false;
    std::memcpy(payload->data, b.data(), b.size());
    payload->length = static_cast<std::uint32_t>(b.size());
    payload->encapsulation = b[1] == 0 ? CDR_BE : CDR_LE;  // the header's second byte: 0 big, 1 little endian
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<RawSample*>(data)->bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size());
    return [n] { return n; };
  }

  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }

  // Fast DDS asks for the key only of samples that came without a key hash, and of written ones.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override {
    if (!m_isGetKeyDefined) return false;
    typename PubSubType::type sample;
    if (!decodeCdr(real_, static_cast<RawSample*>(data)->bytes, sample)) return false;
    return real_.getKey(&sample, handle, force_md5);
  }

 private:
  PubSubType real_;
};

}  // namespace escort::tools::rec

#pragma once
/// @file guarded.hpp
/// @brief A generated PubSubType whose decoding never throws (Participant::topic registers every
/// type so): an outsider's malformed sample is dropped and reported, never an exception.
#include <fastdds/rtps/common/SerializedPayload.h>

namespace escort::wire {

namespace detail {
/// @brief Per-thread: set by Guarded::deserialize when a payload could not be decoded.
bool& undecodableFlag();
}  // namespace detail

/// @brief A generated PubSubType whose deserialize() never throws. The generated one catches only
/// NotEnoughMemoryException: Fast CDR's BadParamException (a boolean byte other than 0 or 1) and
/// std::bad_alloc escape it, through take_next_sample() into the caller, or, for a keyed topic whose
/// sample carries no key hash, through Fast DDS's receive thread (std::terminate). Guarded catches
/// every exception, clears the sample and raises detail::undecodableFlag(), and returns true, so
/// that Fast DDS hands the sample out once with its SampleInfo (the writer) and removes it:
/// takeNext() reports it as UNDECODABLE. (Returning false would make Fast DDS 2.9 drop it silently,
/// and letting the exception out would leave it at the head of the history, met by every later take.)
/// Create every reader of untrusted data on a Guarded type and take with takeNext().
template <class PubSubType>
class Guarded : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSubType::deserialize(payload, data)) return true;
    } catch (...) {
    }
    *static_cast<typename PubSubType::type*>(data) = typename PubSubType::type();
    detail::undecodableFlag() = true;
    return true;
  }
};

}  // namespace escort::wire

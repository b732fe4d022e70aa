#pragma once
/// @file take.hpp
/// @brief Taking samples that may come from an outsider: a type whose decoding never throws, and a
/// take that reports an undecodable sample (with its writer) instead of letting it escape.
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDescription.hpp>
#include <utility>

#include "escort/wire/dds.hpp"
#include "escort/wire/guarded.hpp"

namespace escort::wire {

/// @brief The result of takeNext().
enum class TakeStatus {
  OK,           ///< @p sample holds a valid sample, @p info its SampleInfo
  NONE,         ///< nothing (more) to take
  UNDECODABLE,  ///< a sample could not be decoded and was dropped; @p info names its writer
};

/// @brief Takes the next sample with valid data from @p reader (disposals and unregistrations are
/// skipped). Never throws for a malformed payload: UNDECODABLE for one that a Guarded type could not
/// decode (consumed) or whose decoding threw out of an unguarded type (then Fast DDS leaves it at the
/// head of the history: the caller should stop draining this reader now).
template <class T>
TakeStatus takeNext(eprosima::fastdds::dds::DataReader* reader, T& sample, eprosima::fastdds::dds::SampleInfo& info) {
  using eprosima::fastrtps::types::ReturnCode_t;
  for (;;) {
    detail::undecodableFlag() = false;
    ReturnCode_t rc = ReturnCode_t::RETCODE_OK;
    try {
      rc = reader->take_next_sample(&sample, &info);
    } catch (...) {  // an unguarded type: Fast CDR's exceptions, std::bad_alloc
      sample = T();
      if (reader->get_first_untaken_info(&info) != ReturnCode_t::RETCODE_OK) info = {};
      return TakeStatus::UNDECODABLE;
    }
    if (rc == ReturnCode_t::RETCODE_NO_DATA) return TakeStatus::NONE;
    if (rc != ReturnCode_t::RETCODE_OK) {  // a failed take: logged once, never thrown into a listener
      okOrWarn(rc, "taking a sample on " + reader->get_topicdescription()->get_name());
      return TakeStatus::NONE;
    }
    if (detail::undecodableFlag()) return TakeStatus::UNDECODABLE;
    if (info.valid_data) return TakeStatus::OK;
  }
}

/// @brief Calls @p use(sample, info) for every valid sample @p reader holds now, and @p bad(info)
/// for every undecodable one (consumed: Participant's topics are Guarded).
template <class T, class Use, class Bad>
void takeEach(eprosima::fastdds::dds::DataReader* reader, Use&& use, Bad&& bad) {
  T sample;
  eprosima::fastdds::dds::SampleInfo info;
  for (TakeStatus s; (s = takeNext(reader, sample, info)) != TakeStatus::NONE;) {
    if (s == TakeStatus::OK) {
      use(sample, info);
      continue;
    }
    bad(info);
    if (!detail::undecodableFlag()) return;  // an unguarded type leaves the sample at the head
  }
}

/// @brief The same, dropping undecodable samples silently.
template <class T, class Use>
void takeEach(eprosima::fastdds::dds::DataReader* reader, Use&& use) {
  takeEach<T>(reader, std::forward<Use>(use), [](const eprosima::fastdds::dds::SampleInfo&) {});
}

}  // namespace escort::wire

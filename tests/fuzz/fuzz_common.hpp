#pragma once
/// @file fuzz_common.hpp
/// @brief What every libFuzzer target of tests/fuzz shares: decoding bytes as a Fast DDS reader
/// does (the generated PubSubType behind wire::Guarded), splitting one input into several samples,
/// the mission a sample is validated against, and a finding that libFuzzer reports as a crash.
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "escort/core/config.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/wire/guarded.hpp"
#include "escort/wire/validate.hpp"

namespace escort::fuzz {

using Bytes = std::span<const std::uint8_t>;

/// @brief A broken invariant: printed, then abort() (libFuzzer saves the input as a crash).
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// @brief True for Reason::OK; with ESCORT_FUZZ_TRACE=1 prints every other reason (checking seeds).
inline bool ok(wire::Reason r) {
  static const bool trace = std::getenv("ESCORT_FUZZ_TRACE") != nullptr;
  if (trace && r != wire::Reason::OK) std::fprintf(stderr, "rejected: %s\n", wire::toString(r));
  return r == wire::Reason::OK;
}

/// @brief Decodes @p bytes (a whole serialized payload, encapsulation header first) into @p out the
/// way a reader does: Guarded<PubSubType>::deserialize, then the key of a keyed type (what Fast DDS
/// computes for a sample without a key hash). False for a payload Guarded calls undecodable.
template <class PubSubType>
bool decode(Bytes bytes, typename PubSubType::type& out) {
  static wire::Guarded<PubSubType> type;  // its key buffer is reused, as a reader's is
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  wire::detail::undecodableFlag() = false;
  if (!type.deserialize(&payload, &out)) finding("Guarded::deserialize returned false");
  if (wire::detail::undecodableFlag()) return ok(wire::Reason::UNDECODABLE);
  eprosima::fastrtps::rtps::InstanceHandle_t key;
  if (type.m_isGetKeyDefined && !type.getKey(&out, &key, false)) finding("getKey failed on a decoded sample");
  return true;
}

/// @brief One input as several samples: records of a little-endian 16-bit length and that many
/// bytes (the last one cut at the end of the input). make_seeds.cpp writes them so.
inline std::vector<Bytes> records(const std::uint8_t* data, std::size_t size) {
  std::vector<Bytes> out;
  std::size_t at = 0;
  while (at + 2 <= size) {
    const std::size_t n = data[at] | (static_cast<std::size_t>(data[at + 1]) << 8);
    at += 2;
    const std::size_t take = std::min(n, size - at);
    out.emplace_back(data + at, take);
    at += take;
  }
  return out;
}

/// @brief The mission every target validates against: the defaults on the fixture map.
inline const MissionParams& params() {
  static const MissionParams p = missionParams(Config());
  return p;
}

/// @brief The fixture map: kWidth x kHeight cells, streets every 8 cells, a few buildings.
inline constexpr int kWidth = 48, kHeight = 64;
inline const TerrainMap& fixtureMap() {
  static const TerrainMap map = [] {
    TerrainMap m;
    m.cells = Grid<std::uint8_t>(kWidth, kHeight, encodeOffStreet(0.3));
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        if (x % 8 == 4 || y % 8 == 4) m.cells(x, y) = encodeStreet(0.2);
        if (x % 16 >= 9 && x % 16 <= 11 && y % 16 >= 9 && y % 16 <= 12) m.cells(x, y) = kObstacle;
      }
    const auto ends = findEndpoints(m.cells);
    if (!ends) finding("the fixture map has no endpoints");
    m.start = ends->first;
    m.goal = ends->second;
    return m;
  }();
  return map;
}

/// @brief The limits a robot validates with on the fixture map.
inline const wire::Limits& limits() {
  static const wire::Limits l = wire::limitsFor(params(), kWidth, kHeight);
  return l;
}

/// @brief A writer's GUID whose participant prefix is @p who (identity checks).
inline eprosima::fastrtps::rtps::GUID_t writer(std::uint8_t who) {
  eprosima::fastrtps::rtps::GUID_t g;
  g.guidPrefix.value[0] = 1;
  g.guidPrefix.value[11] = who;
  g.entityId.value[3] = 2;
  return g;
}

}  // namespace escort::fuzz

// Fast DDS 2.9's lease check of a remote participant, interposed in every program that links
// escort_wire (as tid_cache.cpp interposes syscall()): libfastrtps calls it through its PLT from
// each remote participant's lease timer, and an executable's definition comes first.
//
// The race it closes (2.9.1, PDP.cpp:1140, built with assertions as Debian ships it): a peer that
// leaves cleanly sends a dispose, which a receive thread handles with remove_remote_participant();
// that erases the peer's proxy, calls the listeners unlocked, then under the PDP mutex cancels the
// lease timer and clear()s the proxy (its GUID becomes unknown) back into the pool. cancel_timer()
// cannot stop a callback the event thread has already taken: that callback then locks the mutex,
// finds should_check_lease_duration still set on a cleared proxy and aborts on
// assert(GUID_t::unknown() != m_guid). Every survivor runs this once per leaving peer and second,
// so a 64-scout mission's teardown (66 participants, each leaving under the others' timers)
// aborted a scout or the world in 3 of 8 runs. Here a cleared proxy (nothing left to check) ends
// the callback; otherwise this is the 2.9.1 function as it is.
#include <fastrtps/config.h>

#if FASTRTPS_VERSION_MAJOR == 2 && FASTRTPS_VERSION_MINOR == 9

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/discovery/participant/PDP.h>
#include <fastdds/rtps/resources/TimedEvent.h>
#include <fastrtps/utils/TimeConversion.h>

#include <chrono>
#include <mutex>

namespace escort::wire::detail {
/// @brief Referenced by dds.cpp so that this object (and its definition) is linked into every program.
int pdpLivelinessAnchor() { return 1; }
}  // namespace escort::wire::detail

namespace eprosima::fastrtps::rtps {

void PDP::check_remote_participant_liveliness(ParticipantProxyData* remote_participant) {
  std::unique_lock<std::recursive_mutex> guard(*getMutex());
  if (!remote_participant->should_check_lease_duration) return;
  if (remote_participant->m_guid == GUID_t::unknown()) return;  // removed meanwhile (see above)
  const auto now = std::chrono::steady_clock::now();
  const auto real_lease_tm =
      remote_participant->last_received_message_tm() +
      std::chrono::microseconds(TimeConv::Duration_t2MicroSecondsInt64(remote_participant->m_leaseDuration));
  if (now > real_lease_tm) {
    const GUID_t guid = remote_participant->m_guid;  // a copy: the proxy is cleared during the removal
    guard.unlock();
    remove_remote_participant(guid, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
    return;
  }
  const auto next_trigger = real_lease_tm - now;
  remote_participant->lease_duration_event->update_interval_millisec(
      static_cast<double>(std::chrono::duration_cast<std::chrono::milliseconds>(next_trigger).count()));
  remote_participant->lease_duration_event->restart_timer();
}

}  // namespace eprosima::fastrtps::rtps

#else
namespace escort::wire::detail {
int pdpLivelinessAnchor() { return 0; }  // another Fast DDS: its own lease check stays
}  // namespace escort::wire::detail
#endif

#pragma once
/// @file timing.hpp
/// @brief The DDS timings that must agree with each other and with config/escort_qos.xml
/// (test_wire's Timing tests read the profile and compare). Why each: docs/performance.md.
#include <chrono>

namespace escort::wire::timing {

using std::chrono::milliseconds;

/// @brief Participant lease: a killed peer is noticed in about this long (Fast DDS's default is 20 s).
inline constexpr milliseconds kParticipantLease{1000};
/// @brief Participant announcement period, a quarter of the lease.
inline constexpr milliseconds kLeaseAnnouncement{250};
/// @brief escort/pose's MANUAL_BY_TOPIC liveliness lease: a robot that stops writing is lost after it.
inline constexpr milliseconds kPoseLiveliness{1000};
/// @brief escort/pose's DEADLINE period.
inline constexpr milliseconds kPoseDeadline{2000};
/// @brief A robot waiting for the world re-asserts its pose this often: well inside kPoseLiveliness.
inline constexpr milliseconds kKeepAlive{250};
/// @brief How long the world waits for a convoy whose liveliness was lost before it ends the mission.
inline constexpr milliseconds kConvoyGrace{5000};
/// @brief Lockstep: the world writes the clock of a tick again when the team's poses of it have not
/// come for this long, and the convoy answers a repeated clock with its relay again: a sample lost
/// while a pause (a VM's, a host's) made every peer drop every other is written once more.
inline constexpr milliseconds kClockRepeat{1000};
/// @brief A robot whose clock reader has had no world's writer for this long takes the world for
/// gone and stops. 3 s was too short for a scout resumed after a 2 s SIGSTOP under load (CI): both
/// sides had dropped each other, and re-discovery took longer.
inline constexpr milliseconds kWorldGone{6000};
/// @brief A loop that runs every 0.1 s and finds this long since its last turn was itself stopped
/// (SIGSTOP, a paused VM or host): PauseGauge.
inline constexpr milliseconds kSelfPause{1000};
/// @brief escort/clock's writer keeps samples this long for late repairs (disablePositiveAcks duration).
inline constexpr milliseconds kClockKeepDuration{2000};

/// @brief With security on, a robot that has discovered the world or the convoy but not
/// authenticated it for this long before its hello takes the handshake for stuck (Fast DDS 2.9 never
/// completes some under load) and joins again with a new participant.
inline constexpr milliseconds kHandshakeStall{8000};
/// @brief How many participants a robot tries before it gives up on a stuck handshake (exit 1).
inline constexpr int kMaxJoins = 4;

static_assert(kKeepAlive < kPoseLiveliness, "an idle robot must re-assert its liveliness before its lease ends");
static_assert(kLeaseAnnouncement * 2 <= kParticipantLease, "announce at least twice per lease");
/// @brief How long a process itself did not run, seen from a loop that turns every ~0.1 s: a
/// timeout on a peer's silence leaves that time out (after a pause of every process, each would
/// otherwise blame the others the moment it resumes, before their samples are read).
class PauseGauge {
 public:
  using Clock = std::chrono::steady_clock;
  /// @brief The time since the last call when it exceeds kSelfPause (the process was stopped), else zero.
  Clock::duration stopped(Clock::time_point now) {
    const auto gap = last_ == Clock::time_point{} ? Clock::duration::zero() : now - last_;
    last_ = now;
    return gap > kSelfPause ? gap : Clock::duration::zero();
  }

 private:
  Clock::time_point last_{};
};

static_assert(kClockRepeat < kConvoyGrace, "a convoy whose relay was lost gets a repeated clock before the world gives up on it");
static_assert(kPoseLiveliness <= kPoseDeadline, "liveliness is the first to notice a silent robot");

}  // namespace escort::wire::timing

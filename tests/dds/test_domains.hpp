// DDS domain ids of this suite: every test that creates a participant uses its own, so ctest -j
// never lets two tests see each other's traffic (allocation table in CMakeLists.txt).
#pragma once

namespace grindid::test::domains {

inline constexpr int kWireNames = 40;
inline constexpr int kCheckedHelpers = 41;
inline constexpr int kQosProfiles = 42;
inline constexpr int kTypedPubSub = 43;
inline constexpr int kListenerReader = 44;
inline constexpr int kNoReaders = 45;
inline constexpr int kPipeline = 50;
inline constexpr int kMidRunJoin = 51;
inline constexpr int kBadProfile = 52;
inline constexpr int kReplay = 53;
inline constexpr int kNoReadersProcess = 55;
inline constexpr int kStatusCounters = 230;
inline constexpr int kDeadParticipant = 217;
inline constexpr int kSpeedZeroAckWindow = 201;
inline constexpr int kStatusWhileWaiting = 225;

}  // namespace grindid::test::domains

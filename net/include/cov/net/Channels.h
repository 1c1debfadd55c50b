// The channels of the team. One channel per message type: a receiver filters by mission id
// inside the message, so two missions can share a URL (each rejects and counts the other's).
#pragma once

namespace cov::net {

inline constexpr const char* kTickChannel = "COV_TICK";              //!< tick_t, cov-sim
inline constexpr const char* kCommandChannel = "COV_COMMAND";        //!< command_t, agents
inline constexpr const char* kDeltaChannel = "COV_DELTA";            //!< coverage_delta_t, agents
inline constexpr const char* kObjectivesChannel = "COV_OBJECTIVES";  //!< objectives_t, coordinator
inline constexpr const char* kMapTileChannel = "COV_MAP_TILE";       //!< map_tile_t, coordinator
inline constexpr const char* kMetricsChannel = "COV_METRICS";        //!< metrics_t, cov-sim
inline constexpr const char* kStatusChannel = "COV_STATUS";          //!< status_t, everyone
inline constexpr const char* kRepairChannel = "COV_REPAIR";          //!< repair_t, any receiver
inline constexpr const char* kPoseChannel = "COV_POSE";  //!< pose_t, each robot's localisation

}  // namespace cov::net

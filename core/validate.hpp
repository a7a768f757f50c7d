// Checks on messages that arrive from the network: a participant may be buggy or hostile, so
// nothing it sends is used before it passes these (the links count what they reject).
#pragma once

#include <cstddef>

#include "core/messages.hpp"

namespace swarm {

// Bounds no honest body comes near: a waypoint list, a manifest or a send list longer than
// these, or a coordinate farther out, is garbage.
inline constexpr std::size_t kMaxWaypoints = 4096;
inline constexpr std::size_t kMaxDepotNews = 64;  // idl/swarm.idl's bound
inline constexpr std::size_t kMaxListEntries = 1u << 16;
inline constexpr double kMaxCoordinate = 1e6;

// Why the message cannot be used, or nullptr when it can. Speeds and positions must be finite
// and within bounds, enums in range, lists bounded; a Command's speeds beyond the robot's limits
// are the world's to clamp (and count).
const char* invalid(const Command& c);
const char* invalid(const Pheromone& p);
const char* invalid(const DepotStatus& d);
const char* invalid(const Sense& s);
const char* invalid(const Clock& c);

}  // namespace swarm

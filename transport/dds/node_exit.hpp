// How a body or world process ends: its exit status, read by the launcher.
#pragma once

namespace swarm::transport::dds {

// kStopped: SIGTERM or SIGINT reached it and it left the domain in order.
enum class NodeExit { kDone = 0, kStopped = 3, kNoWorld = 4 };

}  // namespace swarm::transport::dds

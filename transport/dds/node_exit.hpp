// How a body or world process ends: its exit status, read by the launcher.
#pragma once

namespace swarm::transport::dds {

// kStopped: SIGTERM or SIGINT reached it and it left the domain in order.
enum class NodeExit { kDone = 0, kStopped = 3, kNoWorld = 4 };

inline const char* node_exit_name(NodeExit e) {
  switch (e) {
    case NodeExit::kDone:
      return "the run is over";
    case NodeExit::kStopped:
      return "stopped by a signal";
    case NodeExit::kNoWorld:
      return "no world was heard";
  }
  return "?";
}

}  // namespace swarm::transport::dds

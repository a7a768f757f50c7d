// The two DDS implementations a participant may be built on.
#pragma once

namespace swarm::transport::dds {

enum class Vendor { kFast, kCyclone };

}  // namespace swarm::transport::dds

// The log of a world, robot, depot or rogue process, and of the launcher: spdlog, every line
// with the wall time, the process's name and the simulated tick. Logs are for people; what a
// program reads travels as records (process_records.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "transport/dds/process_args.hpp"

namespace swarm::transport::dds {

// Makes spdlog's default logger this process's: to `file` (rotated at 8 MiB, 3 kept) at
// `level`, and to stderr, where warnings and errors always go ("" file: stderr at `level`).
void start_log(const std::string& process, LogLevel level, const std::string& file = "");
inline void start_log(const std::string& process, const ProcessArgs& a) {
  start_log(process, a.log_level, a.log_file);
}
// The tick every following line carries (none before the run starts).
void set_log_tick(std::uint32_t tick);

}  // namespace swarm::transport::dds

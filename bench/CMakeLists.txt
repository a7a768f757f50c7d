# bench/: robot-ticks per second of the engine (Google Benchmark).
add_executable(swarm_bench engine_bench.cpp)
target_link_libraries(swarm_bench PRIVATE swarm_engine benchmark::benchmark)
target_compile_definitions(swarm_bench PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The UDP fan-out / fan-in floor of a lock-step swarm on this machine (bench/capacity.sh).
add_executable(udp_floor udp_floor.cpp)

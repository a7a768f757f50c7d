# agent/: the searching robot's pure logic (and, later, its process main).
add_library(swarm_agent STATIC cpfa_controller.cpp ddsa_spiral.cpp ddsa_controller.cpp logic.cpp)
target_link_libraries(swarm_agent PUBLIC swarm_core)

# swarm-agent: one robot per process.
add_executable(swarm-agent main.cpp)
target_link_libraries(swarm-agent PRIVATE swarm_agent swarm_dds CLI11::CLI11)

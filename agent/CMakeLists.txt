# agent/: the searching robot's pure logic (and, later, its process main).
add_library(swarm_agent STATIC cpfa_controller.cpp)
target_link_libraries(swarm_agent PUBLIC swarm_core)

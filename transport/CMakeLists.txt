# transport/: the Bus interface and its backends (vendor code lives only here).
add_library(swarm_transport STATIC inproc_bus.cpp)
target_link_libraries(swarm_transport PUBLIC swarm_core)

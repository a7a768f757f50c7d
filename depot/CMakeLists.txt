# depot/: the depot's pure logic: pheromone store, exchanges with robots at it.
add_library(swarm_depot STATIC pheromone_store.cpp static_depot.cpp dynamic_depot.cpp transport_depot.cpp logic.cpp)
target_link_libraries(swarm_depot PUBLIC swarm_core)

# swarm-depot: one depot per process.
add_executable(swarm-depot main.cpp)
target_link_libraries(swarm-depot PRIVATE swarm_depot swarm_dds CLI11::CLI11)

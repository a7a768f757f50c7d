# depot/: the depot's pure logic: pheromone store, exchanges with robots at it.
add_library(swarm_depot STATIC pheromone_store.cpp static_depot.cpp)
target_link_libraries(swarm_depot PUBLIC swarm_core)

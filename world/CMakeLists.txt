# world/: ground truth (Bullet bodies, resources, sensing, arbitration, metrics, invariants).
add_library(swarm_world STATIC world.cpp physics.cpp grid_broadphase.cpp resources.cpp placement.cpp
            event_log.cpp summary.cpp frame.cpp)
target_link_libraries(swarm_world PUBLIC swarm_core nlohmann_json::nlohmann_json PRIVATE bullet_float64)

# The world server's tick loop over the Bus's ServerLink interface: no DDS vendor in it.
add_library(swarm_world_server STATIC server.cpp)
target_link_libraries(swarm_world_server PUBLIC swarm_world swarm_transport spdlog::spdlog)

# swarm-world: the world server process.
add_executable(swarm-world main.cpp)
target_link_libraries(swarm-world PRIVATE swarm_world_server swarm_dds CLI11::CLI11)

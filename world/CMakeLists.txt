# world/: ground truth (Bullet bodies, resources, sensing, arbitration, metrics, invariants).
add_library(swarm_world STATIC world.cpp physics.cpp resources.cpp placement.cpp layout.cpp
            event_log.cpp)
target_link_libraries(swarm_world PUBLIC swarm_core PRIVATE bullet_float64)

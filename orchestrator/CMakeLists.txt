# orchestrator/: the in-process engine, batches, reports and the `swarm` command.
add_library(swarm_engine STATIC engine.cpp batch.cpp report.cpp)
target_link_libraries(swarm_engine PUBLIC swarm_world swarm_agent swarm_depot swarm_transport
                      nlohmann_json::nlohmann_json Threads::Threads)

add_executable(swarm swarm_main.cpp)
target_link_libraries(swarm PRIVATE swarm_engine CLI11::CLI11)

# orchestrator/: the in-process engine, batches, reports and the `swarm` command.
# The history checker, shared by in-process runs and launches.
add_library(swarm_checker STATIC checker.cpp)
target_link_libraries(swarm_checker PUBLIC swarm_core nlohmann_json::nlohmann_json)

add_library(swarm_engine STATIC engine.cpp batch.cpp report.cpp evolve.cpp stats.cpp experiment.cpp experiment_shards.cpp runs_csv.cpp)
target_link_libraries(swarm_engine PUBLIC swarm_checker swarm_world swarm_agent swarm_depot swarm_transport
                      nlohmann_json::nlohmann_json Threads::Threads)

# Which /dev/shm entries a swarm made (the launcher removes only those).
add_library(swarm_shm STATIC shm.cpp)
target_include_directories(swarm_shm PUBLIC ${CMAKE_SOURCE_DIR})

add_library(swarm_launch STATIC launch.cpp launch_plan.cpp supervisor.cpp harvest.cpp live_records.cpp interop.cpp compose.cpp netns.cpp)
target_link_libraries(swarm_launch PUBLIC swarm_checker swarm_world swarm_dds swarm_shm nlohmann_json::nlohmann_json)

# The live view and replay (swarm view, --view): cpp-httplib serves view_page.html, which is
# compiled in so that the binary needs no files beside it.
file(READ view_page.html SWARM_VIEW_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS view_page.html)
configure_file(view_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp @ONLY)
add_library(swarm_view STATIC view_server.cpp view_run.cpp ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp)
target_include_directories(swarm_view PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swarm_view PUBLIC swarm_engine nlohmann_json::nlohmann_json Threads::Threads PRIVATE PkgConfig::HTTPLIB)

add_executable(swarm swarm_main.cpp)
# swarm experiment draws its PNG and PDF figures with this script, found beside the binary.
configure_file(${CMAKE_SOURCE_DIR}/plots/plot_experiment.py ${CMAKE_BINARY_DIR}/bin/plot_experiment.py COPYONLY)
target_link_libraries(swarm PRIVATE swarm_engine swarm_launch swarm_view CLI11::CLI11)
# swarm launch starts these from its own folder.
add_dependencies(swarm swarm-world swarm-agent swarm-depot)

# A hostile participant for robustness tests (swarm launch --rogue).
add_executable(swarm-rogue rogue_main.cpp)
target_link_libraries(swarm-rogue PRIVATE swarm_dds CLI11::CLI11)
add_dependencies(swarm swarm-rogue)

# core/: geometry, seeded streams, parameters, messages and the scenario model.
add_library(swarm_core STATIC rng.cpp sha256.cpp messages.cpp scenario.cpp kmeans.cpp transport_network.cpp faults.cpp fault_driver.cpp validate.cpp layout.cpp)
target_include_directories(swarm_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swarm_core PUBLIC swarm_proto Eigen3::Eigen yaml-cpp)

# The swarm emulator: pure foraging logic over a tick protocol, run in one process or as many.
cmake_minimum_required(VERSION 3.25)
project(swarm_emulator VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Same seed, same result on every build: no fused multiply-add contraction.
add_compile_options(-Wall -Wextra -ffp-contract=off)

option(SWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SWARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Protobuf REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # swarm view
find_package(OpenSSL REQUIRED)  # DDS Security: the launcher's PKI (transport/dds/security.cpp)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Double-precision Bullet, so that its contact geometry matches the world's doubles.
find_library(BULLET_COLLISION BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH LinearMath-float64 REQUIRED)
add_library(bullet_float64 INTERFACE)
target_include_directories(bullet_float64 SYSTEM INTERFACE /usr/include/bullet)
target_compile_definitions(bullet_float64 INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(bullet_float64 INTERFACE ${BULLET_COLLISION} ${BULLET_LINEARMATH})

# proto/: the scenario schema.
set(PROTO_OUT ${CMAKE_BINARY_DIR}/gen/proto)
file(MAKE_DIRECTORY ${PROTO_OUT})
add_custom_command(
  OUTPUT ${PROTO_OUT}/scenario.pb.cc ${PROTO_OUT}/scenario.pb.h
  COMMAND protobuf::protoc --cpp_out=${PROTO_OUT} -I${CMAKE_SOURCE_DIR}/proto
          ${CMAKE_SOURCE_DIR}/proto/scenario.proto
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/scenario.proto
  COMMENT "protoc scenario.proto")
add_library(swarm_proto STATIC ${PROTO_OUT}/scenario.pb.cc)
target_include_directories(swarm_proto PUBLIC ${CMAKE_BINARY_DIR}/gen)
target_link_libraries(swarm_proto PUBLIC protobuf::libprotobuf)
target_compile_options(swarm_proto PRIVATE -w)

add_subdirectory(core)
add_subdirectory(transport)
add_subdirectory(world)
add_subdirectory(agent)
add_subdirectory(depot)
add_subdirectory(orchestrator)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)

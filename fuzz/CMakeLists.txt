# fuzz/: libFuzzer targets. A standalone CMake project over the repository's sources (the top
# level CMakeLists.txt is not involved); needs clang:
#   CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz && cmake --build build-fuzz
# or simply fuzz/run.sh scenario_fuzz 1000000. It also works as add_subdirectory(fuzz) of the
# top level (then the top level's swarm_proto is used and the whole build must use clang).
cmake_minimum_required(VERSION 3.25)
project(swarm_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ needs clang for -fsanitize=fuzzer (CXX=clang++-14)")
endif()
get_filename_component(SWARM_SRC ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

find_package(Protobuf REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# Every UB check aborts (a finding), none merely prints.
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer -ffp-contract=off)
add_compile_options(-Wall -Wextra)

# parse_scenario_yaml / validate / check / to_yaml are in core/ (scenario.cpp and what it calls):
# all of core/ is compiled here with the fuzzing flags (core/ needs only protobuf, yaml-cpp and
# Eigen, as in core/CMakeLists.txt), so that new core sources need no change here.
file(GLOB SWARM_CORE_SOURCES CONFIGURE_DEPENDS ${SWARM_SRC}/core/*.cpp)
add_executable(scenario_fuzz scenario_fuzz.cpp ${SWARM_CORE_SOURCES})
target_include_directories(scenario_fuzz PRIVATE ${SWARM_SRC})
target_compile_options(scenario_fuzz PRIVATE ${FUZZ_FLAGS})
target_link_options(scenario_fuzz PRIVATE ${FUZZ_FLAGS})
target_link_libraries(scenario_fuzz PRIVATE protobuf::libprotobuf yaml-cpp Eigen3::Eigen)

if(TARGET swarm_proto)  # add_subdirectory(fuzz) of the top level
  target_link_libraries(scenario_fuzz PRIVATE swarm_proto)
else()  # standalone: the scenario schema, generated as in the top level
  set(PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen/proto)
  file(MAKE_DIRECTORY ${PROTO_OUT})
  add_custom_command(
    OUTPUT ${PROTO_OUT}/scenario.pb.cc ${PROTO_OUT}/scenario.pb.h
    COMMAND protobuf::protoc --cpp_out=${PROTO_OUT} -I${SWARM_SRC}/proto
            ${SWARM_SRC}/proto/scenario.proto
    DEPENDS ${SWARM_SRC}/proto/scenario.proto
    COMMENT "protoc scenario.proto")
  target_sources(scenario_fuzz PRIVATE ${PROTO_OUT}/scenario.pb.cc)
  target_include_directories(scenario_fuzz PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen)
  set_source_files_properties(${PROTO_OUT}/scenario.pb.cc PROPERTIES COMPILE_OPTIONS -w)
endif()

# message_fuzz: validation of network messages (core/ only).
add_executable(message_fuzz message_fuzz.cpp ${SWARM_CORE_SOURCES})
# world_fuzz: the same inputs, then a world under arbitrary Commands (world/ with Bullet, double
# precision, as in the top level).
find_library(BULLET_COLLISION BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH LinearMath-float64 REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB SWARM_WORLD_SOURCES CONFIGURE_DEPENDS ${SWARM_SRC}/world/*.cpp)
list(FILTER SWARM_WORLD_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_executable(world_fuzz message_fuzz.cpp ${SWARM_CORE_SOURCES} ${SWARM_WORLD_SOURCES})
target_compile_definitions(world_fuzz PRIVATE SWARM_FUZZ_WORLD BT_USE_DOUBLE_PRECISION)
target_include_directories(world_fuzz SYSTEM PRIVATE /usr/include/bullet)
target_link_libraries(world_fuzz PRIVATE nlohmann_json::nlohmann_json ${BULLET_COLLISION} ${BULLET_LINEARMATH})
foreach(t message_fuzz world_fuzz)
  target_include_directories(${t} PRIVATE ${SWARM_SRC})
  target_compile_options(${t} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${t} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(${t} PRIVATE protobuf::libprotobuf yaml-cpp Eigen3::Eigen)
  if(TARGET swarm_proto)
    target_link_libraries(${t} PRIVATE swarm_proto)
  else()
    target_sources(${t} PRIVATE ${PROTO_OUT}/scenario.pb.cc)
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen)
  endif()
endforeach()

# transport/: the Bus interface and its backends. Vendor code and generated IDL types live only
# here: inproc (no vendor), dds/ over Fast DDS 2.9 and Cyclone DDS 0.10.
add_library(swarm_transport STATIC inproc_bus.cpp)
target_link_libraries(swarm_transport PUBLIC swarm_core)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
set(SWARM_IDL ${CMAKE_SOURCE_DIR}/idl/swarm.idl)

# Fast DDS types (fastddsgen; its own temp dir, or parallel builds collide on /tmp).
set(FAST_GEN ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
file(MAKE_DIRECTORY ${FAST_GEN} ${FAST_GEN}/tmp)
add_custom_command(
  OUTPUT ${FAST_GEN}/swarm.cxx ${FAST_GEN}/swarm.h ${FAST_GEN}/swarmPubSubTypes.cxx
         ${FAST_GEN}/swarmPubSubTypes.h
  COMMAND fastddsgen -replace -d ${FAST_GEN} -t ${FAST_GEN}/tmp ${SWARM_IDL} > /dev/null
  DEPENDS ${SWARM_IDL}
  COMMENT "fastddsgen swarm.idl")
add_library(swarm_fastdds_types STATIC ${FAST_GEN}/swarm.cxx ${FAST_GEN}/swarmPubSubTypes.cxx)
target_include_directories(swarm_fastdds_types PUBLIC ${FAST_GEN})
target_link_libraries(swarm_fastdds_types PUBLIC fastrtps fastcdr)
target_compile_options(swarm_fastdds_types PRIVATE -w)

add_subdirectory(dds/cyclone_types)

# DDS Security's files (OpenSSL): both backends read the properties, the launcher makes the PKI.
# Debian installs Cyclone's security plugins beside its library, not on the loader's path.
find_path(CYCLONE_PLUGIN_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian
                /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib /usr/local/lib
          NO_DEFAULT_PATH)
if(NOT CYCLONE_PLUGIN_DIR)
  message(FATAL_ERROR "Cyclone DDS's security plugins (libdds_security_auth.so) not found")
endif()
add_library(swarm_dds_security STATIC dds/security.cpp)
target_include_directories(swarm_dds_security PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swarm_dds_security PUBLIC OpenSSL::Crypto)
target_compile_definitions(swarm_dds_security PRIVATE
                           SWARM_CYCLONE_PLUGIN_DIR="${CYCLONE_PLUGIN_DIR}")

# The vendor-neutral QoS table both backends read.
add_library(swarm_dds_qos STATIC dds/qos.cpp)
target_include_directories(swarm_dds_qos PUBLIC ${CMAKE_SOURCE_DIR})

# One library per vendor, so that each backend sees only its own generated swarm.h.
add_library(swarm_dds_fast STATIC dds/fast_port.cpp)
target_link_libraries(swarm_dds_fast PRIVATE swarm_core swarm_fastdds_types PUBLIC swarm_dds_qos
                      swarm_dds_security)
add_library(swarm_dds_cyclone STATIC dds/cyclone_port.cpp)
target_link_libraries(swarm_dds_cyclone PRIVATE swarm_core swarm_cyclone_types CycloneDDS::ddsc
                      PUBLIC swarm_dds_qos swarm_dds_security)

# The process contract (ProcessArgs, the records) lives here too: it names vendors and modes.
add_library(swarm_dds STATIC dds/port.cpp dds/links.cpp dds/config.cpp dds/process_args.cpp
            dds/process_records.cpp dds/process_log.cpp dds/named_network.cpp)
target_link_libraries(swarm_dds PUBLIC swarm_transport swarm_dds_security CLI11::CLI11
                      nlohmann_json::nlohmann_json spdlog::spdlog
                      PRIVATE swarm_dds_fast swarm_dds_cyclone)

# Shortcuts for two no-op system calls Debian's Fast DDS makes per sample (see the file). They
# must be in each executable to interpose on libc, so every target linking swarm_dds gets the
# object itself, not an archive member nothing references.
add_library(swarm_fast_syscalls OBJECT dds/fast_syscalls.cpp)
target_sources(swarm_dds INTERFACE $<TARGET_OBJECTS:swarm_fast_syscalls>)
target_link_libraries(swarm_dds PUBLIC ${CMAKE_DL_LIBS})

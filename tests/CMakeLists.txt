# tests/: unit tests of the pure logic and whole-run tests of the real engine.
add_executable(swarm_tests
  core_test.cpp
  scenario_test.cpp
  controller_test.cpp
  ddsa_test.cpp
  depot_test.cpp
  world_test.cpp
  engine_test.cpp
  manifest_test.cpp
  bus_test.cpp
  kmeans_test.cpp
  transport_network_test.cpp
  evolve_test.cpp
  stats_test.cpp
  fault_test.cpp
  lapses_test.cpp
  avoidance_test.cpp
  shm_test.cpp
  server_test.cpp
  view_test.cpp)
target_link_libraries(swarm_tests PRIVATE swarm_engine swarm_shm swarm_world_server swarm_view
                      PkgConfig::HTTPLIB GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(swarm_tests PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(swarm_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The dissertation's directions over 30 replicates (about two minutes on 2 cores). In-process
# and not timed: it may run beside the containers and the unit tests, not beside dds_interop,
# whose match windows are timed.
add_executable(directions_test directions_test.cpp)
target_link_libraries(directions_test PRIVATE swarm_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(directions_test PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME directions COMMAND directions_test)
set_tests_properties(directions PROPERTIES TIMEOUT 900 LABELS directions RESOURCE_LOCK cpu_heavy)

# The generated DDS configuration, loaded by real participants of both vendors.
add_executable(dds_config_test dds_config_test.cpp)
target_link_libraries(dds_config_test PRIVATE swarm_dds GTest::gtest GTest::gtest_main)
gtest_discover_tests(dds_config_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS dds)

# The QoS table, read back from each vendor's endpoints (real participants, loopback).
add_executable(qos_test qos_test.cpp)
target_link_libraries(qos_test PRIVATE swarm_dds GTest::gtest GTest::gtest_main)
gtest_discover_tests(qos_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS dds)

# DDS Security: the PKI's files checked with OpenSSL, and both vendors' plugins on them.
add_executable(security_test security_test.cpp)
target_link_libraries(security_test PRIVATE swarm_dds OpenSSL::Crypto GTest::gtest GTest::gtest_main)
gtest_discover_tests(security_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS dds)

# A robot that announced itself before its hub listened is still discovered (two processes).
add_executable(late_hub_test late_hub_test.cpp)
target_link_libraries(late_hub_test PRIVATE swarm_dds GTest::gtest GTest::gtest_main)
gtest_discover_tests(late_hub_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS dds)

# The DDS links' pure decisions (no participants).
add_executable(links_test links_test.cpp)
target_link_libraries(links_test PRIVATE swarm_dds GTest::gtest GTest::gtest_main)
gtest_discover_tests(links_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# The launcher/process contract: ProcessArgs round trips and the records (no participants).
add_executable(process_contract_test process_contract_test.cpp)
target_link_libraries(process_contract_test PRIVATE swarm_dds GTest::gtest GTest::gtest_main)
gtest_discover_tests(process_contract_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
# The launch's plan and its Supervisor (real child processes; no DDS).
add_executable(launch_plan_test launch_plan_test.cpp)
target_link_libraries(launch_plan_test PRIVATE swarm_launch GTest::gtest GTest::gtest_main)
target_compile_definitions(launch_plan_test PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(launch_plan_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
add_test(NAME process_flags_in_one_place
         COMMAND ${CMAKE_SOURCE_DIR}/tests/process_flags_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(process_flags_in_one_place PROPERTIES TIMEOUT 60)
# The tree keeps its declared style (.clang-format): skipped (77) without clang-format.
add_test(NAME clang_format COMMAND ${CMAKE_SOURCE_DIR}/tests/format_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(clang_format PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# The two system-call shortcuts every DDS executable carries (transport/dds/fast_syscalls.cpp).
add_executable(syscall_shortcuts_test syscall_shortcuts_test.cpp $<TARGET_OBJECTS:swarm_fast_syscalls>)
target_link_libraries(syscall_shortcuts_test PRIVATE ${CMAKE_DL_LIBS} GTest::gtest GTest::gtest_main)
gtest_discover_tests(syscall_shortcuts_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
# ... and every executable that links DDS exports them, so its libraries call them.
add_test(NAME dds_executables_carry_syscall_shortcuts
         COMMAND sh -c "for b in \"$@\"; do for f in syscall setsockopt; do nm -D --defined-only \"$b\" | grep -qw \"$f\" || { echo \"$b does not export $f\"; exit 1; }; done; done" sh
                 $<TARGET_FILE:swarm> $<TARGET_FILE:swarm-world> $<TARGET_FILE:swarm-agent>
                 $<TARGET_FILE:swarm-depot> $<TARGET_FILE:swarm-rogue>)
set_tests_properties(dds_executables_carry_syscall_shortcuts PROPERTIES TIMEOUT 60)

# Distributed runs (real DDS processes): lock-step equals the engine for every vendor mix,
# crashes and Ctrl-C tear down; the interop matrix (JUnit XML in the build folder).
add_test(NAME launch_lockstep_equals_run
         COMMAND ${CMAKE_SOURCE_DIR}/tests/launch_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR} 0)
set_tests_properties(launch_lockstep_equals_run PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS dds)
add_test(NAME launch_faults
         COMMAND ${CMAKE_SOURCE_DIR}/tests/fault_launch_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR} 14)
set_tests_properties(launch_faults PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS dds)
add_test(NAME launch_rogue
         COMMAND ${CMAKE_SOURCE_DIR}/tests/rogue_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR} 15)
set_tests_properties(launch_rogue PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS dds)
add_test(NAME launch_secure
         COMMAND ${CMAKE_SOURCE_DIR}/tests/secure_launch_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR} 19)
set_tests_properties(launch_secure PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS dds)
add_test(NAME launch_netns
         COMMAND ${CMAKE_SOURCE_DIR}/tests/netns_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR} 38)
set_tests_properties(launch_netns PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS dds SKIP_RETURN_CODE 77)
# docker-compose: an offline image, a small swarm, a depot container killed mid-run. Skipped (77)
# where no Docker daemon can run.
add_test(NAME docker_compose COMMAND ${CMAKE_SOURCE_DIR}/tests/docker_test.sh)
# Containers on a bridge of their own: they may run beside the unit tests (no DDS on loopback),
# one at a time (one daemon, one subnet).
set_tests_properties(docker_compose PROPERTIES TIMEOUT 1800 RESOURCE_LOCK docker LABELS docker SKIP_RETURN_CODE 77
                     ENVIRONMENT "SWARM_COMPOSE_FLAGS=--mode realtime --duration 40 --vendor mixed")
# The same with DDS Security: each container mounts its own certificate and key, and sees no other.
add_test(NAME docker_compose_secure COMMAND ${CMAKE_SOURCE_DIR}/tests/docker_test.sh)
set_tests_properties(docker_compose_secure PROPERTIES TIMEOUT 1800 RESOURCE_LOCK docker LABELS docker SKIP_RETURN_CODE 77
                     ENVIRONMENT "SWARM_COMPOSE_FLAGS=--mode realtime --duration 40 --vendor mixed --secure")
# Docker Swarm: a one-node swarm of the test's own, a stack in lock-step (the engine's log) and in
# real time with depot-0's task killed (swarm collect: nothing lost). Skipped (77) as above.
add_test(NAME docker_swarm_stack COMMAND ${CMAKE_SOURCE_DIR}/tests/docker_swarm_test.sh)
set_tests_properties(docker_swarm_stack PROPERTIES TIMEOUT 1200 RESOURCE_LOCK docker LABELS docker SKIP_RETURN_CODE 77)
add_test(NAME dds_interop COMMAND swarm interop --junit ${CMAKE_BINARY_DIR}/interop.xml --domain 20)
# Mostly waiting (5 s of CPU in 90): it may run beside the unit tests, which use no DDS, and the
# containers; every other DDS test runs alone.
set_tests_properties(dds_interop PROPERTIES TIMEOUT 900 LABELS dds RESOURCE_LOCK cpu_heavy)

# The live view in headless Chromium: a real-time launch with a depot killed, its replay, a
# lock-step launch watched (same event log), swarm run --view. Skipped (77) without Chromium.
add_test(NAME view_in_browser
         COMMAND ${CMAKE_SOURCE_DIR}/tests/view_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/view-test 16)
set_tests_properties(view_in_browser PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "dds;view"
                     SKIP_RETURN_CODE 77)

# A one-node Slurm cluster in a network namespace of its own: an experiment as an array of 3
# shards and the merge job (equal to one run), the GA as islands. Skipped (77) without Slurm.
add_test(NAME slurm_cluster
         COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/slurm-test)
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 300 LABELS slurm SKIP_RETURN_CODE 77)

# The experiment figures (plots/plot_experiment.py) from a committed runs.csv: PNG and PDF of each
# figure type. Skipped (77) without Debian's matplotlib.
add_test(NAME experiment_figures COMMAND ${CMAKE_SOURCE_DIR}/tests/plots_test.sh ${CMAKE_SOURCE_DIR}
                                         ${CMAKE_BINARY_DIR}/plots-test)
set_tests_properties(experiment_figures PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# plots/count_events.py (pickups and deliveries per run) against the runs' own runs.csv.
add_test(NAME count_events COMMAND ${CMAKE_SOURCE_DIR}/tests/count_events_test.sh
                                   $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}
                                   ${CMAKE_BINARY_DIR}/count-events-test)
set_tests_properties(count_events PROPERTIES TIMEOUT 120)

# The command line itself: exit codes and messages for bad input.
add_test(NAME cli_invalid_scenarios
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_invalid_scenarios PROPERTIES TIMEOUT 300)

include(GoogleTest)

add_library(lockstep_test_support STATIC
  support/trace_semantics.cpp
  support/replay_checker.cpp
  support/paths.cpp
  support/expect_valid_run.cpp
  support/reference_search.cpp
  support/random_scenario.cpp
  support/planner_checks.cpp
  support/lasso_eval.cpp
  support/lasso_checker.cpp
)
target_include_directories(lockstep_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_test_support PUBLIC lockstep::core lockstep::maps GTest::gtest
                      PRIVATE lockstep_warnings)
target_compile_definitions(lockstep_test_support PRIVATE
  LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCKSTEP_DATA_DIR="${LOCKSTEP_DATA_DIR}")

add_executable(core_tests
  core/syntax_test.cpp
  core/formula_test.cpp
  core/progression_test.cpp
  core/dfa_test.cpp
  core/workspace_test.cpp
  core/centralized_test.cpp
  core/selfish_test.cpp
  core/heuristic_test.cpp
  core/pick_walks_test.cpp
  core/sequence_bound_test.cpp
  core/decentralized_test.cpp
  core/delivery_exchange_test.cpp
  core/plan_improvement_test.cpp
  core/ordering_rounds_test.cpp
  core/help_protocol_test.cpp
  core/run_execution_test.cpp
  core/closed_loop_test.cpp
  core/state_table_test.cpp
  core/run_replay_test.cpp
  core/key_layout_test.cpp
  core/big_map_test.cpp
  core/planner_fuzz_test.cpp
  core/planner_findings_test.cpp
  core/suggest_test.cpp
  core/team_split_test.cpp
  core/team_bound_test.cpp
  core/batch_plan_test.cpp
  core/buchi_test.cpp
  core/lasso_plan_test.cpp
  core/lasso_team_test.cpp
  core/lasso_generated_test.cpp
  core/thread_pool_test.cpp
  core/action_order_test.cpp
)
target_link_libraries(core_tests PRIVATE lockstep_test_support GTest::gtest_main lockstep_warnings)
gtest_discover_tests(core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

add_executable(maps_tests
  maps/map_loader_test.cpp
  maps/scenario_loader_test.cpp
  maps/library_test.cpp
  maps/map_server_test.cpp
  maps/kiva_test.cpp
  maps/generator_test.cpp
  maps/physics_validation_test.cpp
  maps/scenario_faults_test.cpp
  maps/scenario_expect_test.cpp
  maps/suggestion_test.cpp
)
target_link_libraries(maps_tests PRIVATE lockstep_test_support GTest::gtest_main PkgConfig::STB lockstep_warnings)
gtest_discover_tests(maps_tests PROPERTIES LABELS maps DISCOVERY_TIMEOUT 60)

add_executable(render_tests
  render/map_image_test.cpp
  render/scene_test.cpp
  render/verdicts_test.cpp
  render/drawing_test.cpp
  render/outputs_test.cpp
  render/lasso_frames_test.cpp
  render/frame_update_test.cpp
)
target_link_libraries(render_tests PRIVATE lockstep::render lockstep_test_support GTest::gtest_main
                      PkgConfig::STB lockstep_warnings)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

add_executable(physics_tests
  physics/physical_checks.cpp
  physics/actuation_test.cpp
  physics/follower_test.cpp
  physics/closed_loop_test.cpp
  physics/faults_test.cpp
  physics/lasso_run_test.cpp
)
target_link_libraries(physics_tests PRIVATE lockstep::physics lockstep_test_support GTest::gtest_main
                      lockstep_warnings)
gtest_discover_tests(physics_tests PROPERTIES LABELS physics DISCOVERY_TIMEOUT 60)

add_executable(apps_tests
  apps/cli_test.cpp
  apps/check_test.cpp
  apps/cli_messages_test.cpp
  apps/lasso_cli_test.cpp
  apps/threads_test.cpp
)
target_link_libraries(apps_tests PRIVATE lockstep_test_support GTest::gtest_main lockstep_warnings)
target_compile_definitions(apps_tests PRIVATE LOCKSTEP_CLI="$<TARGET_FILE:lockstep>")
add_dependencies(apps_tests lockstep)
gtest_discover_tests(apps_tests PROPERTIES LABELS apps DISCOVERY_TIMEOUT 60)

# The library scenarios' expect: blocks, one test per scenario (lockstep check FILE), through
# the function the CMake package exports (cmake/lockstepScenarioTests.cmake).
lockstep_add_scenario_tests(${PROJECT_SOURCE_DIR}/maps/library PREFIX "library/" LABELS apps)

# The installed package: cmake --install into a temporary prefix, examples/embed built against
# it with find_package(lockstep) and with lockstep.pc, run on Example 2 (team cost 8).
add_test(NAME package.embed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/embed_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(package.embed PROPERTIES LABELS package TIMEOUT 900)

# make test's verdict (scripts/test) on stand-in stages: totals, skip reasons, the fuzz log.
add_test(NAME scripts.verdict
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/verdict_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.verdict PROPERTIES LABELS package)

# The team over a real MQTT broker: each test starts its own mosquitto on a free port of
# 127.0.0.1; the agents run as `lockstep agent` processes.
add_executable(net_tests
  net/wire_test.cpp
  net/same_answers_test.cpp
  net/robustness_test.cpp
  net/secure_test.cpp
)
target_link_libraries(net_tests PRIVATE lockstep::net lockstep_test_support GTest::gtest_main
                      lockstep_warnings)
target_compile_definitions(net_tests PRIVATE LOCKSTEP_CLI="$<TARGET_FILE:lockstep>")
add_dependencies(net_tests lockstep)
gtest_discover_tests(net_tests PROPERTIES LABELS net DISCOVERY_TIMEOUT 60 TIMEOUT 600)

# libFuzzer targets (clang): make fuzz
foreach(target ltl_parser_fuzz scenario_loader_fuzz map_server_fuzz)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE lockstep::core lockstep::maps lockstep_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(map_server_fuzz PRIVATE PkgConfig::STB)

# The planner checks of tests/support (no GoogleTest in them), for planner_fuzz and the long
# campaign planner_campaign.
add_library(lockstep_planner_checks STATIC
  ../tests/support/trace_semantics.cpp
  ../tests/support/replay_checker.cpp
  ../tests/support/reference_search.cpp
  ../tests/support/random_scenario.cpp
  ../tests/support/planner_checks.cpp
)
target_include_directories(lockstep_planner_checks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_planner_checks PUBLIC lockstep::core lockstep::maps
                      PRIVATE lockstep_warnings)
target_compile_definitions(lockstep_planner_checks PRIVATE
  LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(planner_fuzz planner_fuzz.cpp)
target_link_libraries(planner_fuzz PRIVATE lockstep_planner_checks lockstep_warnings)
target_link_options(planner_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(planner_campaign planner_campaign.cpp)
target_link_libraries(planner_campaign PRIVATE lockstep_planner_checks lockstep_warnings)

# The bus' message decoder (lockstep::net) on example-2's names.
add_executable(wire_decoder_fuzz wire_decoder_fuzz.cpp)
target_link_libraries(wire_decoder_fuzz PRIVATE lockstep::net lockstep::maps lockstep_warnings)
target_link_options(wire_decoder_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(wire_decoder_fuzz PRIVATE LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

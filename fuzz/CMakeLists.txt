# libFuzzer targets (clang): make fuzz
foreach(target ltl_parser_fuzz scenario_loader_fuzz map_server_fuzz)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE lockstep::core lockstep::maps lockstep_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(map_server_fuzz PRIVATE PkgConfig::STB)

add_executable(lockstep_bench
  search_bench.cpp
)
target_include_directories(lockstep_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_bench PRIVATE lockstep::core lockstep::maps benchmark::benchmark
                      lockstep_warnings)

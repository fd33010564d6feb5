add_executable(lockstep_bench
  search_bench.cpp
  decentralized_bench.cpp
  render_bench.cpp
  batch_bench.cpp
  bound_bench.cpp
  sequence_bench.cpp
  automata_bench.cpp
)
target_compile_definitions(lockstep_bench PRIVATE LOCKSTEP_DATA_DIR="${LOCKSTEP_DATA_DIR}"
                           LOCKSTEP_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/maps/library")
target_include_directories(lockstep_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_bench PRIVATE lockstep::core lockstep::maps lockstep::render
                      lockstep::physics
                      benchmark::benchmark
                      lockstep_warnings)

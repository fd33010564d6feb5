add_executable(lockstep
  main.cpp
  plan_output.cpp
  map_commands.cpp
  render_command.cpp
  simulate_command.cpp
  planning.cpp
)
target_include_directories(lockstep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep PRIVATE lockstep::core lockstep::maps lockstep::render lockstep::physics lockstep_warnings)

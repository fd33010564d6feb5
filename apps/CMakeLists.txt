find_package(Threads REQUIRED)

add_executable(lockstep
  main.cpp
  options.cpp
  planning.cpp
  plan_command.cpp
  plan_output.cpp
  map_commands.cpp
  render_command.cpp
  simulate_command.cpp
  scenario_check.cpp
  check_command.cpp
  bus_team.cpp
  agent_command.cpp
)
target_include_directories(lockstep PRIVATE ${PROJECT_SOURCE_DIR})
add_executable(lockstep::lockstep ALIAS lockstep)
target_link_libraries(lockstep PRIVATE lockstep::core lockstep::maps lockstep::render lockstep::physics lockstep::net Threads::Threads
                      $<BUILD_INTERFACE:lockstep_warnings>)

add_library(lockstep_maps
  diagnostic.cpp
  yaml_source.cpp
  map_loader.cpp
  map_yaml.cpp
  map_server.cpp
  kiva.cpp
  generator.cpp
  scenario_loader.cpp
  scenario_physics.cpp
  scenario_faults.cpp
)
add_library(lockstep::maps ALIAS lockstep_maps)
target_include_directories(lockstep_maps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_maps PUBLIC lockstep::core PRIVATE yaml-cpp PkgConfig::STB lockstep_warnings)

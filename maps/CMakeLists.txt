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
  scenario_expect.cpp
)
add_library(lockstep::maps ALIAS lockstep_maps)
target_include_directories(lockstep_maps PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lockstep>)
target_link_libraries(lockstep_maps PUBLIC lockstep::core PRIVATE yaml-cpp PkgConfig::STB $<BUILD_INTERFACE:lockstep_warnings>)

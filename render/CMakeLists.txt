
add_library(lockstep_render
  map_image.cpp
)
add_library(lockstep::render ALIAS lockstep_render)
target_include_directories(lockstep_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_render PUBLIC lockstep::core PRIVATE PkgConfig::STB lockstep_warnings)

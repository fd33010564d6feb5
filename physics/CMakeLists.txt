find_package(box2d CONFIG QUIET)
if(NOT TARGET box2d::box2d)
  find_library(BOX2D_LIBRARY box2d REQUIRED)
  add_library(box2d::box2d UNKNOWN IMPORTED)
  set_target_properties(box2d::box2d PROPERTIES IMPORTED_LOCATION ${BOX2D_LIBRARY})
endif()

add_library(lockstep_physics
  world.cpp
  controller.cpp
  actuation.cpp
  follower.cpp
  traffic.cpp
  closed_loop.cpp
  keep_out.cpp
  lasso_run.cpp
  record.cpp
)
add_library(lockstep::physics ALIAS lockstep_physics)
target_include_directories(lockstep_physics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lockstep>)
target_link_libraries(lockstep_physics PUBLIC lockstep::core PRIVATE box2d::box2d $<BUILD_INTERFACE:lockstep_warnings>)

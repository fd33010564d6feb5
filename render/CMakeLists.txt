
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GL REQUIRED IMPORTED_TARGET gl)
find_package(Threads REQUIRED)

add_library(lockstep_render
  map_image.cpp
  font.cpp
  gl_painter.cpp
  layout.cpp
  labels.cpp
  legend.cpp
  keep_out_regions.cpp
  run_notes.cpp
  image_ops.cpp
  svg.cpp
  figures.cpp
  gl_context.cpp
  frame_update.cpp
  scene.cpp
  timeline.cpp
  sampled_motion.cpp
  video.cpp
  render_run.cpp
)
add_library(lockstep::render ALIAS lockstep_render)
target_include_directories(lockstep_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lockstep>)
target_link_libraries(lockstep_render PUBLIC lockstep::core PRIVATE PkgConfig::STB PkgConfig::OSMESA PkgConfig::EGL PkgConfig::GL Threads::Threads
                      $<BUILD_INTERFACE:lockstep_warnings>)

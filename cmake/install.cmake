# Install rules, the CMake package, lockstep.pc and the Debian package (cpack -G DEB).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LOCKSTEP_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/lockstep")
set_target_properties(lockstep_core PROPERTIES EXPORT_NAME core)
set_target_properties(lockstep_maps PROPERTIES EXPORT_NAME maps)
set_target_properties(lockstep_physics PROPERTIES EXPORT_NAME physics)
set_target_properties(lockstep_render PROPERTIES EXPORT_NAME render)

install(TARGETS lockstep lockstep_core lockstep_maps lockstep_physics lockstep_render
        EXPORT lockstepTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Headers keep the source tree's layout: #include "core/model/problem.hpp" finds
# include/lockstep/core/model/problem.hpp (the targets' include directory is include/lockstep).
foreach(module core maps physics render)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${module}/"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/lockstep/${module}"
          FILES_MATCHING PATTERN "*.hpp" PATTERN "library" EXCLUDE)
endforeach()

# The scenario library (the thesis examples and their maps, with their expect: blocks and records).
# The tree keeps the source layout (maps/library next to data/), so that the library's
# relative map paths (../../data/movingai/...) resolve in the installed tree too.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/maps/library/"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/lockstep/maps/library")
# The public benchmark map the library uses (its source and licence: data/README.md).
install(FILES "${PROJECT_SOURCE_DIR}/data/movingai/warehouse-10-20-10-2-1.map"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/lockstep/data/movingai")
install(FILES "${PROJECT_SOURCE_DIR}/data/README.md"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/lockstep/data")

install(EXPORT lockstepTargets NAMESPACE lockstep:: DESTINATION "${LOCKSTEP_CMAKE_DIR}")
configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/lockstepConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/lockstepConfig.cmake"
                              INSTALL_DESTINATION "${LOCKSTEP_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/lockstepConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/lockstepConfig.cmake"
              "${PROJECT_BINARY_DIR}/lockstepConfigVersion.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/lockstepScenarioTests.cmake"
        DESTINATION "${LOCKSTEP_CMAKE_DIR}")

# lockstep.pc finds the prefix from its own place (relocatable: any --prefix, the .deb's /usr).
file(RELATIVE_PATH LOCKSTEP_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file("${CMAKE_CURRENT_LIST_DIR}/lockstep.pc.in" "${PROJECT_BINARY_DIR}/lockstep.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/lockstep.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")

# cpack -G DEB (from the build folder): one package with the command, the static libraries,
# the headers and the CMake and pkg-config files; it depends on the -dev packages whose
# headers the installed headers include and whose libraries the static libraries need.
set(CPACK_PACKAGE_NAME lockstep)
set(CPACK_PACKAGE_VENDOR "lockstep")
set(CPACK_PACKAGE_CONTACT "lockstep maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Multi-robot pick-up and delivery under co-safe LTL specifications")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev, libyaml-cpp-dev, libbox2d-dev, libosmesa6-dev, libegl-dev, libgl-dev, libstb-dev, libmosquitto-dev, pkg-config")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
include(CPack)

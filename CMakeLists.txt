cmake_minimum_required(VERSION 3.22)
project(lockstep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LOCKSTEP_WERROR "Treat warnings as errors" OFF)
option(LOCKSTEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOCKSTEP_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(LOCKSTEP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LOCKSTEP_BUILD_BENCH "Build the Google Benchmark figures" ON)
set(LOCKSTEP_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH
    "Folder with the test vectors and benchmark maps (data/ of the repository)")

# Warnings for the project's own targets only.
add_library(lockstep_warnings INTERFACE)
target_compile_options(lockstep_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast
                       # GCC 12 reports false -Wrestrict positives inside std::string.
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(LOCKSTEP_WERROR)
  target_compile_options(lockstep_warnings INTERFACE -Werror)
endif()

if(LOCKSTEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LOCKSTEP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)  # stb_image, stb_image_write, stb_truetype

include(GNUInstallDirs)
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(net)
add_subdirectory(apps)
include(cmake/lockstepScenarioTests.cmake)
include(cmake/install.cmake)

if(LOCKSTEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LOCKSTEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(LOCKSTEP_FUZZ)
  add_subdirectory(fuzz)
endif()

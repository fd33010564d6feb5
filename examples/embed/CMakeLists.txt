# A program of one's own on top of an installed lockstep:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-embed && build-embed/embed maps/library/example-2.yaml
# With -DEMBED_SCENARIOS=DIR, ctest in build-embed also runs the scenarios under DIR that have
# an expect: block (lockstep check, through the installed lockstep command).
cmake_minimum_required(VERSION 3.22)
project(lockstep_embed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lockstep 0.1 REQUIRED)

add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE lockstep::maps lockstep::core)

set(EMBED_SCENARIOS "" CACHE PATH "Folder of regression scenarios to register as CTest tests")
if(EMBED_SCENARIOS)
  enable_testing()
  lockstep_add_scenario_tests(${EMBED_SCENARIOS})
endif()

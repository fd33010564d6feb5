# lockstep_add_scenario_tests(DIR [PREFIX NAME] [COMMAND EXE] [LABELS L...])
#
# Registers one CTest test per scenario file under DIR (recursively, *.yaml and *.yml) that has
# an `expect:` block: the test runs `lockstep check FILE` and passes when every expectation of
# the file holds. Files without `expect:` (maps, scenarios without expectations) are left out.
# The test is called PREFIX + the file's path relative to DIR (PREFIX defaults to "scenario/").
# COMMAND is the lockstep executable (default: the target lockstep::lockstep of the package, or
# the project's own `lockstep` target when it is built in the same tree).
function(lockstep_add_scenario_tests dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PREFIX;COMMAND" "LABELS")
  if(NOT DEFINED arg_PREFIX)
    set(arg_PREFIX "scenario/")
  endif()
  if(arg_COMMAND)
    set(command "${arg_COMMAND}")
  elseif(TARGET lockstep::lockstep)
    set(command "$<TARGET_FILE:lockstep::lockstep>")
  elseif(TARGET lockstep)
    set(command "$<TARGET_FILE:lockstep>")
  else()
    message(FATAL_ERROR "lockstep_add_scenario_tests: no lockstep executable (give COMMAND)")
  endif()
  get_filename_component(dir "${dir}" ABSOLUTE)
  # The scenarios are data found at configure time, not sources; CONFIGURE_DEPENDS notices new ones.
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${dir}/*.yaml" "${dir}/*.yml")
  list(SORT files)
  foreach(file IN LISTS files)
    file(STRINGS "${file}" expect REGEX "^expect:")
    if(NOT expect)
      continue()
    endif()
    file(RELATIVE_PATH name "${dir}" "${file}")
    add_test(NAME "${arg_PREFIX}${name}" COMMAND "${command}" check "${file}")
    if(arg_LABELS)
      set_tests_properties("${arg_PREFIX}${name}" PROPERTIES LABELS "${arg_LABELS}")
    endif()
  endforeach()
endfunction()

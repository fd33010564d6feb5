add_library(lockstep_core
  ltl/syntax.cpp
  ltl/formula.cpp
  ltl/translate.cpp
  ltl/dfa.cpp
  model/workspace.cpp
  model/problem.cpp
  model/run.cpp
  io/json_writer.cpp
  search/huge_page_allocator.cpp
  search/joint_search.cpp
  search/lower_bound.cpp
  search/task_tables.cpp
  baseline/centralized.cpp
  plan/robot_plan.cpp
  coord/ordering.cpp
  coord/messages.cpp
  coord/bus.cpp
  coord/agent.cpp
  coord/decentralized.cpp
)
add_library(lockstep::core ALIAS lockstep_core)
target_include_directories(lockstep_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_core PUBLIC Eigen3::Eigen PRIVATE lockstep_warnings)

add_library(lockstep_core
  base/suggest.cpp
  base/thread_pool.cpp
  ltl/syntax.cpp
  ltl/formula.cpp
  ltl/translate.cpp
  ltl/dfa.cpp
  ltl/buchi.cpp
  model/workspace.cpp
  model/problem.cpp
  model/run.cpp
  model/run_replay.cpp
  model/team_split.cpp
  io/json_writer.cpp
  search/huge_page_allocator.cpp
  search/action_order.cpp
  search/joint_search.cpp
  search/walk_bound.cpp
  search/lower_bound.cpp
  search/sequence_bound.cpp
  search/pick_walks.cpp
  search/team_bound.cpp
  search/task_tables.cpp
  search/team_graph.cpp
  search/lasso_search.cpp
  baseline/centralized.cpp
  baseline/selfish_lasso.cpp
  plan/robot_plan.cpp
  plan/delivery_order.cpp
  plan/batch_plan.cpp
  plan/sub_problem.cpp
  plan/robot_lasso.cpp
  plan/lassos_in_turn.cpp
  plan/lasso_score.cpp
  coord/ordering.cpp
  coord/messages.cpp
  coord/bus.cpp
  coord/ordering_rounds.cpp
  coord/help_protocol.cpp
  coord/run_execution.cpp
  coord/agent.cpp
  coord/team.cpp
  coord/decentralized.cpp
  coord/delivery_exchange.cpp
  coord/plan_improvement.cpp
  coord/lasso_team.cpp
)
add_library(lockstep::core ALIAS lockstep_core)
target_include_directories(lockstep_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lockstep>)
# PUBLIC: core/model/workspace.hpp includes <Eigen/Core> (world coordinates are
# Eigen::Vector2d), so every module linking lockstep::core gets Eigen; the top-level
# CMakeLists.txt finds it (find_package(Eigen3 REQUIRED NO_MODULE)).
target_link_libraries(lockstep_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE $<BUILD_INTERFACE:lockstep_warnings>)

# stringnet::controllers: behaviours on plain data (no Box2D): attacker swarm, StringNet phases,
# formations, finite-time tracking, DBSCAN, C2GAP assignment solvers (exact, GLPK milp, hierarchical),
# the thread pool of the attacker control (std::thread).
stringnet_library(controllers)
target_link_libraries(stringnet_controllers PUBLIC stringnet::model PRIVATE glpk::glpk Eigen3::Eigen
                      Threads::Threads)

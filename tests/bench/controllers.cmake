# Controller benchmarks (docs/benchmarks.md "Assignment" and "DBSCAN"): their own executables.
#   assign_bench: C20 Fig. 2, run time and % cost error of exact / milp / hierarchical;
#                 plot_assign.py draws its CSV.
#   dbscan_bench: grid DBSCAN on Gaussian blobs and uniform noise; dbscan_sklearn.py runs it
#                 against scikit-learn.
add_executable(assign_bench ${CMAKE_CURRENT_LIST_DIR}/assign_bench.cpp)
target_link_libraries(assign_bench PRIVATE stringnet::controllers)
target_include_directories(assign_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR})
stringnet_warnings(assign_bench)
add_executable(dbscan_bench ${CMAKE_CURRENT_LIST_DIR}/dbscan_bench.cpp)
target_link_libraries(dbscan_bench PRIVATE stringnet::controllers)
stringnet_warnings(dbscan_bench)

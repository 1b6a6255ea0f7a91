# Scenario files (sandbox/src/scenario_file.cpp): load and validate. Included from
# tests/sandbox/CMakeLists.txt. The loader is compiled on its own here (it needs the model
# headers, nlohmann_json, the controller registry for controllers.* and the barrier-model
# registry of stringnet::physics for strings.model), so this test does not wait for the rest of
# stringnet::sandbox.
add_library(stringnet_scenario_file_obj STATIC ${PROJECT_SOURCE_DIR}/sandbox/src/scenario_file.cpp)
target_include_directories(stringnet_scenario_file_obj PUBLIC ${PROJECT_SOURCE_DIR}/sandbox/include)
target_link_libraries(stringnet_scenario_file_obj PUBLIC stringnet::model stringnet::controllers
                      stringnet::physics nlohmann_json::nlohmann_json)
stringnet_warnings(stringnet_scenario_file_obj)

stringnet_add_test(test_scenario_file
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario_file.cpp
  LIBS stringnet_scenario_file_obj
  LABELS sandbox)

# stringnet::model: the plain data shared by all (header-only, depends on nothing of ours).
add_library(stringnet_model INTERFACE)
add_library(stringnet::model ALIAS stringnet_model)
target_include_directories(stringnet_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stringnet_model INTERFACE nlohmann_json::nlohmann_json)
target_compile_features(stringnet_model INTERFACE cxx_std_20)

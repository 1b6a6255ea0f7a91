# stringnet::model: the plain data shared by all (header-only, depends on nothing of ours).
add_library(stringnet_model INTERFACE)
add_library(stringnet::model ALIAS stringnet_model)
set_target_properties(stringnet_model PROPERTIES EXPORT_NAME model)
target_include_directories(stringnet_model INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stringnet_model INTERFACE nlohmann_json::nlohmann_json)
target_compile_features(stringnet_model INTERFACE cxx_std_20)

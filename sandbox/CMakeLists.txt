# stringnet::sandbox: scenario files, the step loop, the recorder, the CLI `stringnet`.
stringnet_library(sandbox EXCLUDE ".*/main\\.cpp$")
target_link_libraries(stringnet_sandbox
  PUBLIC stringnet::model stringnet::physics stringnet::controllers stringnet::render
         CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(stringnet_sandbox PRIVATE STRINGNET_VERSION="${PROJECT_VERSION}"
                           STRINGNET_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(stringnet src/main.cpp)
target_link_libraries(stringnet PRIVATE stringnet::sandbox)
target_compile_definitions(stringnet PRIVATE STRINGNET_VERSION="${PROJECT_VERSION}")
# build/stringnet, where the README and scripts/demo call it.
set_target_properties(stringnet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
stringnet_warnings(stringnet)

find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable.
add_library(stringnet_catch_main STATIC catch_main.cpp)
target_link_libraries(stringnet_catch_main PUBLIC Catch2::Catch2)

# stringnet_add_test(NAME sources... LIBS libs... LABELS labels...)
function(stringnet_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stringnet_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    STRINGNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STRINGNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  stringnet_warnings(${name})
  # Catch2's discovery flattens a list-valued property (only the first label would survive), so
  # the labels are set by a CTest include that runs after the discovered tests are defined.
  catch_discover_tests(${name})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake
       "set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

if(STRINGNET_TESTS)
  foreach(area physics controllers render sandbox install python)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
      add_subdirectory(${area})
    endif()
  endforeach()
endif()
if(STRINGNET_BENCHMARKS)
  add_subdirectory(bench)
endif()

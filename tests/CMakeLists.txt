find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable.
# It also gives the tests skip.hpp: a test case that cannot run here exits with 77, which ctest
# reports as skipped (SKIP_RETURN_CODE below), never as passed.
add_library(stringnet_catch_main STATIC catch_main.cpp)
target_link_libraries(stringnet_catch_main PUBLIC Catch2::Catch2)
target_include_directories(stringnet_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(STRINGNET_SKIP_RETURN_CODE 77)  # skip.hpp kSkipReturnCode

# stringnet_add_test(NAME sources... LIBS libs... LABELS labels...)
function(stringnet_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stringnet_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    STRINGNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STRINGNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Assertions stay on in the tests whatever the build type (Release defines NDEBUG).
  target_compile_options(${name} PRIVATE -UNDEBUG)
  stringnet_warnings(${name})
  # Catch2's discovery flattens a list-valued property (only the first label would survive), so
  # the labels are set by a CTest include that runs after the discovered tests are defined.
  catch_discover_tests(${name} PROPERTIES SKIP_RETURN_CODE ${STRINGNET_SKIP_RETURN_CODE})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake
       "set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

if(STRINGNET_TESTS)
  add_subdirectory(physics)
  add_subdirectory(controllers)
  add_subdirectory(render)
  add_subdirectory(sandbox)
  add_subdirectory(docs)
  add_subdirectory(install)
  add_subdirectory(python)
endif()
if(STRINGNET_BENCHMARKS)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
project(stringnet VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Physics sandbox for multi-swarm StringNet herding (Box2D, GLPK, OSMesa)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)  # install layout (cmake/install.cmake)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRINGNET_TESTS "Build the Catch2 tests" ON)
option(STRINGNET_EXAMPLES "Build the examples (run as smoke tests)" ON)
option(STRINGNET_BENCHMARKS "Build the benchmarks under tests/bench" ON)
option(STRINGNET_RENDER "Render frames with OSMesa (else a null renderer)" ON)
option(STRINGNET_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(STRINGNET_WERROR "Treat warnings as errors (on in CI)" OFF)
option(STRINGNET_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)
# The Python module (python/CMakeLists.txt) is for Debian's own python3, the interpreter that
# python3-numpy and python3-pybind11 install into, not whichever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(STRINGNET_PYTHON "Build the Python module (pybind11; python/)" ${pybind11_FOUND})
if(STRINGNET_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries are linked into the module
endif()
if(DEFINED ENV{CI})
  set(STRINGNET_WERROR ON)
endif()

# Determinism: no FMA contraction, no fast-math, so the same binary gives bit-identical runs.
add_compile_options(-ffp-contract=off -fno-fast-math)
set(STRINGNET_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
if(STRINGNET_WERROR)
  list(APPEND STRINGNET_WARNINGS -Werror)
endif()
if(STRINGNET_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC's -Wmaybe-uninitialized is unreliable under -fsanitize=address (false reports inside
  # libstdc++'s <regex> and <functional> at -O1); the Release build keeps the warning. (GCC
  # only: clang, which builds the fuzz targets, has no such warning.)
  list(APPEND STRINGNET_WARNINGS -Wno-maybe-uninitialized)
endif()
if(STRINGNET_SANITIZE OR STRINGNET_FUZZ)
  # ASan and UBSan. A report must fail the test that triggers it: UBSan aborts instead of
  # printing and going on.
  set(sanitizers address,undefined)
  if(STRINGNET_FUZZ)
    set(sanitizers fuzzer-no-link,${sanitizers})  # coverage for libFuzzer everywhere
  endif()
  add_compile_options(-fsanitize=${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only, nothing is downloaded.
find_package(box2d 2.4 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)  # FindGLPK, FindOSMesa
find_package(GLPK REQUIRED)
find_package(PNG REQUIRED)
if(STRINGNET_RENDER)
  find_package(OSMesa REQUIRED)
  find_package(Freetype REQUIRED)
endif()

# Helper: apply the project's warnings to a target.
function(stringnet_warnings target)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${target} PRIVATE ${STRINGNET_WARNINGS})
  endif()
endfunction()

# stringnet_library(NAME [EXCLUDE regex]): library stringnet_NAME (alias stringnet::NAME) from the
# folder's src/*.cpp, public headers in include/.
function(stringnet_library name)
  cmake_parse_arguments(L "" "EXCLUDE" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(L_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${L_EXCLUDE}")
  endif()
  add_library(stringnet_${name} ${sources})
  add_library(stringnet::${name} ALIAS stringnet_${name})
  set_target_properties(stringnet_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(stringnet_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  stringnet_warnings(stringnet_${name})
endfunction()

add_subdirectory(sandbox/model)
add_subdirectory(physics)
add_subdirectory(controllers)
add_subdirectory(render)
add_subdirectory(sandbox)
if(STRINGNET_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)

if(STRINGNET_TESTS OR STRINGNET_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STRINGNET_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(STRINGNET_EXAMPLES)
  enable_testing()
  add_subdirectory(examples)
endif()

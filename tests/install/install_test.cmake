# ctest install.consumer: installs the build into a fresh prefix, builds tests/install/consumer
# against it with find_package(stringnet CONFIG) and runs it; then builds the same source with
# pkg-config (stringnet.pc) and runs that too; then the installed CLI's --version.
#   cmake -DBUILD=... -DSOURCE=... -DWORK=... -DSCENARIO=... -DCXX=... [-DLAUNCHER=...] -P install_test.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

run(${CMAKE_COMMAND} -S ${SOURCE}/consumer -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
run(${CMAKE_COMMAND} --build ${WORK}/build -j2)
run(${WORK}/build/consumer ${SCENARIO} ${WORK}/run-cmake 20)

find_program(PKG_CONFIG pkg-config REQUIRED)
file(GLOB_RECURSE pc ${prefix}/*/stringnet.pc)
get_filename_component(pc_dir "${pc}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs stringnet OUTPUT_VARIABLE flags
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs stringnet failed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${LAUNCHER} ${CXX} -std=c++20 -O1 ${SOURCE}/consumer/consumer.cpp -o ${WORK}/consumer-pc ${flags})
run(${WORK}/consumer-pc ${SCENARIO} ${WORK}/run-pc 20)

run(${prefix}/bin/stringnet --version)

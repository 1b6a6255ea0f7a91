# `cmake --install BUILD [--prefix P]`: the static libraries, the public headers, the CLI, the
# CMake package (lib/cmake/stringnet: find_package(stringnet CONFIG)), stringnet.pc, and in
# share/stringnet the scenarios, the sample inputs and the plot script. Included by the
# top-level CMakeLists.txt after the libraries.
include(CMakePackageConfigHelpers)

set(STRINGNET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stringnet)
set(STRINGNET_LIBS stringnet_model stringnet_physics stringnet_controllers stringnet_render
                   stringnet_sandbox)
install(TARGETS ${STRINGNET_LIBS} EXPORT stringnetTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS stringnet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir sandbox/model physics/include controllers/include render/include sandbox/include)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/stringnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT stringnetTargets NAMESPACE stringnet:: DESTINATION ${STRINGNET_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/stringnetConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/stringnetConfig.cmake
                              INSTALL_DESTINATION ${STRINGNET_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/stringnetConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/stringnetConfig.cmake
              ${PROJECT_BINARY_DIR}/stringnetConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindGLPK.cmake ${CMAKE_CURRENT_LIST_DIR}/FindOSMesa.cmake
        DESTINATION ${STRINGNET_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place, so `--prefix` at install time
# works. Static libraries: every dependency is in Libs/Requires, not in the .private fields.
file(RELATIVE_PATH STRINGNET_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" STRINGNET_PC_TO_PREFIX "${STRINGNET_PC_TO_PREFIX}")
set(STRINGNET_PC_REQUIRES "box2d eigen3 nlohmann_json CLI11 libpng")
set(STRINGNET_PC_CFLAGS "")
set(STRINGNET_PC_LIBS "-lglpk -pthread")
if(STRINGNET_RENDER)
  string(APPEND STRINGNET_PC_REQUIRES " osmesa freetype2")
  set(STRINGNET_PC_CFLAGS "-DSTRINGNET_HAVE_OSMESA=1")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/stringnet.pc.in ${PROJECT_BINARY_DIR}/stringnet.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/stringnet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenarios ${PROJECT_SOURCE_DIR}/assets/inputs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stringnet)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_run.py ${PROJECT_SOURCE_DIR}/tools/plot_sweep.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stringnet)  # found by `stringnet plot` and `sweep` (program.hpp)

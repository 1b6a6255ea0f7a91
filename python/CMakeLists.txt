# The Python package `stringnet` (docs/python.md): the pybind11 extension _stringnet plus the
# pure-Python modules of python/stringnet/, assembled in build/python/stringnet/ so that
# `PYTHONPATH=build/python python3 -c "import stringnet"` works from the build tree.
set(STRINGNET_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/stringnet)

# NO_EXTRAS: no LTO (the link would take minutes on the shared 2 cores) and no strip.
pybind11_add_module(_stringnet MODULE NO_EXTRAS src/bindings.cpp src/py_simulation.cpp)
target_link_libraries(_stringnet PRIVATE stringnet::sandbox)
set_target_properties(_stringnet PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${STRINGNET_PYTHON_DIR})
stringnet_warnings(_stringnet)

set(STRINGNET_PY_SOURCES __init__.py env.py runs.py)
set(copied)
foreach(f ${STRINGNET_PY_SOURCES})
  add_custom_command(OUTPUT ${STRINGNET_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/stringnet/${f}
            ${STRINGNET_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stringnet/${f})
  list(APPEND copied ${STRINGNET_PYTHON_DIR}/${f})
endforeach()
add_custom_target(stringnet_python ALL DEPENDS ${copied} _stringnet)

# `cmake --install`: into PREFIX/lib/python3.X/dist-packages, which Debian's python3 has on
# sys.path for the prefixes /usr/local (the default) and /usr.
set(STRINGNET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the stringnet package (relative: to the prefix)")
install(TARGETS _stringnet LIBRARY DESTINATION ${STRINGNET_PYTHON_INSTALL_DIR}/stringnet)
install(FILES ${copied} DESTINATION ${STRINGNET_PYTHON_INSTALL_DIR}/stringnet)

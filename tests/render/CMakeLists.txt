# Render tests: draw list and camera (no OpenGL), PNG I/O, the OSMesa rasteriser and frame sink,
# the golden frames (visual regression; STRINGNET_UPDATE_GOLDEN=1 rewrites assets/golden/), and
# `stringnet render` on a recorded run.
stringnet_add_test(test_render_draw_list SOURCES test_draw_list.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_png SOURCES test_png.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_raster SOURCES test_raster.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_golden SOURCES test_golden.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_cmd SOURCES test_cmd_render.cpp LIBS stringnet::sandbox LABELS render)

# Catch's test discovery flattens a list-valued LABELS property, so the second label of the golden
# tests is set by a CTest include that runs after the discovered tests are defined.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/golden_labels.cmake
     "set_tests_properties(\${test_render_golden_TESTS} PROPERTIES LABELS \"render;golden\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/golden_labels.cmake)

# Render tests: draw list and camera (no OpenGL), PNG I/O, the OSMesa rasteriser and frame sink,
# the golden frames (visual regression; STRINGNET_UPDATE_GOLDEN=1 rewrites assets/golden/), and
# `stringnet render` on a recorded run.
stringnet_add_test(test_render_draw_list SOURCES test_draw_list.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_png SOURCES test_png.cpp LIBS stringnet::render LABELS render)
# The internal headers they test (mesh.hpp, insets.hpp, png_writer.hpp) are in render/src/.
target_include_directories(test_render_draw_list PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
target_include_directories(test_render_png PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
stringnet_add_test(test_render_raster SOURCES test_raster.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_compare SOURCES test_compare.cpp LIBS stringnet::render LABELS render)
stringnet_add_test(test_render_golden SOURCES test_golden.cpp LIBS stringnet::render LABELS render golden)
stringnet_add_test(test_render_cmd SOURCES test_cmd_render.cpp LIBS stringnet::sandbox LABELS render)
stringnet_add_test(test_render_golden_paper SOURCES test_golden_paper.cpp LIBS stringnet::sandbox
                   LABELS render golden)

# stringnet::render: draw list -> OSMesa rasteriser -> PNG writer; a null renderer without OSMesa.
stringnet_library(render)
target_link_libraries(stringnet_render PUBLIC stringnet::model PRIVATE PNG::PNG Threads::Threads)
if(STRINGNET_RENDER)
  target_link_libraries(stringnet_render PRIVATE PkgConfig::OSMESA Freetype::Freetype)
  target_compile_definitions(stringnet_render PUBLIC STRINGNET_HAVE_OSMESA=1)
endif()

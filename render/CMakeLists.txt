# stringnet::render: draw list -> OSMesa rasteriser -> PNG writer; a null renderer without OSMesa.
stringnet_library(render)
target_link_libraries(stringnet_render PUBLIC stringnet::model PRIVATE PNG::PNG Threads::Threads)
if(STRINGNET_RENDER)
  # GL entry points above 1.1 are fetched with OSMesaGetProcAddress; libOSMesa itself exports
  # the GL 1.1 ones, so no separate libGL is linked.
  target_link_libraries(stringnet_render PRIVATE PkgConfig::OSMESA Freetype::Freetype)
  target_compile_definitions(stringnet_render PUBLIC STRINGNET_HAVE_OSMESA=1)
  target_compile_definitions(stringnet_render PRIVATE STRINGNET_HAVE_FREETYPE=1)
endif()

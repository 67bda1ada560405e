# edi_render: pictures of episodes. It only reads the world (edi_engine) and the mind's
# state (edi_behaviors); it may use OSMesa, libpng, libdeflate and FreeType. Nothing depends on it but
# the app and the tests.
add_library(edi_render
  src/canvas.cpp
  src/gl_context.cpp
  src/png.cpp
  src/recorder.cpp
  src/run_deflate.cpp
  src/scene.cpp
)
target_include_directories(edi_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Link only OSMesa for GL: libOpenGL (glvnd) first makes glGetString return NULL.
target_link_libraries(edi_render PUBLIC edi_engine PRIVATE PNG::PNG PkgConfig::LIBDEFLATE PkgConfig::OSMESA Freetype::Freetype)
edi_target_warnings(edi_render)

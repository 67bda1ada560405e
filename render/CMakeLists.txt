# edi_render: pictures of episodes. It only reads the world (edi_engine) and the mind's
# state (edi_behaviors); it may use OSMesa, libpng, libdeflate and FreeType. Nothing depends on it but
# the app and the tests.

# The episode player, assets/viewer/episode.html, built into the library as a string.
set(EDI_VIEWER_SOURCE ${PROJECT_SOURCE_DIR}/assets/viewer/episode.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EDI_VIEWER_SOURCE})
file(READ ${EDI_VIEWER_SOURCE} EDI_VIEWER_HTML)
configure_file(src/viewer_template.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp @ONLY)

add_library(edi_render
  src/canvas.cpp
  src/gl_context.cpp
  src/hud.cpp
  src/layout.cpp
  src/png.cpp
  src/recorder.cpp
  src/run_deflate.cpp
  src/scene.cpp
  src/summary.cpp
  src/viewer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp
)
target_include_directories(edi_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Link only OSMesa for GL: libOpenGL (glvnd) first makes glGetString return NULL.
target_link_libraries(edi_render PUBLIC edi_engine PRIVATE PNG::PNG PkgConfig::LIBDEFLATE PkgConfig::OSMESA Freetype::Freetype)
edi_target_warnings(edi_render)

# edi_render: pictures of episodes. It only reads the world (edi_engine) and a mind through
# the core's read-only view (MindView, MindInspection), never a concrete mind; it may use
# OSMesa, libpng, libdeflate and FreeType. Nothing depends on it but the app and the tests.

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
# The PNG encoder's inner loop again with AVX2 (32 bytes compared at a time), which
# run_deflate.cpp calls only where the processor has it: frames are the same bytes either way.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 EDI_HAVE_MAVX2)
if(EDI_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(edi_render PRIVATE src/run_deflate_avx2.cpp)
  set_source_files_properties(src/run_deflate_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(edi_render PRIVATE EDI_RUN_DEFLATE_AVX2)
endif()

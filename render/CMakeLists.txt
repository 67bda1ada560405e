# edi_render: pictures of episodes. It only reads the world (edi_engine) and the mind's
# state (edi_behaviors); it may use OSMesa, libpng and FreeType. Nothing depends on it but
# the app and the tests.
add_library(edi_render
  src/png.cpp
)
target_include_directories(edi_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(edi_render PUBLIC edi_engine PRIVATE PNG::PNG)
edi_target_warnings(edi_render)

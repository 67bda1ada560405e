# edi_engine: the office world (Box2D), sensors, level loading and episodes.
# It may depend on edi_core (the mind interface it hosts minds through), Box2D, Eigen,
# nlohmann-json and valijson; never on a mind (behaviors/), rendering or the app (app/).

# The level schema is compiled in, so `edi` validates levels from any directory.
set(EDI_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/levels/level.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EDI_SCHEMA_FILE})
file(READ ${EDI_SCHEMA_FILE} EDI_SCHEMA_TEXT)
configure_file(src/level_schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/level_schema_text.cpp @ONLY)

# One file a system or a concept (src/NAME.cpp): a new one is picked up without an edit here
# (docs/recipes.md). Box2D's timer is not the library's own: see below.
file(GLOB EDI_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM EDI_ENGINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/box2d_timer.cpp)
add_library(edi_engine ${EDI_ENGINE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/level_schema_text.cpp)
target_include_directories(edi_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Box2D is private: nothing above the engine (render, the app) sees its types.
target_link_libraries(edi_engine
  PUBLIC edi_core nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d valijson)
edi_target_warnings(edi_engine)
# Box2D's profiling timer, made free (see the file): in every program that links the engine.
target_sources(edi_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/box2d_timer.cpp)

# edi_engine: the office world (Box2D), sensors, level loading and episodes.
# It may depend on edi_core (the mind interface it hosts minds through), Box2D, Eigen,
# nlohmann-json and valijson; never on a mind (behaviors/), rendering or the app (app/).

# The level schema is compiled in, so `edi` validates levels from any directory.
set(EDI_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/levels/level.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EDI_SCHEMA_FILE})
file(READ ${EDI_SCHEMA_FILE} EDI_SCHEMA_TEXT)
configure_file(src/level_schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/level_schema_text.cpp @ONLY)

add_library(edi_engine
  src/atomic_file.cpp
  src/batch.cpp
  src/cup.cpp
  src/doors.cpp
  src/drive.cpp
  src/episode.cpp
  src/json_source.cpp
  src/level_geometry.cpp
  src/disturbances.cpp
  src/level_loader.cpp
  src/level_parse.cpp
  src/level_schema.cpp
  src/level_semantics.cpp
  src/level_transform.cpp
  src/generator.cpp
  src/mind_host.cpp
  src/odometry.cpp
  src/people.cpp
  src/prior_map.cpp
  src/reachability.cpp
  src/rng.cpp
  src/scoring.cpp
  src/sonar.cpp
  src/sonar_scene.cpp
  src/trace.cpp
  src/world.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/level_schema_text.cpp
)
target_include_directories(edi_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Box2D is private: nothing above the engine (render, the app) sees its types.
target_link_libraries(edi_engine
  PUBLIC edi_core nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d valijson)
edi_target_warnings(edi_engine)
# Box2D's profiling timer, made free (see the file): in every program that links the engine.
target_sources(edi_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/box2d_timer.cpp)

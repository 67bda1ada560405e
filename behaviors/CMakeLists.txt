# edi_behaviors: the robot's mind, the fuzzy controller of the paper, and the crisp wanderer.
# It may depend on edi_core, Eigen and the standard library only: never on Box2D, the
# engine or rendering.
add_library(edi_behaviors
  src/behavior_registry.cpp
  src/blending.cpp
  src/descriptors.cpp
  src/features.cpp
  src/fuzzy_behaviors.cpp
  src/executive.cpp
  src/fetch_sequencer.cpp
  src/fuzzy_localizer.cpp
  src/fuzzy_mind.cpp
  src/plan_blend.cpp
  src/senses.cpp
  src/stall_escape.cpp
  src/velocity_layer.cpp
  src/localization.cpp
  src/localization_motion.cpp
  src/localization_triangular.cpp
  src/path_grid.cpp
  src/planner.cpp
  src/schema.cpp
  src/sensing_memory.cpp
  src/topology.cpp
  src/control_space.cpp
  src/defuzzify.cpp
  src/formula.cpp
  src/fuzzy_set.cpp
  src/reactive_wanderer.cpp
  src/rule_parser.cpp
  src/rule_set.cpp
)
# One file pair a behavior (src/behaviors/NAME.{hpp,cpp}): a new pair is picked up without
# an edit here (docs/mind.md, "Adding a behavior").
file(GLOB EDI_BEHAVIOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/behaviors/*.cpp)
target_sources(edi_behaviors PRIVATE ${EDI_BEHAVIOR_SOURCES})
# The behaviors' own headers (src/behaviors/NAME.hpp) are the library's: the mind reaches
# them through the registry, the tests include them directly.
target_include_directories(edi_behaviors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(edi_behaviors PUBLIC edi_core Eigen3::Eigen)
# The built-in minds' registration (fuzzy, wander), compiled into every program that links
# the library, so that each has them before main (a static library's unreferenced object
# would be dropped by the linker).
target_sources(edi_behaviors INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/builtin_minds.cpp)
edi_target_warnings(edi_behaviors)
# Rule files are data loaded at start (tuning needs no rebuild); $EDI_RULES_DIR overrides.
target_compile_definitions(edi_behaviors PRIVATE EDI_RULES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules")

# edi_behaviors: the robot's mind. It may depend on Eigen and the standard library only:
# never on Box2D, the engine or rendering.
add_library(edi_behaviors
  src/behavior_registry.cpp
  src/behaviors/common.cpp
  src/behaviors/cross.cpp
  src/behaviors/face.cpp
  src/behaviors/find.cpp
  src/behaviors/follow.cpp
  src/behaviors/keep_off.cpp
  src/behaviors/reach.cpp
  src/behaviors/sense.cpp
  src/behaviors/still.cpp
  src/blending.cpp
  src/descriptors.cpp
  src/features.cpp
  src/fuzzy_behaviors.cpp
  src/fuzzy_mind.cpp
  src/localization.cpp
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
# The behaviors' own headers (src/behaviors/NAME.hpp) are the library's: the mind reaches
# them through the registry, the tests include them directly.
target_include_directories(edi_behaviors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(edi_behaviors PUBLIC Eigen3::Eigen)
edi_target_warnings(edi_behaviors)
# Rule files are data loaded at start (tuning needs no rebuild); $EDI_RULES_DIR overrides.
target_compile_definitions(edi_behaviors PRIVATE EDI_RULES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules")

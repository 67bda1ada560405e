# edi_behaviors: the robot's mind. It may depend on Eigen and the standard library only:
# never on Box2D, the engine or rendering.
add_library(edi_behaviors
  src/reactive_wanderer.cpp
)
target_include_directories(edi_behaviors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(edi_behaviors PUBLIC Eigen3::Eigen)
edi_target_warnings(edi_behaviors)

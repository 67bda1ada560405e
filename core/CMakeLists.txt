# edi_core: what the world and the mind both stand on. Geometry, the perception and command
# types, the mind's setup (task, belief, prior map), the mind interface and its typed
# events, and the registry of minds. It may depend on Eigen and the standard library only:
# never on the engine, the behaviors, rendering or the app.
add_library(edi_core
  src/files.cpp
  src/mind_event.cpp
  src/mind_registry.cpp
)
target_include_directories(edi_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(edi_core PUBLIC Eigen3::Eigen)
edi_target_warnings(edi_core)

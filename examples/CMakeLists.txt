# Controllers written against the public API. C++: built here, run by ctest.
# Python: examples/python, run by tests/python/test_edi.py.
add_executable(own_mind cpp/own_mind.cpp)
target_link_libraries(own_mind PRIVATE edi_engine)
edi_target_warnings(own_mind)
set_target_properties(own_mind PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
if(EDI_TESTS)
  # The wall follower drives the wander level a fair distance without touching anything.
  add_test(NAME "examples: a C++ mind of one's own (own_mind) runs a level through the public API"
           COMMAND own_mind ${PROJECT_SOURCE_DIR}/levels/empty_room.json 1)
endif()

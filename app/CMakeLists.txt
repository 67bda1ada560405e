# The `edi` executable: ties the engine, the mind and rendering together.
add_executable(edi main.cpp commands.cpp)
target_link_libraries(edi PRIVATE edi_engine edi_render CLI11::CLI11 Threads::Threads)
edi_target_warnings(edi)
set_target_properties(edi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

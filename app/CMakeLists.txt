# The `edi` executable: ties the engine, the mind and rendering together.
add_executable(edi main.cpp commands.cpp)
target_link_libraries(edi PRIVATE edi_engine edi_behaviors edi_render CLI11::CLI11 Threads::Threads)
edi_target_warnings(edi)
set_target_properties(edi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(EDI_PYTHON)
  # python:FILE.py minds: an embedded interpreter (Debian's libpython), started on demand.
  target_link_libraries(edi PRIVATE edi_python_mind pybind11::embed)
  target_compile_definitions(edi PRIVATE EDI_PYTHON=1)
endif()

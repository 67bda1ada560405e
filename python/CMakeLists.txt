# `import edi` (build/python/edi.*.so) and the python: minds the edi command runs.
# Debian's python3 and pybind11 (python3-dev, pybind11-dev), found in the top-level
# CMakeLists.txt; nothing from PyPI.

# The Python controllers' side of the mind boundary, for the module and for edi.
add_library(edi_python_mind src/controller.cpp)
target_include_directories(edi_python_mind PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Python::Module: the headers, never libpython (a module loaded into the python3
# executable must not bring a second interpreter); edi links pybind11::embed.
target_link_libraries(edi_python_mind PUBLIC edi_core pybind11::headers Python::Module)
edi_target_warnings(edi_python_mind)
# pybind11 keeps its internals out of other modules' sight; so does this library.
set_target_properties(edi_python_mind PROPERTIES CXX_VISIBILITY_PRESET hidden)

# NO_EXTRAS: no LTO (a link of minutes on 2 cores, for no measured gain).
pybind11_add_module(edi_python MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(edi_python PRIVATE edi_python_mind edi_behaviors edi_engine edi_render)
set_target_properties(edi_python PROPERTIES CXX_VISIBILITY_PRESET hidden OUTPUT_NAME edi LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
edi_target_warnings(edi_python)

# The Python module `plenoscene` (docs/python.md), built when pybind11 and Python's headers
# are found; tests/python runs with pytest under ctest.
pybind11_add_module(plenoscene_python NO_EXTRAS plenoscene_module.cpp)
set_target_properties(plenoscene_python PROPERTIES OUTPUT_NAME plenoscene CXX_VISIBILITY_PRESET hidden)
target_link_libraries(plenoscene_python PRIVATE plenoscene_simulate plenoscene_query)
install(TARGETS plenoscene_python LIBRARY DESTINATION ${PLENOSCENE_PYTHON_INSTALL_DIR})

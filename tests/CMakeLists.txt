include(Catch)
file(GLOB PLENOSCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(plenoscene_tests ${PLENOSCENE_TESTS})
target_link_libraries(plenoscene_tests PRIVATE ${PLENOSCENE_LAYERS} Catch2::Catch2WithMain OpenVDB::openvdb
  OpenEXR::OpenEXR GDAL::GDAL PNG::PNG)
target_compile_definitions(plenoscene_tests PRIVATE PLENOSCENE_ASSETS="${PROJECT_SOURCE_DIR}/assets"
                           PLENOSCENE_DOCS="${PROJECT_SOURCE_DIR}/docs")
catch_discover_tests(plenoscene_tests)

# No file includes a header of a layer its own does not depend on (lib/CMakeLists.txt).
add_test(NAME layers COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR}/lib)
add_test(NAME layers_rejects_upward_include
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${CMAKE_CURRENT_SOURCE_DIR}/layers/lib)
set_tests_properties(layers_rejects_upward_include PROPERTIES PASS_REGULAR_EXPRESSION "layer 'low' includes a header of layer 'high'")
# The query side links no stage of the simulation: it traces the store's own triangles
# (the trace layer) and evaluates formula (13) from what the store keeps.
add_test(NAME query_link_closure
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_link_closure.py ${PROJECT_SOURCE_DIR} plenoscene_query
                 plenoscene_irradiance plenoscene_radiance plenoscene_store plenoscene_simulate)
# The command line: an unknown command is named, the commands listed, exit 2 (a usage
# error); --version gives the version and the libraries'.
add_test(NAME cli_unknown_command COMMAND sh -c "$<TARGET_FILE:plenoscene_cli> frobnicate 2>&1; echo exit=$?")
set_tests_properties(cli_unknown_command PROPERTIES PASS_REGULAR_EXPRESSION
                     "unknown command \"frobnicate\"; the commands are simulate, brf, .*list.*exit=2")
add_test(NAME cli_version COMMAND sh -c "$<TARGET_FILE:plenoscene_cli> --version; echo exit=$?")
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION
                     "^plenoscene [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [^)]+\\)\n  CLI11 .*GDAL .*OpenEXR .*OpenVDB .*cairo .*embree [0-9.]+.*tbb .*exit=0")
# The documents name what exists: paths, commands and their options (scripts/check_docs.py).
add_test(NAME docs COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_docs.py ${PROJECT_SOURCE_DIR}
                           $<TARGET_FILE:plenoscene_cli>)
# The bad-input corpus: each case's exit code and message, and no non-finite number in any
# file a case writes (docs/reliability.md).
add_test(NAME corpus COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/run_corpus.py $<TARGET_FILE:plenoscene_cli>
                             ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# The Python module (docs/python.md), with pytest, imported from the build tree.
if(PLENOSCENE_PYTHON)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:plenoscene_python>;PLENOSCENE_SOURCE=${PROJECT_SOURCE_DIR};PLENOSCENE_CLI=$<TARGET_FILE:plenoscene_cli>")
  # cmake --install puts the module where Python finds it under the prefix.
  set(prefix ${CMAKE_CURRENT_BINARY_DIR}/python-install)
  add_test(NAME python_install
           COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${prefix}' >/dev/null && cd / && PYTHONPATH='${prefix}/${PLENOSCENE_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c 'import plenoscene; print(plenoscene.__file__)'")
  set_tests_properties(python_install PROPERTIES PASS_REGULAR_EXPRESSION "python-install/.*plenoscene\\.cpython")
endif()

option(PLENOSCENE_FUZZ "Build the fuzz targets (clang's libFuzzer)" OFF)
if(PLENOSCENE_FUZZ)
  add_subdirectory(fuzz)
endif()

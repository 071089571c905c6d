include(Catch)
file(GLOB PLENOSCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(plenoscene_tests ${PLENOSCENE_TESTS})
target_link_libraries(plenoscene_tests PRIVATE plenoscene Catch2::Catch2WithMain OpenVDB::openvdb
  OpenEXR::OpenEXR GDAL::GDAL PNG::PNG)
target_compile_definitions(plenoscene_tests PRIVATE PLENOSCENE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(plenoscene_tests)

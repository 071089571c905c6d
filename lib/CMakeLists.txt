# libplenoscene: one folder per stage of the pipeline (docs/design.md).
file(GLOB_RECURSE PLENOSCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(plenoscene STATIC ${PLENOSCENE_SOURCES})
target_include_directories(plenoscene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(plenoscene PUBLIC PLENOSCENE_VERSION="${PROJECT_VERSION}")
target_link_libraries(plenoscene
  PUBLIC Imath::Imath nlohmann_json::nlohmann_json fmt::fmt TBB::tbb
  PRIVATE embree tinyobjloader::tinyobjloader PkgConfig::CAIRO PNG::PNG PkgConfig::HEALPIX OpenVDB::openvdb
          OpenEXR::OpenEXR GDAL::GDAL)

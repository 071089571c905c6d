# The library in layers, one static library per folder (docs/design.md draws them).
# A layer may include the headers of the layers it names after LAYERS and of theirs, never
# of any other: scripts/check_layers.py reads the calls below and checks every #include
# (ctest runs it as `layers`).
#
#   plenoscene_layer(<folder> LAYERS <lower layers> PUBLIC <libraries> PRIVATE <libraries>)
function(plenoscene_layer name)
  cmake_parse_arguments(LAYER "" "" "LAYERS;PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(plenoscene_${name} STATIC ${sources})
  add_library(plenoscene::${name} ALIAS plenoscene_${name})
  target_include_directories(plenoscene_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  list(TRANSFORM LAYER_LAYERS PREPEND plenoscene_)
  target_link_libraries(plenoscene_${name} PUBLIC ${LAYER_LAYERS} ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE})
  set(PLENOSCENE_LAYERS ${PLENOSCENE_LAYERS} plenoscene_${name} PARENT_SCOPE)
endfunction()

# Units, spectra, frames, quadrature, the JSON reader, errors, progress.
plenoscene_layer(core PUBLIC Imath::Imath nlohmann_json::nlohmann_json fmt::fmt TBB::tbb)
target_compile_definitions(plenoscene_core PUBLIC PLENOSCENE_VERSION="${PROJECT_VERSION}")
# The git revision of the sources, refreshed at every build (core/build_revision.h).
set(revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/plenoscene_revision.h)
add_custom_target(plenoscene_revision
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DREVISION_FILE=${revision_header}
                          -P ${PROJECT_SOURCE_DIR}/cmake/write_revision.cmake
                  BYPRODUCTS ${revision_header})
add_dependencies(plenoscene_core plenoscene_revision)
target_include_directories(plenoscene_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(core/build_revision.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Files and formats every layer reads or writes: atomic files, the CSV reader, the plotting
# layer (the only code that draws with cairo), PNG, images (OpenEXR, GDAL).
plenoscene_layer(io LAYERS core PRIVATE PkgConfig::CAIRO PNG::PNG OpenEXR::OpenEXR GDAL::GDAL)
# Surface reflectance models (BRF) and materials.
plenoscene_layer(reflectance LAYERS core io)
# Sun, sky radiance and the path terms of formula (14).
plenoscene_layer(atmosphere LAYERS core io)
# The store format: lightfield.vdb written and read with OpenVDB alone; lobes fitted with
# Eigen's matrix products.
plenoscene_layer(lightfield LAYERS core io PRIVATE OpenVDB::openvdb PkgConfig::HEALPIX Eigen3::Eigen)
# HEALPix's flags carry -fopenmp; the lobes are fitted on TBB's threads, one product each.
target_compile_definitions(plenoscene_lightfield PRIVATE EIGEN_DONT_PARALLELIZE)
# The scene: file reader, meshes, facets, effects settings.
plenoscene_layer(scene LAYERS core io atmosphere reflectance PRIVATE tinyobjloader::tinyobjloader_double)
# Rays (Embree) and the occluder bounds.
plenoscene_layer(trace LAYERS core scene PRIVATE embree)
# Sensor queries (14) from a store: the store's own triangles (ray tracer) and sheets, or its
# voxel lobes; no scene file, no irradiance stage.
plenoscene_layer(query LAYERS core io atmosphere reflectance lightfield scene trace)
# Formulas (2)-(12): direct, sky and background irradiance.
plenoscene_layer(irradiance LAYERS core atmosphere reflectance scene trace)
# Formula (13): outgoing radiance toward any direction.
plenoscene_layer(radiance LAYERS core reflectance scene irradiance)
# Building the store: facets binned into voxels, lobes and sheets fitted, their error
# measured, the spectral basis of many-channel lobes (Eigen).
plenoscene_layer(store LAYERS core lightfield scene radiance PRIVATE Eigen3::Eigen)
# The pipeline of a run: effects planner, stages, facets.ply, previews, report.json.
plenoscene_layer(simulate LAYERS core io atmosphere scene trace irradiance radiance lightfield store)
# `plenoscene study`: sweeps of each method's error against its cost.
plenoscene_layer(study LAYERS core io scene trace irradiance radiance lightfield store simulate query)
# `plenoscene generate`: the procedural town.
plenoscene_layer(generate LAYERS core io scene)

set(PLENOSCENE_LAYERS ${PLENOSCENE_LAYERS} PARENT_SCOPE)

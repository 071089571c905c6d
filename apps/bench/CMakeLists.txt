add_executable(bench_direct_sky bench_direct_sky.cpp)
target_link_libraries(bench_direct_sky PRIVATE plenoscene embree)

add_executable(bench_background bench_background.cpp)
target_link_libraries(bench_background PRIVATE plenoscene)

add_executable(bench_sky_quadrature bench_sky_quadrature.cpp)
target_link_libraries(bench_sky_quadrature PRIVATE plenoscene)

add_executable(bench_store bench_store.cpp)
target_link_libraries(bench_store PRIVATE plenoscene CLI11::CLI11)

add_executable(bench_effects_planner bench_effects_planner.cpp)
target_link_libraries(bench_effects_planner PRIVATE plenoscene)
target_compile_definitions(bench_effects_planner PRIVATE PLENOSCENE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_executable(bench_query bench_query.cpp)
target_link_libraries(bench_query PRIVATE plenoscene)

add_executable(bench_scale bench_scale.cpp)
target_link_libraries(bench_scale PRIVATE plenoscene CLI11::CLI11 PkgConfig::CAIRO)

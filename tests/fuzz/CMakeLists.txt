# Fuzz targets (libFuzzer): built with clang when PLENOSCENE_FUZZ is on (the `sanitizers`
# preset, whose flags also instrument the library for coverage). ctest runs each for a fixed
# number of inputs from a fixed seed and the bad-input corpus, so a run is reproducible (about
# 15 s each under the sanitizers); a crash, a sanitizer report, a non-finite value or an
# exception other than InputError fails it (docs/reliability.md).
set(PLENOSCENE_FUZZ_SEED 1 CACHE STRING "libFuzzer seed of the ctest fuzz runs")
set(scene_file_fuzz_runs 40000)
set(table_readers_fuzz_runs 40000)
set(obj_fuzz_runs 15000)
set(store_fuzz_runs 50)
foreach(target scene_file table_readers obj store)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE ${PLENOSCENE_LAYERS})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target}_fuzz PRIVATE PLENOSCENE_CORPUS="${PROJECT_SOURCE_DIR}/tests/corpus")
  add_test(NAME fuzz_${target}
           COMMAND sh -c "rm -rf found && mkdir found && exec $<TARGET_FILE:${target}_fuzz> found ${PROJECT_SOURCE_DIR}/tests/corpus -seed=${PLENOSCENE_FUZZ_SEED} -runs=${${target}_fuzz_runs} -rss_limit_mb=2048 -timeout=20 -print_final_stats=1"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${target})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${target})
endforeach()
target_link_libraries(store_fuzz PRIVATE OpenVDB::openvdb)  # edits stores through OpenVDB

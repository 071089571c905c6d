add_subdirectory(plenoscene)
add_subdirectory(bench)

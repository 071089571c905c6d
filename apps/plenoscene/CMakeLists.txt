add_executable(plenoscene_cli main.cpp simulate_command.cpp)
set_target_properties(plenoscene_cli PROPERTIES OUTPUT_NAME plenoscene)
target_link_libraries(plenoscene_cli PRIVATE plenoscene CLI11::CLI11)

file(GLOB PLENOSCENE_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(plenoscene_cli ${PLENOSCENE_COMMANDS})
set_target_properties(plenoscene_cli PROPERTIES OUTPUT_NAME plenoscene)
target_link_libraries(plenoscene_cli PRIVATE plenoscene_simulate plenoscene_query plenoscene_study plenoscene_generate
  CLI11::CLI11)

# weft: the command line (run, validate, plugins, bench, sweep, new-plugin).
file(GLOB WEFT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(weft_cli ${WEFT_CLI_SOURCES})
set_target_properties(weft_cli PROPERTIES OUTPUT_NAME weft)
# yaml-cpp reads sweep files as libweft reads scenes; nlohmann_json (header-only, already
# needed by tinygltf) reads the runs' manifests back for the summary and --resume.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(weft_cli PRIVATE weft yaml-cpp nlohmann_json::nlohmann_json)
# `weft bench --scenes NAME` finds NAME.yaml in the installed share/weft/scenes, and in a
# build tree, which has no copy of the scenes, in the source tree's (as the editor does).
target_compile_definitions(weft_cli PRIVATE WEFT_SOURCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
weft_set_warnings(weft_cli)
weft_precompile_headers(weft_cli <iostream>)
install(TARGETS weft_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `weft bench` reads its presets from share/weft/scenes/bench beside bin/: the install puts
# the scenes there, and this copy gives the build tree the same layout (refreshed on every
# build, so an edited preset is what the next bench runs).
add_custom_target(weft_bench_presets
  COMMAND ${CMAKE_COMMAND} -E remove_directory ${CMAKE_BINARY_DIR}/share/weft/scenes/bench
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/scenes/bench
          ${CMAKE_BINARY_DIR}/share/weft/scenes/bench
  COMMENT "Copying the bench presets")
add_dependencies(weft_cli weft_bench_presets)

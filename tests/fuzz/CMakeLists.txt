# The fuzzers' code paths (SceneInput, MeshInput) are a library of their own: the libFuzzer
# harnesses drive them (WEFT_BUILD_FUZZERS=ON, Clang, preset fuzz) and the regression test
# tests/framework/test_fuzz_regressions.cpp replays every saved finding through them.
# The sweep path reads sweep files with the command line's own reader and planner.
add_library(weft_fuzz_inputs STATIC SceneInput.cpp MeshInput.cpp SweepInput.cpp
            ClothInvariants.cpp ${PROJECT_SOURCE_DIR}/app/cli/SweepFile.cpp
            ${PROJECT_SOURCE_DIR}/app/cli/SweepPlan.cpp ${PROJECT_SOURCE_DIR}/app/cli/Sha256.cpp)
target_include_directories(weft_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
target_link_libraries(weft_fuzz_inputs PUBLIC weft PRIVATE yaml-cpp)
weft_set_warnings(weft_fuzz_inputs)

if(NOT WEFT_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WEFT_BUILD_FUZZERS needs Clang (-fsanitize=fuzzer); "
                      "configure with `cmake --preset fuzz`")
endif()

# Every fuzzer is built by `cmake --build --preset fuzz` (target weft_fuzzers), together
# with the plugins that the scene fuzzer loads.
add_custom_target(weft_fuzzers)
get_property(weft_plugins GLOBAL PROPERTY WEFT_PLUGIN_TARGETS)

# weft_add_fuzzer(NAME SOURCE [DEFINITIONS...]): bin/weft_fuzz_NAME.
function(weft_add_fuzzer name source)
  set(target weft_fuzz_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE weft_fuzz_inputs)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE
    WEFT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    WEFT_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${ARGN})
  weft_set_warnings(${target})
  add_dependencies(${target} ${weft_plugins})
  add_dependencies(weft_fuzzers ${target})
endfunction()

weft_add_fuzzer(scene fuzz_scene.cpp)
weft_add_fuzzer(sweep fuzz_scene.cpp WEFT_FUZZ_SWEEP)
weft_add_fuzzer(mesh_obj fuzz_mesh.cpp WEFT_FUZZ_MESH_EXTENSION="obj")
weft_add_fuzzer(mesh_ply fuzz_mesh.cpp WEFT_FUZZ_MESH_EXTENSION="ply")
weft_add_fuzzer(mesh_stl fuzz_mesh.cpp WEFT_FUZZ_MESH_EXTENSION="stl")
weft_add_fuzzer(mesh_gltf fuzz_mesh.cpp WEFT_FUZZ_MESH_EXTENSION="gltf")
weft_add_fuzzer(mesh_glb fuzz_mesh.cpp WEFT_FUZZ_MESH_EXTENSION="glb")

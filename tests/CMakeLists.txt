# The QtTest suite. Every tests/<area>/test_<name>.cpp is one test executable, registered
# with CTest as <area>.<name>. Framework and plugin tests are GUI-less.
find_package(Qt6 REQUIRED COMPONENTS Core Test Widgets)

# Plugins that exist only to test the registry: built apart from the standard plugins so
# that no default search ever finds them.
set(WEFT_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/fakeplugins)
add_subdirectory(fakeplugins)
# The fuzzers' code paths, which test_fuzz_regressions replays (and the fuzzers themselves
# with WEFT_BUILD_FUZZERS=ON).
add_subdirectory(fuzz)

file(GLOB WEFT_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(weft_test_support STATIC ${WEFT_TEST_SUPPORT_SOURCES})
target_include_directories(weft_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(weft_test_support PUBLIC weft Qt6::Core Qt6::Test PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(weft_test_support PUBLIC
  WEFT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  WEFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  WEFT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  WEFT_TEST_PLUGIN_DIR="${WEFT_TEST_PLUGIN_DIR}"
  WEFT_CLI_PATH="$<TARGET_FILE:weft_cli>")
weft_set_warnings(weft_test_support)

# weft_add_test(AREA NAME SOURCE): one QtTest executable registered with CTest.
# Editor tests link the editor's classes; editor tests named test_render_* draw with OpenGL
# and run under xvfb-run (Qt's offscreen platform has no OpenGL context), the others on the
# offscreen platform.
function(weft_add_test area name source)
  set(target weft_test_${area}_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE weft_test_support)
  # Editor tests see Qt Widgets (and QtTest's widget helpers with them): a precompiled
  # header of their own. A test's moc output is included by its source, which leaves the
  # target's mocs_compilation.cpp empty: loading the header there would cost seconds a test.
  if(area MATCHES "^editor")
    target_link_libraries(${target} PRIVATE weft_editor_lib)
    weft_share_precompiled_headers(${target} editor_tests <QtTest> ${WEFT_PCH_WIDGETS})
  else()
    weft_share_precompiled_headers(${target} tests <QtTest>)
  endif()
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${target}_autogen/mocs_compilation.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  set_target_properties(${target} PROPERTIES AUTOMOC ON
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  weft_set_warnings(${target})
  if(name MATCHES "^render")
    add_test(NAME ${area}.${name}
             COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${target}>)
    set_tests_properties(${area}.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  else()
    add_test(NAME ${area}.${name} COMMAND ${target})
    set_tests_properties(${area}.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  # Tests that drive the command line or load plugins need them built first.
  get_property(plugins GLOBAL PROPERTY WEFT_PLUGIN_TARGETS)
  add_dependencies(${target} weft_cli ${plugins})
endfunction()

file(GLOB_RECURSE WEFT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
foreach(source IN LISTS WEFT_TEST_SOURCES)
  get_filename_component(folder ${source} DIRECTORY)
  file(RELATIVE_PATH area ${CMAKE_CURRENT_SOURCE_DIR} ${folder})
  string(REPLACE "/" "_" area ${area})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  weft_add_test(${area} ${name} ${source})
endforeach()
target_link_libraries(weft_test_framework_fuzz_regressions PRIVATE weft_fuzz_inputs)
# The xpbd chains' halves are tested on the plugin's own classes, compiled into the test.
target_sources(weft_test_plugins_xpbd_chain_halves PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/xpbd/ChainSolver.cpp ${CMAKE_SOURCE_DIR}/plugins/xpbd/SpringChains.cpp)
target_include_directories(weft_test_plugins_xpbd_chain_halves PRIVATE ${CMAKE_SOURCE_DIR}/plugins/xpbd)
target_sources(weft_test_plugins_xpbd_tethers PRIVATE ${CMAKE_SOURCE_DIR}/plugins/xpbd/Tethers.cpp
  ${CMAKE_SOURCE_DIR}/plugins/xpbd/LensBlock.cpp)
target_include_directories(weft_test_plugins_xpbd_tethers PRIVATE ${CMAKE_SOURCE_DIR}/plugins/xpbd)
target_sources(weft_test_plugins_xpbd_particle_steps PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/xpbd/ParticleSteps.cpp)
target_include_directories(weft_test_plugins_xpbd_particle_steps PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/xpbd)
# Compiled as the plugin compiles them (plugins/xpbd/CMakeLists.txt), so that the tests run the
# vectorised code; without the shared precompiled header, made with other options.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(
    ${CMAKE_SOURCE_DIR}/plugins/xpbd/Tethers.cpp ${CMAKE_SOURCE_DIR}/plugins/xpbd/LensBlock.cpp
    ${CMAKE_SOURCE_DIR}/plugins/xpbd/ParticleSteps.cpp
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off"
    SKIP_PRECOMPILE_HEADERS ON)
endif()
target_sources(weft_test_plugins_implicit_euler_spring_graph PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/implicit_euler/SpringGraphPreconditioner.cpp)
target_include_directories(weft_test_plugins_implicit_euler_spring_graph PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/implicit_euler)
# The long runs take minutes (docs/reliability.md): a timeout of their own, and a high cost
# so that CTest starts them first and runs the other tests beside them.
set_tests_properties(longrun.long_runs PROPERTIES TIMEOUT 3600 COST 1000 LABELS longrun)
# Each scene is one QtTest data row, which QtTest would stop after its default 300 s.
set_property(TEST longrun.long_runs APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=3600000)
# The SDK test installs this build tree, so everything installed must be built first (the
# editor too); it then builds several plugin projects: minutes, so a timeout of its own and a
# high cost, so that CTest starts it early.
add_dependencies(weft_test_sdk_sdk weft_editor)
set_tests_properties(sdk.sdk PROPERTIES TIMEOUT 900 COST 500 LABELS sdk)
# The export test reads the glTF files back through assimp, a reader independent of the
# writer (tinygltf).
target_link_libraries(weft_test_cli_export PRIVATE assimp::assimp)
# The command line's SHA-256 is tested on its own source, compiled into the test.
target_sources(weft_test_cli_sha256 PRIVATE ${CMAKE_SOURCE_DIR}/app/cli/Sha256.cpp)
target_include_directories(weft_test_cli_sha256 PRIVATE ${CMAKE_SOURCE_DIR}/app/cli)
# The Slurm test starts a cluster of its own: bounded well under its timeout.
set_tests_properties(cli.sweep_slurm PROPERTIES TIMEOUT 180)
# The recovery test runs the real editor as a child, which it kills as a crash would.
add_dependencies(weft_test_editor_recovery weft_editor)
target_compile_definitions(weft_test_editor_recovery PRIVATE
  WEFT_EDITOR_PATH="$<TARGET_FILE:weft_editor>")
# The monkey runs for WEFT_MONKEY_SECONDS (the test presets set it: short in the release
# suite, 2 minutes under the sanitizers), then undoes and redoes its whole last history: a
# timeout with room for the slowest of them.
set_tests_properties(editor.render_monkey PROPERTIES TIMEOUT 600)

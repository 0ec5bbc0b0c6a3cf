# The tutorial plugin (docs/writing-plugins.md): a `vortex` force and a `box` collider, with
# their QtTest tests in tests/.
#
# Inside the Weft tree it is built like every plugin folder, into the build tree's plugin
# folder, and its tests join the main suite. On its own it builds against an installed Weft:
#     cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<weft prefix>
#     cmake --build build && ctest --test-dir build
#     weft plugins --plugin-dir build/plugins
cmake_minimum_required(VERSION 3.24)

if(NOT TARGET weft)
  project(weft_tutorial VERSION 1.0.0 LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(Weft REQUIRED)
  option(TUTORIAL_BUILD_TESTS "Build the tutorial plugin's tests" ON)
  set(tutorial_tests ${TUTORIAL_BUILD_TESTS})
  if(tutorial_tests)
    enable_testing()
  endif()
  set(tutorial_in_tree OFF)
else()
  set(tutorial_tests ${WEFT_BUILD_TESTS})
  set(tutorial_in_tree ON)
  # An example, not a standard plugin: an install ships its source (to copy and build, as
  # the tutorial does) rather than its library, whose types would then clash with the copy.
  set(WEFT_PLUGIN_NO_INSTALL ON)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/weft/examples/tutorial
          FILES_MATCHING PATTERN "*.h" PATTERN "*.cpp" PATTERN "*.txt" PATTERN "*.yaml"
                         PATTERN "*.md" PATTERN "build*" EXCLUDE)
endif()

weft_add_plugin(tutorial Vortex.cpp BoxCollider.cpp Plugin.cpp)

if(NOT tutorial_tests)
  return()
endif()

# One QtTest program per component. Each loads the plugin just built (TUTORIAL_PLUGIN_FILE)
# and the standard plugins from the folder beside the libweft it links: the build tree's
# inside the Weft tree, the installed ones outside it. Both paths it is given are relative to
# the test program: the compile command names no folder of this build.
find_package(Qt6 REQUIRED COMPONENTS Core Test)
foreach(name vortex box)
  set(target weft_test_tutorial_${name})
  add_executable(${target} tests/test_${name}.cpp tests/TutorialRegistry.h)
  target_link_libraries(${target} PRIVATE weft::weft Qt6::Core Qt6::Test)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(test_dir $<TARGET_FILE_DIR:${target}>)
  target_compile_definitions(${target} PRIVATE
    TUTORIAL_PLUGIN_FILE="$<PATH:RELATIVE_PATH,$<TARGET_FILE:tutorial>,${test_dir}>"
    TUTORIAL_SOURCE_DIR="$<PATH:RELATIVE_PATH,${CMAKE_CURRENT_SOURCE_DIR},${test_dir}>")
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  add_dependencies(${target} tutorial)
  add_test(NAME tutorial.${name} COMMAND ${target})
  if(tutorial_in_tree)
    set_target_properties(${target} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
    # The standard plugins the tests and the tutorial's scene run the components with.
    add_dependencies(${target} gravity springs wind air_drag semi_implicit_euler xpbd plane)
    weft_set_warnings(${target})
  endif()
endforeach()

cmake_minimum_required(VERSION 3.24)
project(Weft VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Plugin-based cloth simulation framework")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WEFT_BUILD_TESTS "Build the QtTest suite" ON)
option(WEFT_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (Clang only)" OFF)
# Sanitizers for every target, plugins included, so that a report can point into any of them
# (presets asan, tsan and fuzz; see docs/reliability.md).
set(WEFT_SANITIZE "" CACHE STRING "-fsanitize= list for every target, e.g. address,undefined")
if(WEFT_SANITIZE)
  add_compile_options(-fsanitize=${WEFT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${WEFT_SANITIZE})
endif()

# One layout for the build tree and the install tree: binaries in bin/, libweft in lib/,
# plugins in lib/weft/plugins/. libweft finds the standard plugins relative to itself.
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/weft/plugins)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
# glTF export (Debian: libtinygltf-dev, which needs nlohmann-json3-dev).
find_package(TinyGLTF REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WeftWarnings)
include(WeftPrecompiledHeaders)
include(WeftPlugin)

# Before the subdirectories: plugin folders register their own tests (plugins/tutorial).
if(WEFT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(app)

install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/weft/scenes)
include(WeftPackage)

if(WEFT_BUILD_TESTS)
  add_subdirectory(tests)  # with tests/fuzz
elseif(WEFT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

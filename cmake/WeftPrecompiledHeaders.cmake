# Precompiled headers for the targets with many sources, and one shared by all the tests of a
# kind. Nearly every file includes Eigen (through weft/Types.h) and the standard library, the
# editor's files Qt Widgets, the tests QtTest's umbrella header: parsing them, not compiling
# Weft's own code, took most of a fresh build's time. Only headers from outside the project
# are precompiled, so that editing a Weft header rebuilds what it rebuilt before.
#
# WEFT_PRECOMPILED_HEADERS=OFF builds without them. ccache caches a file built with them only
# under sloppiness pch_defines,time_macros, which the build presets set (CCACHE_SLOPPINESS).
option(WEFT_PRECOMPILED_HEADERS "Precompile Eigen, the standard library and Qt headers" ON)

set(WEFT_PCH_CORE
  <Eigen/Core> <Eigen/Geometry>
  <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory>
  <optional> <set> <sstream> <string> <unordered_map> <utility> <variant> <vector>)
set(WEFT_PCH_WIDGETS
  <QAction> <QDialog> <QFileInfo> <QHBoxLayout> <QLabel> <QMessageBox> <QObject> <QString>
  <QTimer> <QVBoxLayout> <QWidget>)

# GCC 12 reports its own std::string code (char_traits.h, inlined into `"a" + s`) as writing
# beyond any object once that code comes from a precompiled header, where it no longer counts
# as a system header's: false reports (GCC bugs 105329, 105651), silenced for those targets.
set(WEFT_PCH_GCC12_WARNINGS
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-stringop-overflow;-Wno-array-bounds>)

# weft_precompile_headers(TARGET [HEADERS...]): Eigen and the standard headers, and HEADERS.
function(weft_precompile_headers target)
  if(WEFT_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${WEFT_PCH_CORE} ${ARGN})
    target_compile_options(${target} PRIVATE ${WEFT_PCH_GCC12_WARNINGS})
  endif()
endfunction()

# weft_share_precompiled_headers(TARGET HOST [HEADERS...]): TARGET uses HOST's precompiled
# headers; the first target given a HOST becomes it, precompiling Eigen, the standard headers
# and HEADERS. The targets sharing a host must have the same compile options and definitions
# (GCC refuses a precompiled header made with other ones, and then parses the headers).
function(weft_share_precompiled_headers target host)
  if(NOT WEFT_PRECOMPILED_HEADERS)
    return()
  endif()
  target_compile_options(${target} PRIVATE ${WEFT_PCH_GCC12_WARNINGS})
  get_property(taken GLOBAL PROPERTY WEFT_PCH_HOST_${host})
  if(taken)
    target_precompile_headers(${target} REUSE_FROM ${taken})
  else()
    set_property(GLOBAL PROPERTY WEFT_PCH_HOST_${host} ${target})
    target_precompile_headers(${target} PRIVATE ${WEFT_PCH_CORE} ${ARGN})
  endif()
endfunction()

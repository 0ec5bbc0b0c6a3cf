# weft_add_plugin(NAME source1.cpp [source2.cpp ...])
#
# Declares a Weft plugin in one line: a MODULE library weft_NAME.so linked to libweft, built
# with hidden visibility so that it exports its entry point alone (PluginApi.h). Works inside
# the Weft tree and outside it (after find_package(Weft), which includes this file).
#
# Where the plugin goes:
#  - built: WEFT_PLUGIN_OUTPUT_DIRECTORY if set. Inside the Weft tree that is the build
#    tree's lib/weft/plugins, the folder libweft searches by default; outside it the default
#    is <build>/plugins, a folder of plugins only, to give to `--plugin-dir` or
#    WEFT_PLUGIN_PATH (any other shared library there would be reported as "not a plugin").
#  - installed: <prefix>/WEFT_PLUGIN_INSTALL_DIR, by default lib/weft/plugins (the libdir of
#    the Weft found): installed into the prefix of a Weft, the plugin is found by it with no
#    option. WEFT_PLUGIN_NO_INSTALL set to ON installs nothing.
include_guard(GLOBAL)
if(NOT DEFINED CMAKE_INSTALL_LIBDIR)
  include(GNUInstallDirs)
endif()

function(weft_add_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "weft_add_plugin(${name}): no source files given")
  endif()
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "weft_add_plugin(${name}): a plugin name is lower case snake_case "
                        "(letters, digits, '_', starting with a letter)")
  endif()
  add_library(${name} MODULE ${ARGN})
  if(TARGET weft::weft)
    target_link_libraries(${name} PRIVATE weft::weft)
  else()
    target_link_libraries(${name} PRIVATE weft)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "weft_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    # Installed in <libdir>/weft/plugins, two levels below libweft. The program that loads a
    # plugin has loaded libweft already, so this only matters to tools that inspect it.
    INSTALL_RPATH "$ORIGIN/../..")
  if(WEFT_PLUGIN_OUTPUT_DIRECTORY)
    set(output ${WEFT_PLUGIN_OUTPUT_DIRECTORY})
  else()
    set(output ${CMAKE_BINARY_DIR}/plugins)
  endif()
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${output})
  if(COMMAND weft_set_warnings)
    weft_set_warnings(${name})
  endif()
  # Lets the test suite build every plugin before the tests that load them.
  set_property(GLOBAL APPEND PROPERTY WEFT_PLUGIN_TARGETS ${name})
  if(NOT WEFT_PLUGIN_NO_INSTALL)
    if(DEFINED WEFT_PLUGIN_INSTALL_DIR)
      set(destination ${WEFT_PLUGIN_INSTALL_DIR})
    else()
      set(destination ${CMAKE_INSTALL_LIBDIR}/weft/plugins)
    endif()
    install(TARGETS ${name} LIBRARY DESTINATION ${destination})
  endif()
endfunction()

# weft_add_plugin(NAME source1.cpp [source2.cpp ...])
#
# Declares a Weft plugin in one line: a MODULE library linked to libweft, written to the
# plugin directory that libweft searches by default, and installed beside the standard
# plugins. Works inside the Weft tree and outside it (after find_package(Weft)).
function(weft_add_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "weft_add_plugin(${name}): no source files given")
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
    VISIBILITY_INLINES_HIDDEN ON)
  if(WEFT_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WEFT_PLUGIN_OUTPUT_DIRECTORY})
  endif()
  if(COMMAND weft_set_warnings)
    weft_set_warnings(${name})
  endif()
  # Lets the test suite build every plugin before the tests that load them.
  set_property(GLOBAL APPEND PROPERTY WEFT_PLUGIN_TARGETS ${name})
  if(NOT WEFT_PLUGIN_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/weft/plugins)
  endif()
endfunction()

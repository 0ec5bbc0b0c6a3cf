# The standard plugins: one folder each, loaded at run time like any third-party plugin.
file(GLOB WEFT_PLUGIN_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS WEFT_PLUGIN_FOLDERS)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# Precompiled headers shared by the standard plugins, one for each set of compile options
# (springs and xpbd have math options of their own, which a shared header would not match).
# GCC also refuses a precompiled header made with a macro the file lacks, such as the
# NAME_EXPORTS that CMake defines for each library: no plugin uses it, so none is defined.
get_property(weft_plugins GLOBAL PROPERTY WEFT_PLUGIN_TARGETS)
foreach(plugin IN LISTS weft_plugins)
  set_target_properties(${plugin} PROPERTIES DEFINE_SYMBOL "")
  get_target_property(options ${plugin} COMPILE_OPTIONS)
  string(MD5 options_key "${options}")
  weft_share_precompiled_headers(${plugin} plugins_${options_key})
endforeach()

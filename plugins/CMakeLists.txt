# The standard plugins: one folder each, loaded at run time like any third-party plugin.
file(GLOB WEFT_PLUGIN_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS WEFT_PLUGIN_FOLDERS)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

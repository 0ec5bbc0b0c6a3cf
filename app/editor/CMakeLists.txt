# weft-editor: the Qt6 editor. Everything but main.cpp goes into a static library so that
# the widget tests can drive the same classes.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts)

file(GLOB WEFT_EDITOR_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM WEFT_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(weft_editor_lib STATIC ${WEFT_EDITOR_SOURCES})
set_target_properties(weft_editor_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(weft_editor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weft_editor_lib PUBLIC weft Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  Qt6::Charts)
target_compile_definitions(weft_editor_lib PUBLIC QT_NO_KEYWORDS
  WEFT_SOURCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
weft_set_warnings(weft_editor_lib)
weft_precompile_headers(weft_editor_lib ${WEFT_PCH_WIDGETS})

add_executable(weft_editor main.cpp)
set_target_properties(weft_editor PROPERTIES OUTPUT_NAME weft-editor AUTOMOC ON)
target_link_libraries(weft_editor PRIVATE weft_editor_lib)
weft_set_warnings(weft_editor)
install(TARGETS weft_editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

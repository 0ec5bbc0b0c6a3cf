# libweft: the framework. No Qt here: the CLI, batch jobs and plugins run headless.

configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/weft/Version.h @ONLY)

file(GLOB WEFT_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB WEFT_FRAMEWORK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/weft/*.h)

add_library(weft SHARED ${WEFT_FRAMEWORK_SOURCES} ${WEFT_FRAMEWORK_HEADERS})
add_library(weft::weft ALIAS weft)
target_include_directories(weft PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(weft
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
target_compile_definitions(weft PUBLIC EIGEN_MPL2_ONLY)
# The public headers are C++20: a plugin built against the installed weft::weft gets it too.
target_compile_features(weft PUBLIC cxx_std_20)
# parallelFor (Parallel.h) runs on a pool of std::threads inside libweft: plugins and front
# ends call it and need no threading flags of their own.
find_package(Threads REQUIRED)
target_link_libraries(weft PRIVATE Threads::Threads)
set_target_properties(weft PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
weft_set_warnings(weft)
weft_precompile_headers(weft)

# The include directory of the exported target comes from its INSTALL_INTERFACE above.
install(TARGETS weft EXPORT WeftTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${WEFT_FRAMEWORK_HEADERS} ${CMAKE_CURRENT_BINARY_DIR}/include/weft/Version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/weft)

# The SDK's CMake package, installed in <prefix>/<libdir>/cmake/Weft: WeftConfig.cmake (finds
# Eigen, includes the exported targets and weft_add_plugin), WeftConfigVersion.cmake and
# WeftTargets.cmake (the imported target weft::weft, from the export set of libweft).
include(CMakePackageConfigHelpers)

set(WEFT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Weft)
set(WEFT_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/weft/plugins)
set(WEFT_EIGEN_MIN_VERSION 3.3)

install(EXPORT WeftTargets NAMESPACE weft:: FILE WeftTargets.cmake
  DESTINATION ${WEFT_CMAKE_INSTALL_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/WeftConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/WeftConfig.cmake
  INSTALL_DESTINATION ${WEFT_CMAKE_INSTALL_DIR}
  PATH_VARS WEFT_PLUGIN_INSTALL_DIR CMAKE_INSTALL_BINDIR)
# The build key holds the exact version: a plugin built against another one is refused.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/WeftConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)

install(FILES
  ${CMAKE_BINARY_DIR}/cmake/WeftConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/WeftConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/WeftPlugin.cmake
  DESTINATION ${WEFT_CMAKE_INSTALL_DIR})

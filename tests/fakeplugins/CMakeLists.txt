# Plugins that exist only to exercise the registry (tests/framework/test_registry.cpp).
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${WEFT_TEST_PLUGIN_DIR})
set(WEFT_PLUGIN_NO_INSTALL ON)
weft_add_plugin(fake_good fake_good.cpp)
weft_add_plugin(fake_duplicate fake_duplicate.cpp)
weft_add_plugin(fake_wrong_abi fake_wrong_abi.cpp)
weft_add_plugin(fake_wrong_build_key fake_wrong_build_key.cpp)
weft_add_plugin(fake_throwing fake_throwing.cpp)
# A shared library with no entry point.
add_library(not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES PREFIX "" OUTPUT_NAME "weft_not_a_plugin"
  LIBRARY_OUTPUT_DIRECTORY ${WEFT_TEST_PLUGIN_DIR})
set_property(GLOBAL APPEND PROPERTY WEFT_PLUGIN_TARGETS not_a_plugin)
# Components that fail while a scene loads or runs (the bad-input and non-finite guard tests).
# In a folder of their own, so that loading the folder above still finds exactly the registry
# tests' plugins.
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${WEFT_TEST_PLUGIN_DIR}/failing)
weft_add_plugin(fake_failing fake_failing.cpp)
# One source built as successive versions of one plugin (the live reload tests), in a folder
# of their own for the same reason.
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${WEFT_TEST_PLUGIN_DIR}/reloadable)
foreach(version 1 2 3)
  weft_add_plugin(fake_reloadable_v${version} fake_reloadable.cpp)
  target_compile_definitions(fake_reloadable_v${version} PRIVATE FAKE_VERSION=${version})
endforeach()
# A third-party plugin whose components take the standard roles under other names (the role
# tests of the editor, weft bench and the solvers), in a folder of its own.
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${WEFT_TEST_PLUGIN_DIR}/third_party)
weft_add_plugin(fake_third_party fake_third_party.cpp)

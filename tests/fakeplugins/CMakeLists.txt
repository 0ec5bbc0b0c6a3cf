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

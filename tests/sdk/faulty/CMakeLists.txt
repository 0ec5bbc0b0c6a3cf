# Plugins with the mistakes a plugin author makes, built against an installed Weft by
# tests/sdk/test_sdk.cpp to check what weft says about each:
#  - weft_faulty.so (in build/plugins): a force whose constructor throws, and a force that
#    throws from addForces at a chosen step;
#  - weft_faulty_other_version.so (in build/other): a plugin whose build key names another
#    Weft version, as one built against another release's headers does;
#  - with FAULTY_PRETEND_COMPILER_VERSION, the configure step as another compiler sees it.
cmake_minimum_required(VERSION 3.24)
project(weft_faulty LANGUAGES CXX)
# Configured once more as if by another compiler version, to see the SDK's warning that its
# plugins would be refused.
if(FAULTY_PRETEND_COMPILER_VERSION)
  set(CMAKE_CXX_COMPILER_VERSION ${FAULTY_PRETEND_COMPILER_VERSION})
endif()
find_package(Weft REQUIRED)

weft_add_plugin(faulty Faulty.cpp)
set(WEFT_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/other)
weft_add_plugin(faulty_other_version OtherVersion.cpp)

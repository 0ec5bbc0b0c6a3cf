# weft_set_warnings(TARGET): the project's warning level, applied to every target it builds.
# No -Wshadow: GCC 12 reports scoped enumerators such as ParamType::Real as shadowing.
# -Wno-restrict: GCC 12 gives false -Wrestrict reports on std::string concatenation (GCC bug 105329).
function(weft_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                           -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wno-restrict)
  endif()
endfunction()

weft_add_plugin(springs SpringForce.cpp SpringLayout.cpp Plugin.cpp)
# std::sqrt without errno lets the spring loop use vector square roots; the results are the
# same correctly rounded values (a squared length is never negative). No contraction into
# fused multiply-adds, even where -march allows them: a spring's force is computed by vector
# loops and by scalar code, and both must round alike for the results not to depend on the
# thread count. Loops start on 64-byte boundaries: where the code before them happened to
# leave them changed the whole evaluation's speed by 5 to 9 % from one unrelated edit to the
# next.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(springs PRIVATE -fno-math-errno -ffp-contract=off -falign-loops=64)
endif()

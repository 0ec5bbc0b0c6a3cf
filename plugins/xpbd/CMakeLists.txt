weft_add_plugin(xpbd Xpbd.cpp SpringChains.cpp ChainSolver.cpp ChainSweep.cpp Tethers.cpp LensBlock.cpp
  ParticleSteps.cpp Plugin.cpp)
# sqrt without errno and arithmetic without trap semantics let GCC vectorise the solver's
# loops (ChainSolver.cpp); the results are the same correctly rounded values. No contraction
# into fused multiply-adds: AVX-512F has them, and its clones (LensBlock.cpp,
# ParticleSteps.cpp) would round differently from the code for other processors.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(xpbd PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
endif()

#pragma once
// The command line's exit codes, as the README documents them.

namespace weft::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitSimulationFailed = 1;  // the state turned non-finite
inline constexpr int kExitBadInput = 2;          // arguments, scene, mesh or plugin

}  // namespace weft::cli

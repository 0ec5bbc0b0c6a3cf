#pragma once
// The shortest text that reads back as the same double (std::to_chars guarantees it for either
// notation), as scenes are written and as the value grammar reads it: plain decimals for
// ordinary magnitudes (0.0008 rather than 8e-04), exponents for the very small and the very
// large, `.nan`, `.inf` and `-.inf` for the values that are not finite.

#include <string>

namespace weft {

std::string shortestNumberText(double value);

}  // namespace weft

#pragma once
// What every cloth that a builder returns must satisfy, whatever file it came from: the
// arrays agree, every number is finite, every particle has a positive mass, every spring
// joins two particles at a positive rest length. A cloth that breaks one of them would turn
// non-finite in its first step or index out of range in a component.

#include <weft/Cloth.h>

#include <string>

namespace weft::fuzz {

// Empty when the cloth is sound, otherwise the first problem found.
std::string clothInvariantProblem(const Cloth& cloth);

}  // namespace weft::fuzz

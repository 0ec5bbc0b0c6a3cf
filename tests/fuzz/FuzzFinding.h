#pragma once
// What a fuzz input revealed that is not a clean refusal: a broken invariant, a saved scene
// that does not load again, an exception type the API does not document. The fuzzers turn it
// into a crash (so that libFuzzer keeps the input), the regression test into a failure.

#include <stdexcept>

namespace weft::fuzz {

class FuzzFinding : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

}  // namespace weft::fuzz

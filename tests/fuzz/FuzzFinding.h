#pragma once
// What a fuzz input revealed that is not a clean refusal: a broken invariant, a saved scene
// that does not load again, an exception type the API does not document. The fuzzers turn it
// into a crash (so that libFuzzer keeps the input), the regression test into a failure.

#include <stdexcept>
#include <string>
#include <typeinfo>

namespace weft::fuzz {

class FuzzFinding : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

// The finding for an exception of a type that `during` ("parseScene") does not document.
// Call from inside a catch block.
[[noreturn]] inline void throwUndocumented(const char* during, const std::exception& e) {
    throw FuzzFinding(std::string(during) + " threw " + typeid(e).name() +
                      ", which the API does not document: " + e.what());
}

}  // namespace weft::fuzz

// libFuzzer harness: bytes as a scene file, or with WEFT_FUZZ_SWEEP as a sweep file, with the
// standard plugins of this build (SceneInput.h and SweepInput.h describe the paths). Run with
// tests/fuzz/run.sh; see docs/reliability.md.

#include "FuzzFinding.h"
#include "SceneInput.h"
#include "SweepInput.h"

#include <weft/Registry.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

// Scene and sweep files are a few kilobytes; larger inputs only slow the search down.
constexpr std::size_t kMaxInputBytes = 64 * 1024;

weft::Registry* registry = nullptr;

}  // namespace

// The plugins are loaded before the first input, so that libFuzzer knows their coverage
// counters from the start and no input pays for the loading.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    static weft::Registry standard;
    standard.loadDirectories({weft::Registry::builtinPluginDirectory()});
    if (standard.components().empty()) {
        std::fprintf(stderr, "fuzz: no component loaded from %s\n",
                     weft::Registry::builtinPluginDirectory().c_str());
        std::abort();
    }
    registry = &standard;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > kMaxInputBytes) return -1;  // not added to the corpus
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
#ifdef WEFT_FUZZ_SWEEP
        // A sweep beside the repository's own, which may name any scene of the repository.
        weft::fuzz::runSweepInput(bytes, *registry, WEFT_FUZZ_SOURCE_DIR "/scenes/sweeps",
                                  WEFT_FUZZ_SOURCE_DIR);
#else
        weft::fuzz::runSceneInput(bytes, *registry, WEFT_FUZZ_DATA_DIR);
#endif
    } catch (const weft::fuzz::FuzzFinding& finding) {
        std::fprintf(stderr, "fuzz finding: %s\n", finding.what());
        std::abort();
    }
    return 0;
}

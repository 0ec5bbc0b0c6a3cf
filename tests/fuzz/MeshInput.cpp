#include "MeshInput.h"

#include "ClothInvariants.h"
#include "FuzzFinding.h"

#include <weft/ClothBuilder.h>

#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace weft::fuzz {

InputResult runMeshFile(const std::filesystem::path& file) {
    ClothSpec spec;
    spec.mesh = file.string();
    try {
        const Cloth cloth = buildCloth(spec, file.parent_path());
        if (std::string problem = clothInvariantProblem(cloth); !problem.empty())
            throw FuzzFinding("the built cloth is unsound: " + problem);
    } catch (const BuildError& e) {
        return {InputOutcome::Refused, e.what()};
    } catch (const FuzzFinding&) {
        throw;
    } catch (const std::exception& e) {
        throwUndocumented("buildCloth", e);
    }
    return {InputOutcome::Loaded, {}};
}

namespace {

// One folder per process, removed at exit; every input overwrites the same file in it.
const std::filesystem::path& scratchFolder() {
    static const std::filesystem::path folder = [] {
        auto path = std::filesystem::temp_directory_path() /
                    ("weft_fuzz_mesh_" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        return path;
    }();
    static const bool removeAtExit = [] {
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(folder, ignored);
        });
        return true;
    }();
    (void)removeAtExit;
    return folder;
}

}  // namespace

InputResult runMeshInput(std::string_view bytes, const std::string& extension) {
    const std::filesystem::path file = scratchFolder() / ("input." + extension);
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        if (!out) throw std::runtime_error("cannot write " + file.string());
    }
    return runMeshFile(file);
}

}  // namespace weft::fuzz

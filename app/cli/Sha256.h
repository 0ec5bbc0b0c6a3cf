#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files, for the input files a sweep's manifest names.
// Written here rather than linked: the command line needs one hash of a few small files, and
// no library of Weft's dependencies offers it (tests/cli/test_sha256 checks it against the
// standard's test vectors and against Qt's implementation).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace weft::cli {

class Sha256 {
public:
    Sha256();
    void add(const void* data, std::size_t size);
    // The digest of everything added; the object is spent afterwards.
    std::array<std::uint8_t, 32> finish();

private:
    void compress(const std::uint8_t* block);
    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t totalBytes_ = 0;
};

// Lowercase hexadecimal, 64 characters.
std::string sha256Hex(const std::string& bytes);
// The file's digest in hexadecimal, or nothing when it cannot be read.
std::optional<std::string> sha256OfFile(const std::filesystem::path& file);

}  // namespace weft::cli

#include "GlbLayout.h"

#include "MeshFiles.h"

#include <weft/ClothBuilder.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <string>

namespace weft {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF", little-endian
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint64_t kHeaderBytes = 12, kChunkHeaderBytes = 8;

// Reads `count` bytes at `offset`; false when the file ends first.
bool readAt(std::ifstream& in, std::uint64_t offset, unsigned char* out, std::size_t count) {
    in.seekg(std::streamoff(offset));
    in.read(reinterpret_cast<char*>(out), std::streamsize(count));
    return in.gcount() == std::streamsize(count);
}

}  // namespace

bool looksLikeGlb(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::array<unsigned char, 4> magic{};
    return readAt(in, 0, magic.data(), magic.size()) && littleEndian32(magic.data()) == kMagic;
}

bool isGlb(std::string_view bytes) {
    return bytes.size() >= 4 && littleEndian32(bytes.data()) == kMagic;
}

void checkGlbLayout(const std::filesystem::path& file) {
    const std::string name = "GLB file '" + file.string() + "'";
    const auto fail = [&](const std::string& what) {
        throw BuildError("cloth.mesh", name + ": " + what);
    };
    std::ifstream in(file, std::ios::binary);
    const std::uint64_t size = std::filesystem::file_size(file);
    std::array<unsigned char, kHeaderBytes> header{};
    if (!readAt(in, 0, header.data(), header.size()))
        fail("the file ends inside its 12-byte header");
    const std::uint32_t version = littleEndian32(header.data() + 4);
    if (version != 2) fail("version " + std::to_string(version) + "; expected glTF 2");
    const std::uint64_t length = littleEndian32(header.data() + 8);
    if (length != size)
        fail("the header says the file has " + std::to_string(length) + " bytes; it has " +
             std::to_string(size));
    std::uint64_t at = kHeaderBytes;
    for (int chunk = 0; at < size; ++chunk) {
        std::array<unsigned char, kChunkHeaderBytes> chunkHeader{};
        if (size - at < kChunkHeaderBytes ||
            !readAt(in, at, chunkHeader.data(), chunkHeader.size()))
            fail("chunk " + std::to_string(chunk) + " at byte " + std::to_string(at) +
                 ": the file ends inside its 8-byte header");
        const std::uint64_t chunkLength = littleEndian32(chunkHeader.data());
        if (chunk == 0 && littleEndian32(chunkHeader.data() + 4) != kJsonChunk)
            fail("the first chunk is not the JSON chunk");
        at += kChunkHeaderBytes;
        if (chunkLength > size - at)
            fail("chunk " + std::to_string(chunk) + " at byte " +
                 std::to_string(at - kChunkHeaderBytes) + " declares " +
                 std::to_string(chunkLength) + " bytes; only " + std::to_string(size - at) +
                 " are left");
        at += chunkLength;
    }
}

}  // namespace weft

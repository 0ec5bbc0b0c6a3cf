// PC2, the point cache of 3ds Max that Blender's Mesh Cache modifier, Maya and Houdini read:
// a 32-byte header (the signature `POINTCACHE2\0`, version 1, the point count, the start
// frame, the sampling in frames, the sample count), then every sample's points as
// little-endian float triples. One point per particle, in the mesh file's vertex order.

#include "AnimationWriters.h"
#include "PointSamples.h"

#include <weft/AtomicFile.h>

namespace weft {

namespace {

class Pc2Writer final : public AnimationWriter {
public:
    explicit Pc2Writer(std::filesystem::path file) : file_(std::move(file)) {}

    void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>&) override {
        samples_.add(cloth);
    }

    void finish() override {
        const std::int32_t points = samples_.pointCount(file_, "PC2");
        std::string out;
        out.reserve(32 + samples_.bytes().size());
        out.append("POINTCACHE2\0", 12);
        appendInt32(out, 1, ByteOrder::Little);  // version
        appendInt32(out, points, ByteOrder::Little);
        appendFloat(out, 0.0f, ByteOrder::Little);  // start frame
        appendFloat(out, 1.0f, ByteOrder::Little);  // a sample every frame
        appendInt32(out, samples_.frames(), ByteOrder::Little);
        out += samples_.bytes();
        writeFileAtomically(file_, out);
    }

    int frames() const override { return samples_.frames(); }

private:
    std::filesystem::path file_;
    PointSamples samples_{ByteOrder::Little};
};

}  // namespace

std::unique_ptr<AnimationWriter> makePc2Writer(const std::filesystem::path& file) {
    return std::make_unique<Pc2Writer>(file);
}

}  // namespace weft

// MDD, LightWave's point cache, read by Blender's Mesh Cache modifier, Houdini and After
// Effects: big-endian throughout, the frame count and point count (32-bit integers), each
// frame's time in seconds, then each frame's points as float triples. One point per
// particle, in the mesh file's vertex order.

#include "AnimationWriters.h"
#include "PointSamples.h"

#include <weft/AtomicFile.h>

namespace weft {

namespace {

class MddWriter final : public AnimationWriter {
public:
    MddWriter(std::filesystem::path file, const ExportOptions& options)
        : file_(std::move(file)), frameRate_(options.frameRate) {}

    void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>&) override {
        samples_.add(cloth);
    }

    void finish() override {
        const std::int32_t points = samples_.pointCount(file_, "MDD");
        const int frames = samples_.frames();
        std::string out;
        out.reserve(8 + 4 * std::size_t(frames) + samples_.bytes().size());
        appendInt32(out, frames, ByteOrder::Big);
        appendInt32(out, points, ByteOrder::Big);
        for (int f = 0; f < frames; ++f)
            appendFloat(out, float(double(f) / frameRate_), ByteOrder::Big);
        out += samples_.bytes();
        writeFileAtomically(file_, out);
    }

    int frames() const override { return samples_.frames(); }

private:
    std::filesystem::path file_;
    double frameRate_;
    PointSamples samples_{ByteOrder::Big};
};

}  // namespace

std::unique_ptr<AnimationWriter> makeMddWriter(const std::filesystem::path& file,
                                               const ExportOptions& options) {
    return std::make_unique<MddWriter>(file, options);
}

}  // namespace weft

// A folder of OBJ files, one per frame (frame_00000.obj, frame_00001.obj, ...), each written
// as soon as its frame is in: the export that a long run can stop at any time.

#include "AnimationWriters.h"

#include <weft/ObjWriter.h>

#include <cstdio>

namespace weft {

namespace {

class ObjFramesWriter final : public AnimationWriter {
public:
    explicit ObjFramesWriter(std::filesystem::path folder) : folder_(std::move(folder)) {}

    void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>&) override {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.obj", frames_);
        writeObj(folder_ / name, cloth, "weft frame " + std::to_string(frames_));
        ++frames_;
    }
    void finish() override {}
    int frames() const override { return frames_; }

private:
    std::filesystem::path folder_;
    int frames_ = 0;
};

}  // namespace

std::unique_ptr<AnimationWriter> makeObjFramesWriter(const std::filesystem::path& folder) {
    return std::make_unique<ObjFramesWriter>(folder);
}

}  // namespace weft

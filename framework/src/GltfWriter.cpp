// glTF 2.0 (tinygltf): each mesh once, with its first frame as the base and every later frame
// as a morph target (the displacement of positions and normals from the base), and an
// animation whose weights switch from one target to the next at the frame times, blending
// linearly between them. Morph targets are what every glTF viewer plays (three.js, Blender's
// importer, the Khronos sample viewer); the cloth keeps its texture coordinates (glTF puts
// v = 0 at the top of an image, so v is turned over) and the scene's texture, embedded, and is
// drawn from both sides.

#include "AnimatedMeshes.h"
#include "AnimationWriters.h"

#include <weft/AtomicFile.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace weft {

namespace {

class GltfBuilder {
public:
    explicit GltfBuilder(double frameRate) : frameRate_(frameRate) {
        model_.asset.version = "2.0";
        model_.asset.generator = "Weft";
        model_.buffers.emplace_back();
        model_.scenes.emplace_back();
        model_.defaultScene = 0;
        tinygltf::Material cloth;
        cloth.name = "cloth";
        cloth.doubleSided = true;
        cloth.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1.0};
        cloth.pbrMetallicRoughness.metallicFactor = 0.0;
        cloth.pbrMetallicRoughness.roughnessFactor = 0.9;
        model_.materials.push_back(cloth);
        tinygltf::Material collider = cloth;
        collider.name = "collider";
        collider.doubleSided = false;
        collider.pbrMetallicRoughness.baseColorFactor = {0.45, 0.5, 0.55, 1.0};
        model_.materials.push_back(collider);
    }

    // The image as the cloth's base colour, its bytes in the buffer (glTF reads PNG and JPEG
    // only: other images are left out).
    void addClothTexture(const std::filesystem::path& image) {
        std::string extension = image.extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const char* mime = extension == ".png"                           ? "image/png"
                           : extension == ".jpg" || extension == ".jpeg" ? "image/jpeg"
                                                                         : nullptr;
        if (!mime) return;
        std::ifstream in(image, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof())
            throw std::runtime_error("cannot read the texture '" + image.string() + "'");
        if (bytes.empty()) return;
        tinygltf::Image picture;
        picture.name = image.filename().string();
        picture.mimeType = mime;
        picture.bufferView = view(bytes.data(), bytes.size(), 0);
        model_.images.push_back(picture);
        tinygltf::Texture texture;
        texture.source = int(model_.images.size() - 1);
        model_.textures.push_back(texture);
        tinygltf::Material& cloth = model_.materials.front();
        cloth.pbrMetallicRoughness.baseColorTexture.index = int(model_.textures.size() - 1);
        cloth.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    }

    void addMesh(const MeshAnimation& animation, bool isCloth) {
        const std::size_t n = animation.vertexCount();
        if (n == 0 || animation.triangles.empty()) return;
        const std::vector<Vec3>& base = animation.positions.front();
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.material = isCloth ? 0 : 1;
        primitive.attributes["POSITION"] = vec3Accessor(base, true);
        primitive.attributes["NORMAL"] = vec3Accessor(animation.normals.front(), false);
        if (!animation.uv.empty()) {
            std::vector<float> uv;
            uv.reserve(2 * n);
            for (const Vec2& t : animation.uv) {
                uv.push_back(t.x());
                uv.push_back(1.0f - t.y());
            }
            primitive.attributes["TEXCOORD_0"] =
                accessor(view(uv.data(), uv.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
                         TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_VEC2);
        }
        std::vector<std::uint32_t> indices;
        indices.reserve(3 * animation.triangles.size());
        for (const auto& t : animation.triangles) indices.insert(indices.end(), t.begin(), t.end());
        primitive.indices =
            accessor(view(indices.data(), indices.size() * sizeof(std::uint32_t),
                          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);

        const bool animated = animation.animated();
        const std::size_t targets = animated ? animation.positions.size() - 1 : 0;
        std::vector<Vec3> delta(n);
        for (std::size_t f = 1; f <= targets; ++f) {
            std::map<std::string, int> target;
            for (std::size_t k = 0; k < n; ++k) delta[k] = animation.positions[f][k] - base[k];
            target["POSITION"] = vec3Accessor(delta, true);
            for (std::size_t k = 0; k < n; ++k)
                delta[k] = animation.normals[f][k] - animation.normals.front()[k];
            target["NORMAL"] = vec3Accessor(delta, false);
            primitive.targets.push_back(std::move(target));
        }

        tinygltf::Mesh mesh;
        mesh.name = animation.name;
        mesh.primitives.push_back(std::move(primitive));
        mesh.weights.assign(targets, 0.0);
        model_.meshes.push_back(std::move(mesh));

        tinygltf::Node node;
        node.name = animation.name;
        node.mesh = int(model_.meshes.size() - 1);
        model_.nodes.push_back(std::move(node));
        const int nodeIndex = int(model_.nodes.size() - 1);
        model_.scenes.front().nodes.push_back(nodeIndex);
        if (targets > 0) animateWeights(nodeIndex, animation.positions.size());
    }

    std::string serialize(bool binary) {
        if (!model_.animations.empty() && model_.animations.front().channels.empty())
            model_.animations.clear();
        std::ostringstream out;
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model_, out, !binary, binary))
            throw std::runtime_error("tinygltf could not serialise the animation");
        return out.str();
    }

private:
    // Frame f shows target f - 1 at full weight (frame 0 is the base): a linear sampler
    // blends each frame into the next.
    void animateWeights(int node, std::size_t frames) {
        if (times_ < 0) {
            std::vector<float> times(frames);
            for (std::size_t f = 0; f < frames; ++f) times[f] = float(double(f) / frameRate_);
            times_ = accessor(view(times.data(), times.size() * sizeof(float), 0),
                              TINYGLTF_COMPONENT_TYPE_FLOAT, frames, TINYGLTF_TYPE_SCALAR);
            tinygltf::Accessor& input = model_.accessors[std::size_t(times_)];
            input.minValues = {times.front()};
            input.maxValues = {times.back()};
            model_.animations.emplace_back();
            model_.animations.front().name = "simulation";
        }
        const std::size_t targets = frames - 1;
        std::vector<float> weights(frames * targets, 0.0f);
        for (std::size_t f = 1; f < frames; ++f) weights[f * targets + (f - 1)] = 1.0f;
        tinygltf::AnimationSampler sampler;
        sampler.input = times_;
        sampler.output =
            accessor(view(weights.data(), weights.size() * sizeof(float), 0),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, weights.size(), TINYGLTF_TYPE_SCALAR);
        sampler.interpolation = "LINEAR";
        tinygltf::Animation& animation = model_.animations.front();
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = int(animation.samplers.size() - 1);
        channel.target_node = node;
        channel.target_path = "weights";
        animation.channels.push_back(channel);
    }

    int vec3Accessor(const std::vector<Vec3>& values, bool bounds) {
        std::vector<float> flat;
        flat.reserve(3 * values.size());
        std::vector<double> low(3, std::numeric_limits<double>::max());
        std::vector<double> high(3, std::numeric_limits<double>::lowest());
        for (const Vec3& v : values)
            for (int a = 0; a < 3; ++a) {
                flat.push_back(v[a]);
                low[std::size_t(a)] = std::min(low[std::size_t(a)], double(v[a]));
                high[std::size_t(a)] = std::max(high[std::size_t(a)], double(v[a]));
            }
        const int index =
            accessor(view(flat.data(), flat.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3);
        if (bounds) {
            model_.accessors[std::size_t(index)].minValues = low;
            model_.accessors[std::size_t(index)].maxValues = high;
        }
        return index;
    }

    // Appends bytes to the one buffer (4-byte aligned, as accessors of floats need).
    int view(const void* data, std::size_t bytes, int target) {
        std::vector<unsigned char>& buffer = model_.buffers.front().data;
        buffer.resize((buffer.size() + 3) & ~std::size_t(3), 0);
        tinygltf::BufferView bufferView;
        bufferView.buffer = 0;
        bufferView.byteOffset = buffer.size();
        bufferView.byteLength = bytes;
        bufferView.target = target;
        buffer.resize(buffer.size() + bytes);
        std::memcpy(buffer.data() + bufferView.byteOffset, data, bytes);
        model_.bufferViews.push_back(bufferView);
        return int(model_.bufferViews.size() - 1);
    }

    int accessor(int bufferView, int componentType, std::size_t count, int type) {
        tinygltf::Accessor a;
        a.bufferView = bufferView;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        model_.accessors.push_back(a);
        return int(model_.accessors.size() - 1);
    }

    double frameRate_;
    tinygltf::Model model_;
    int times_ = -1;
};

class GltfWriter final : public AnimationWriter {
public:
    GltfWriter(std::filesystem::path file, const ExportOptions& options, bool binary)
        : file_(std::move(file)),
          options_(options),
          binary_(binary),
          meshes_(options.withColliders, Seams::Split) {}

    void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>& colliders) override {
        meshes_.add(cloth, colliders);
    }

    void finish() override {
        GltfBuilder builder(options_.frameRate);
        if (!options_.texture.empty()) builder.addClothTexture(options_.texture);
        for (std::size_t m = 0; m < meshes_.meshes().size(); ++m)
            builder.addMesh(meshes_.meshes()[m], m == 0);
        std::string bytes;
        try {
            bytes = builder.serialize(binary_);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error("cannot write '" + file_.string() + "': " + e.what());
        }
        writeFileAtomically(file_, bytes);
    }

    int frames() const override { return meshes_.frames(); }

private:
    std::filesystem::path file_;
    ExportOptions options_;
    bool binary_;
    AnimatedMeshes meshes_;
};

}  // namespace

std::unique_ptr<AnimationWriter> makeGltfWriter(const std::filesystem::path& file,
                                                const ExportOptions& options, bool binary) {
    return std::make_unique<GltfWriter>(file, options, binary);
}

}  // namespace weft

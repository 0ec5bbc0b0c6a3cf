#include "GltfReferences.h"

#include "GlbLayout.h"
#include "MeshFileWords.h"
#include "MeshFiles.h"

#include <weft/ClothBuilder.h>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace weft {

namespace {

// A cloth takes no image from the file (its texture is the scene's `texture`): tinygltf reads
// the images' bytes but does not decode them.
bool leaveImageUndecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                         const unsigned char*, int, void*) {
    return true;
}

// Finds the first key that an object of the JSON text gives twice. Readers disagree on which
// of the two counts (tinygltf took the last "meshes", assimp the first, so the file it read
// was not the one checked): such a file is refused.
class RepeatedKeys : public nlohmann::json_sax<nlohmann::json> {
public:
    std::string repeated;

    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override {
        keys_.emplace_back();
        return true;
    }
    bool key(string_t& key) override {
        if (keys_.back().insert(key).second) return true;
        repeated = key;
        return false;  // stops the parse
    }
    bool end_object() override {
        keys_.pop_back();
        return true;
    }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    // Malformed JSON is tinygltf's to report.
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
        return false;
    }

private:
    std::vector<std::set<std::string>> keys_;
};

// The JSON of a file's bytes: the whole of a .gltf, the first chunk of a GLB (whose layout
// checkGlbLayout has checked: the JSON chunk, its length in bytes 12 to 15, from byte 20).
std::string_view jsonText(std::string_view bytes, bool glb) {
    if (!glb) return bytes;
    if (bytes.size() < 20) return {};
    return bytes.substr(20, littleEndian32(bytes.data() + 12));
}

class ReferenceCheck {
public:
    ReferenceCheck(const tinygltf::Model& model, const std::string& fileName)
        : model_(model), fileName_(fileName) {}

    void run() {
        for (std::size_t k = 0; k < model_.bufferViews.size(); ++k) bufferView(k);
        for (std::size_t k = 0; k < model_.accessors.size(); ++k) accessor(k);
        for (std::size_t k = 0; k < model_.meshes.size(); ++k) mesh(k);
        for (std::size_t k = 0; k < model_.materials.size(); ++k) material(k);
        for (std::size_t k = 0; k < model_.textures.size(); ++k) {
            const std::string what = "texture " + std::to_string(k);
            optional(model_.textures[k].source, model_.images.size(), what + "'s image");
            optional(model_.textures[k].sampler, model_.samplers.size(), what + "'s sampler");
        }
        for (std::size_t k = 0; k < model_.skins.size(); ++k) skin(k);
        for (std::size_t k = 0; k < model_.animations.size(); ++k) animation(k);
        nodes();
        for (std::size_t k = 0; k < model_.scenes.size(); ++k)
            for (const int node : model_.scenes[k].nodes)
                required(node, model_.nodes.size(), "scene " + std::to_string(k) + "'s node");
        optional(model_.defaultScene, model_.scenes.size(), "the default scene");
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw BuildError("cloth.mesh", "mesh file '" + fileName_ + "' (glTF): " + what);
    }

    // An index that must name one of `count` things; -1 stands for none where it may.
    void required(int index, std::size_t count, const std::string& what) const {
        if (index < 0 || std::size_t(index) >= count)
            fail(what + " is " + std::to_string(index) + "; the file has " + std::to_string(count));
    }
    void optional(int index, std::size_t count, const std::string& what) const {
        if (index != -1) required(index, count, what);
    }

    void bufferView(std::size_t k) const {
        const tinygltf::BufferView& view = model_.bufferViews[k];
        const std::string what = "buffer view " + std::to_string(k);
        required(view.buffer, model_.buffers.size(), what + "'s buffer");
        const std::size_t size = model_.buffers[std::size_t(view.buffer)].data.size();
        if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
            fail(what + " takes bytes " + std::to_string(view.byteOffset) + " to " +
                 std::to_string(view.byteOffset + view.byteLength) + " of a buffer of " +
                 std::to_string(size));
    }

    // `count` elements of `elementBytes` each, `stride` apart from `offset`, within the view.
    void fits(int viewIndex, std::size_t offset, std::size_t count, std::size_t elementBytes,
              std::size_t stride, const std::string& what) const {
        required(viewIndex, model_.bufferViews.size(), what + "'s buffer view");
        const std::size_t length = model_.bufferViews[std::size_t(viewIndex)].byteLength;
        if (count == 0) return;
        // In double: count and stride come from the file, and their product may overflow; a
        // value past 2^53 that rounds is far past any view's length anyway.
        const double end =
            double(offset) + double(count - 1) * double(stride) + double(elementBytes);
        if (end > double(length))
            fail(what + ": " + std::to_string(count) + " elements from byte " +
                 std::to_string(offset) + " reach past its buffer view's " +
                 std::to_string(length) + " bytes");
    }

    void accessor(std::size_t k) const {
        const tinygltf::Accessor& a = model_.accessors[k];
        const std::string what = "accessor " + std::to_string(k);
        const int componentBytes =
            tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
        const int components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
        if (componentBytes <= 0 || components <= 0)
            fail(what + " has an unknown component type or type");
        const std::size_t elementBytes = std::size_t(componentBytes) * std::size_t(components);
        if (a.bufferView != -1) {
            required(a.bufferView, model_.bufferViews.size(), what + "'s buffer view");
            const int stride = a.ByteStride(model_.bufferViews[std::size_t(a.bufferView)]);
            if (stride <= 0)
                fail(what + "'s buffer view has a stride its components do not divide");
            fits(a.bufferView, a.byteOffset, a.count, elementBytes, std::size_t(stride), what);
        }
        if (!a.sparse.isSparse) return;
        if (a.sparse.count < 0 || std::size_t(a.sparse.count) > a.count)
            fail(what + " has " + std::to_string(a.sparse.count) + " sparse values of " +
                 std::to_string(a.count));
        const int indexBytes =
            tinygltf::GetComponentSizeInBytes(std::uint32_t(a.sparse.indices.componentType));
        if (indexBytes <= 0 || a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
            fail(what + "'s sparse indices or values are malformed");
        fits(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset),
             std::size_t(a.sparse.count), std::size_t(indexBytes), std::size_t(indexBytes),
             what + "'s sparse indices");
        fits(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset),
             std::size_t(a.sparse.count), elementBytes, elementBytes, what + "'s sparse values");
    }

    // Each attribute names an accessor of `vertices` elements (glTF: all of a primitive's
    // attributes have one count; assimp reads each as if it had POSITION's).
    void attributes(const std::map<std::string, int>& map, std::size_t vertices,
                    const std::string& what) const {
        for (const auto& [name, index] : map) {
            required(index, model_.accessors.size(), what + "'s " + name + " accessor");
            const std::size_t count = model_.accessors[std::size_t(index)].count;
            if (count != vertices)
                fail(what + "'s " + name + " has " + std::to_string(count) +
                     " elements and POSITION " + std::to_string(vertices));
        }
    }

    // Every index below the vertex count: assimp's reader of line loops and strips takes them
    // as they are (an index from another view's bytes crashed it).
    void indexValues(const tinygltf::Accessor& indices, std::size_t vertices,
                     const std::string& what) const {
        if (indices.sparse.isSparse) fail(what + "'s indices are a sparse accessor");
        const int type = indices.componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(what + "'s indices are not unsigned bytes, shorts or ints");
        if (indices.count > 0 && vertices == 0) fail(what + " has indices and no vertex");
        if (indices.bufferView == -1) return;  // all zero
        const tinygltf::BufferView& view = model_.bufferViews[std::size_t(indices.bufferView)];
        const std::size_t bytes =
            std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(type)));
        const std::size_t stride = std::size_t(indices.ByteStride(view));
        const unsigned char* first = model_.buffers[std::size_t(view.buffer)].data.data() +
                                     view.byteOffset + indices.byteOffset;
        for (std::size_t k = 0; k < indices.count; ++k) {
            std::uint32_t value = 0;  // little-endian
            for (std::size_t b = bytes; b-- > 0;) value = (value << 8) | first[k * stride + b];
            if (value >= vertices)
                fail(what + ": index " + std::to_string(k) + " is " + std::to_string(value) +
                     "; POSITION has " + std::to_string(vertices) + " vertices");
        }
    }

    void mesh(std::size_t k) const {
        for (std::size_t p = 0; p < model_.meshes[k].primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = model_.meshes[k].primitives[p];
            const std::string what =
                "mesh " + std::to_string(k) + ", primitive " + std::to_string(p);
            const auto position = primitive.attributes.find("POSITION");
            if (position == primitive.attributes.end()) fail(what + ": no POSITION attribute");
            required(position->second, model_.accessors.size(), what + "'s POSITION accessor");
            const std::size_t vertices = model_.accessors[std::size_t(position->second)].count;
            attributes(primitive.attributes, vertices, what);
            for (std::size_t t = 0; t < primitive.targets.size(); ++t)
                attributes(primitive.targets[t], vertices,
                           what + ", morph target " + std::to_string(t));
            optional(primitive.indices, model_.accessors.size(), what + "'s indices accessor");
            if (primitive.indices != -1)
                indexValues(model_.accessors[std::size_t(primitive.indices)], vertices, what);
            elementCount(primitive,
                         primitive.indices != -1
                             ? model_.accessors[std::size_t(primitive.indices)].count
                             : vertices,
                         what);
            optional(primitive.material, model_.materials.size(), what + "'s material");
        }
    }

    // As many elements (indices, or vertices without them) as the mode's shapes take: assimp
    // made a line loop of one index into a line of two and read past it.
    void elementCount(const tinygltf::Primitive& primitive, std::size_t count,
                      const std::string& what) const {
        struct Shape {
            std::size_t least, multiple;
        };
        Shape shape{};
        switch (primitive.mode) {
        case TINYGLTF_MODE_POINTS: shape = {1, 1}; break;
        case TINYGLTF_MODE_LINE: shape = {2, 2}; break;
        case TINYGLTF_MODE_LINE_LOOP:
        case TINYGLTF_MODE_LINE_STRIP: shape = {2, 1}; break;
        case TINYGLTF_MODE_TRIANGLES: shape = {3, 3}; break;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
        case TINYGLTF_MODE_TRIANGLE_FAN: shape = {3, 1}; break;
        default:
            fail(what + ": mode " + std::to_string(primitive.mode) +
                 " is not one of glTF's 0 to 6");
        }
        if (count < shape.least || count % shape.multiple != 0)
            fail(what + ": " + std::to_string(count) + (count == 1 ? " element" : " elements") +
                 " for mode " + std::to_string(primitive.mode) + ", which takes at least " +
                 std::to_string(shape.least) +
                 (shape.multiple > 1 ? " and a multiple of " + std::to_string(shape.multiple)
                                     : std::string()));
    }

    void material(std::size_t k) const {
        const tinygltf::Material& material = model_.materials[k];
        const std::string what = "material " + std::to_string(k) + "'s ";
        const std::size_t textures = model_.textures.size();
        optional(material.pbrMetallicRoughness.baseColorTexture.index, textures,
                 what + "base colour texture");
        optional(material.pbrMetallicRoughness.metallicRoughnessTexture.index, textures,
                 what + "metallic-roughness texture");
        optional(material.normalTexture.index, textures, what + "normal texture");
        optional(material.occlusionTexture.index, textures, what + "occlusion texture");
        optional(material.emissiveTexture.index, textures, what + "emissive texture");
    }

    void skin(std::size_t k) const {
        const tinygltf::Skin& skin = model_.skins[k];
        const std::string what = "skin " + std::to_string(k);
        optional(skin.inverseBindMatrices, model_.accessors.size(),
                 what + "'s inverse bind matrices");
        optional(skin.skeleton, model_.nodes.size(), what + "'s skeleton");
        for (const int joint : skin.joints) required(joint, model_.nodes.size(), what + "'s joint");
    }

    void animation(std::size_t k) const {
        const tinygltf::Animation& animation = model_.animations[k];
        const std::string what = "animation " + std::to_string(k);
        for (const tinygltf::AnimationChannel& channel : animation.channels) {
            required(channel.sampler, animation.samplers.size(), what + "'s channel sampler");
            required(channel.target_node, model_.nodes.size(), what + "'s channel node");
        }
        for (const tinygltf::AnimationSampler& sampler : animation.samplers) {
            required(sampler.input, model_.accessors.size(), what + "'s sampler input");
            required(sampler.output, model_.accessors.size(), what + "'s sampler output");
        }
    }

    // Every reference of every node, and the nodes a set of trees: no node the child of two,
    // none its own ancestor (assimp walks them recursively).
    void nodes() const {
        std::vector<int> parent(model_.nodes.size(), -1);
        for (std::size_t k = 0; k < model_.nodes.size(); ++k) {
            const tinygltf::Node& node = model_.nodes[k];
            const std::string what = "node " + std::to_string(k);
            optional(node.mesh, model_.meshes.size(), what + "'s mesh");
            optional(node.skin, model_.skins.size(), what + "'s skin");
            optional(node.camera, model_.cameras.size(), what + "'s camera");
            for (const int child : node.children) {
                required(child, model_.nodes.size(), what + "'s child");
                if (parent[std::size_t(child)] != -1)
                    fail("node " + std::to_string(child) + " is a child of nodes " +
                         std::to_string(parent[std::size_t(child)]) + " and " + std::to_string(k) +
                         "; glTF's nodes form trees");
                parent[std::size_t(child)] = int(k);
            }
        }
        // With one parent each, a walk up that lasts longer than there are nodes is a cycle.
        for (std::size_t k = 0; k < model_.nodes.size(); ++k) {
            int at = int(k);
            for (std::size_t steps = 0; at != -1; ++steps) {
                if (steps > model_.nodes.size())
                    fail("node " + std::to_string(k) +
                         " is its own ancestor; glTF's nodes form "
                         "trees");
                at = parent[std::size_t(at)];
            }
        }
    }

    const tinygltf::Model& model_;
    const std::string& fileName_;
};

}  // namespace

bool looksLikeGltf(const std::filesystem::path& file) {
    return hasExtension(file, ".gltf") || hasExtension(file, ".glb") || looksLikeGlb(file);
}

void checkGltfReferences(const std::filesystem::path& file) {
    const std::string name = file.string();
    const std::string bytes = readFileBytes(file);
    const bool glb = isGlb(bytes);
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw BuildError("cloth.mesh", "mesh file '" + name + "' (glTF) is larger than 4 GiB");
    RepeatedKeys keys;
    nlohmann::json::sax_parse(jsonText(bytes, glb), &keys, nlohmann::json::input_format_t::json,
                              false);
    if (!keys.repeated.empty())
        throw BuildError("cloth.mesh", "mesh file '" + name + "' (glTF): the key \"" +
                                           shownWord(keys.repeated) +
                                           "\" appears twice in one object");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(leaveImageUndecoded, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    // From the bytes already read; external buffers resolve against the file's folder.
    const std::string folder = file.parent_path().string();
    const auto length = static_cast<unsigned int>(bytes.size());
    const bool read =
        glb ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          length, folder)
            : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), length, folder);
    // tinygltf leaves out what it cannot read (a primitive without `attributes`) and says so
    // in `error`, yet returns true: assimp would read the file whole.
    if (!read || !error.empty()) {
        // tinygltf's messages end in a line break.
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        throw BuildError("cloth.mesh", "mesh file '" + name + "' is not a glTF 2.0 file: " +
                                           (error.empty() ? "tinygltf cannot read it" : error));
    }
    ReferenceCheck(model, name).run();
}

}  // namespace weft

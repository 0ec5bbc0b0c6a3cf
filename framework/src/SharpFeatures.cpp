#include <weft/SharpFeatures.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace weft {

namespace {

constexpr std::uint32_t kLeafSize = 4;
// The edges' tree holds pieces no longer than this fraction of the size of all the edges.
constexpr Real kPiece = Real(1) / 32;

bool boxesMeet(const Vec3& lowA, const Vec3& highA, const Vec3& lowB, const Vec3& highB) {
    return (lowA.array() <= highB.array()).all() && (lowB.array() <= highA.array()).all();
}

}  // namespace

void SharpFeatures::Tree::build(const std::vector<Vec3>& lows, const std::vector<Vec3>& highs) {
    nodes.clear();
    order.resize(lows.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
    if (order.empty()) return;
    nodes.reserve(2 * order.size() / kLeafSize + 2);
    // Median splits along the longest axis of the boxes' centres, depth first, so that an
    // inner node's first child is the next node.
    const auto split = [&](auto&& self, std::uint32_t begin, std::uint32_t end) -> std::uint32_t {
        const std::uint32_t index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        Vec3 low = lows[order[begin]], high = highs[order[begin]];
        Vec3 centreLow = (low + high) / 2, centreHigh = centreLow;
        for (std::uint32_t k = begin; k < end; ++k) {
            low = low.cwiseMin(lows[order[k]]);
            high = high.cwiseMax(highs[order[k]]);
            const Vec3 centre = (lows[order[k]] + highs[order[k]]) / 2;
            centreLow = centreLow.cwiseMin(centre);
            centreHigh = centreHigh.cwiseMax(centre);
        }
        nodes[index].low = low;
        nodes[index].high = high;
        if (end - begin <= kLeafSize) {
            nodes[index].first = begin;
            nodes[index].count = end - begin;
            return index;
        }
        int axis = 0;
        (centreHigh - centreLow).maxCoeff(&axis);
        const std::uint32_t middle = begin + (end - begin) / 2;
        std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) {
                             const Real ca = lows[a][axis] + highs[a][axis];
                             const Real cb = lows[b][axis] + highs[b][axis];
                             return ca < cb || (ca == cb && a < b);
                         });
        self(self, begin, middle);
        const std::uint32_t second = self(self, middle, end);
        nodes[index].first = second;
        return index;
    };
    split(split, 0, std::uint32_t(order.size()));
}

void SharpFeatures::Tree::query(const Vec3& low, const Vec3& high,
                                std::vector<std::uint32_t>& out) const {
    if (nodes.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes[index];
        if (!boxesMeet(node.low, node.high, low, high)) continue;
        if (node.count > 0) {
            out.insert(out.end(), order.begin() + node.first,
                       order.begin() + node.first + node.count);
            continue;
        }
        if (top + 2 > 64) continue;  // deeper than any median-split tree of 2^32 features
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
}

bool SharpFeatures::Tree::meets(const Vec3& low, const Vec3& high) const {
    if (nodes.empty()) return false;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes[index];
        if (!boxesMeet(node.low, node.high, low, high)) continue;
        if (node.count > 0) return true;
        if (top + 2 > 64) continue;
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
    return false;
}

bool SharpFeatures::anyNear(const Vec3& low, const Vec3& high) const {
    return edgeTree_.meets(low, high) || cornerTree_.meets(low, high);
}

SharpFeatures::SharpFeatures(std::vector<Edge> edges, std::vector<Corner> corners)
    : edges_(std::move(edges)), corners_(std::move(corners)) {
    std::vector<Vec3> lows, highs;
    if (!edges_.empty()) {
        Vec3 low = edges_[0].a, high = low;
        for (const Edge& e : edges_) {
            low = low.cwiseMin(e.a).cwiseMin(e.b);
            high = high.cwiseMax(e.a).cwiseMax(e.b);
        }
        const Real piece = kPiece * (high - low).norm();
        for (std::uint32_t k = 0; k < edges_.size(); ++k) {
            const Edge& e = edges_[k];
            const Real length = (e.b - e.a).norm();
            const int pieces = piece > 0 ? std::max(1, int(std::ceil(length / piece))) : 1;
            for (int i = 0; i < pieces; ++i) {
                const Vec3 from = e.a + (e.b - e.a) * (Real(i) / Real(pieces));
                const Vec3 to =
                    i + 1 == pieces ? e.b : Vec3(e.a + (e.b - e.a) * (Real(i + 1) / Real(pieces)));
                lows.push_back(from.cwiseMin(to));
                highs.push_back(from.cwiseMax(to));
                pieceEdge_.push_back(k);
            }
        }
    }
    edgeTree_.build(lows, highs);
    lows.clear();
    for (const Corner& c : corners_) lows.push_back(c.point);
    cornerTree_.build(lows, lows);
}

void SharpFeatures::edgesNear(const Vec3& low, const Vec3& high,
                              std::vector<std::uint32_t>& out) const {
    const std::size_t first = out.size();
    edgeTree_.query(low, high, out);
    for (std::size_t k = first; k < out.size(); ++k) out[k] = pieceEdge_[out[k]];
    // The pieces of one edge near the box, as that edge once.
    std::sort(out.begin() + std::ptrdiff_t(first), out.end());
    out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

void SharpFeatures::cornersNear(const Vec3& low, const Vec3& high,
                                std::vector<std::uint32_t>& out) const {
    cornerTree_.query(low, high, out);
}

SharpFeatures SharpFeatures::ofBox(const Vec3& halfExtents) {
    std::vector<Corner> corners;
    for (int i = 0; i < 8; ++i) {
        const Vec3 sign((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
        corners.push_back(Corner{sign.cwiseProduct(halfExtents), sign.normalized()});
    }
    // Corners i and i + 2^axis differ along `axis` only: an edge along that axis.
    std::vector<Edge> edges;
    for (int axis = 0; axis < 3; ++axis)
        for (int i = 0; i < 8; ++i) {
            if (i & (1 << axis)) continue;
            const Vec3& a = corners[i].point;
            const Vec3& b = corners[i | (1 << axis)].point;
            Vec3 normal = a;  // out along the two other axes
            normal[axis] = 0;
            edges.push_back(Edge{a, b, normal.cwiseSign().normalized()});
        }
    return SharpFeatures(std::move(edges), std::move(corners));
}

}  // namespace weft

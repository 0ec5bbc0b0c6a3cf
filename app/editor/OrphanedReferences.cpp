#include "OrphanedReferences.h"

#include <algorithm>

namespace weft::editor {

namespace {

template <class Item>
std::vector<std::pair<std::size_t, Item>> takeUnresolved(const Scene& scene,
                                                         std::vector<Item>& items) {
    std::vector<std::pair<std::size_t, Item>> taken;
    std::vector<Item> kept;
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (scene.find(items[k].component))
            kept.push_back(std::move(items[k]));
        else
            taken.emplace_back(k, std::move(items[k]));
    }
    items = std::move(kept);
    return taken;
}

template <class Item>
void putBack(const std::vector<std::pair<std::size_t, Item>>& taken, std::vector<Item>& items) {
    // In increasing index order, each lands at its old place among those already back.
    for (const auto& [index, item] : taken)
        items.insert(items.begin() + std::ptrdiff_t(std::min(index, items.size())), item);
}

}  // namespace

OrphanedReferences OrphanedReferences::takeFrom(Scene& scene) {
    OrphanedReferences orphans;
    orphans.events = takeUnresolved(scene, scene.events);
    orphans.tracks = takeUnresolved(scene, scene.tracks);
    return orphans;
}

void OrphanedReferences::restoreTo(Scene& scene) const {
    putBack(events, scene.events);
    putBack(tracks, scene.tracks);
}

}  // namespace weft::editor

#pragma once
// The overlay role: lines, arrows and points that any component may draw over the scene to
// show what it does (a wind's direction, a vortex's axis, the path of a pin on the move).
// The editor draws them on top of the cloth, with no code for any component.

#include <weft/Types.h>

#include <vector>

namespace weft {

struct Cloth;

// What a component draws: in world space, colours as linear RGB in [0, 1].
struct OverlayShapes {
    struct Line {
        Vec3 from, to;
        Vec3 color;
    };
    struct Point {
        Vec3 at;
        Vec3 color;
    };

    std::vector<Line> lines;
    std::vector<Line> arrows;  // a line with a head at `to`
    std::vector<Point> points;

    bool empty() const { return lines.empty() && arrows.empty() && points.empty(); }
};

class Overlay {
public:
    virtual ~Overlay();

    // Adds what to draw for the cloth as it is now. Runs between steps, with the
    // simulation's lock held; cheap (the editor asks at every frame it shows).
    virtual void addOverlay(const Cloth& cloth, OverlayShapes& shapes) const = 0;

protected:
    Overlay() = default;
    Overlay(const Overlay&) = default;
    Overlay& operator=(const Overlay&) = default;
};

}  // namespace weft

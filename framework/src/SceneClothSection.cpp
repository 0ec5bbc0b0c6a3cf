// The `cloth:` section: a grid or a mesh, its masses, and its springs (generated classes and
// an authored list). Vertex indices and per-vertex masses are checked against the vertex
// count where the section knows it, for a grid; a mesh's count is the builder's to check.

#include "SceneClothSection.h"

#include "ValueGrammar.h"

#include <weft/ClothBuilder.h>

#include <cstdint>
#include <limits>

namespace weft::detail {

namespace {

const std::vector<std::string> kClothKeys = {"grid",    "mesh",    "mass",   "vertex_mass",
                                             "density", "springs", "texture"};
const std::vector<std::string> kGridKeys = {"rows", "cols", "width", "height", "origin", "plane"};
const std::vector<std::string> kSpringsKeys = {"structural", "shear", "bend", "list"};
const std::vector<std::string> kSpringClassKeys = {"stiffness", "damping"};

void readGrid(SceneReader& reader, const Field& f, GridSpec& grid) {
    if (f.value.IsNull()) return;  // `grid:` alone: every default
    const auto fields = reader.readMap(f.value, f.where(), "cloth.grid");
    if (!fields) return;
    reader.checkKeys(*fields, kGridKeys, "cloth.grid");
    for (const char* key : {"rows", "cols"}) {
        const Field* g = fields->find(key);
        if (!g) continue;
        const std::string what = std::string("cloth.grid.") + key;
        const auto n = reader.integer(g->value, g->where(), what);
        if (!n) continue;
        if (*n < 2) {
            reader.error(g->where(),
                         what + " is " + std::to_string(*n) + "; a grid needs at least 2 " + key);
            continue;
        }
        if (*n > std::numeric_limits<Index>::max()) {
            reader.error(g->where(), what + " is " + std::to_string(*n) + "; too many vertices");
            continue;
        }
        (std::string(key) == "rows" ? grid.rows : grid.cols) = static_cast<int>(*n);
    }
    if (static_cast<std::int64_t>(grid.rows) * grid.cols > std::numeric_limits<Index>::max())
        reader.error(f.where(),
                     "cloth.grid: " + std::to_string(grid.rows) + " x " +
                         std::to_string(grid.cols) + " = " +
                         std::to_string(static_cast<std::int64_t>(grid.rows) * grid.cols) +
                         " vertices are more than a cloth can index (at most " +
                         std::to_string(std::numeric_limits<Index>::max()) +
                         "), and would need about " +
                         formatBytes(gridClothBytes(grid, ClothSpec{})) + " of memory");
    if (const Field* g = fields->find("width"))
        if (const auto w = reader.positive(*g, "cloth.grid.width")) grid.width = *w;
    if (const Field* g = fields->find("height"))
        if (const auto h = reader.positive(*g, "cloth.grid.height")) grid.height = *h;
    if (const Field* g = fields->find("origin"))
        if (const auto o = reader.vector3(*g, "cloth.grid.origin", true)) grid.origin = *o;
    if (const Field* g = fields->find("plane")) {
        const auto plane = reader.text(*g, "cloth.grid.plane");
        if (plane == "xy")
            grid.plane = GridSpec::Plane::XY;
        else if (plane == "xz")
            grid.plane = GridSpec::Plane::XZ;
        else if (plane)
            reader.error(g->where(),
                         "cloth.grid.plane: expected xy or xz, got " + describe(g->value));
    }
}

void readMass(SceneReader& reader, const Fields& fields, ClothSpec& cloth,
              std::int64_t vertexCount) {
    const Field* given = nullptr;
    for (const Field& f : fields.list) {
        if (f.key != "mass" && f.key != "vertex_mass" && f.key != "density") continue;
        if (given) {
            reader.error(f.keyWhere(),
                         "cloth gives both `" + given->key + "` and `" + f.key +
                             "`; give at most one of mass (total kg), vertex_mass (kg per "
                             "vertex) and density (kg/m²)");
            continue;
        }
        given = &f;
        if (f.key == "mass") {
            if (const auto m = reader.positive(f, "cloth.mass"))
                cloth.mass = {MassSpec::Mode::Total, *m, {}};
        } else if (f.key == "density") {
            if (const auto d = reader.positive(f, "cloth.density"))
                cloth.mass = {MassSpec::Mode::Density, *d, {}};
        } else if (!f.value.IsSequence()) {
            if (const auto m = reader.positive(f, "cloth.vertex_mass"))
                cloth.mass = {MassSpec::Mode::PerVertex, *m, {}};
        } else {
            MassSpec spec{MassSpec::Mode::PerVertex, cloth.mass.value, {}};
            bool ok = true;
            for (std::size_t k = 0; k < f.value.size(); ++k) {
                const auto m = reader.positive(Field{f.key, f.keyNode, f.value[k]},
                                               "cloth.vertex_mass[" + std::to_string(k) + "]");
                if (m)
                    spec.perVertex.push_back(*m);
                else
                    ok = false;
            }
            if (spec.perVertex.empty() && ok) {
                reader.error(f.where(),
                             "cloth.vertex_mass: the list is empty; give one mass per vertex");
                ok = false;
            }
            if (ok && vertexCount > 0 &&
                static_cast<std::int64_t>(spec.perVertex.size()) != vertexCount) {
                reader.error(f.where(), "cloth.vertex_mass lists " +
                                            std::to_string(spec.perVertex.size()) +
                                            " masses; the grid has " + std::to_string(vertexCount) +
                                            " vertices");
                ok = false;
            }
            if (ok) cloth.mass = std::move(spec);
        }
    }
}

void readSpringClass(SceneReader& reader, const Field* f, const std::string& name,
                     SpringClassSpec& spec, bool enabledWhenAbsent) {
    if (!f) {
        spec.enabled = enabledWhenAbsent;
        return;
    }
    const std::string what = "cloth.springs." + name;
    if (isPlainScalar(f->value)) {
        if (const auto on = readBoolean(f->value.Scalar())) {
            spec.enabled = *on;
            return;
        }
    }
    if (!f->value.IsMap()) {
        reader.error(f->where(), what +
                                     ": expected {stiffness: N/m, damping: N s/m} or false, got " +
                                     describe(f->value));
        return;
    }
    const auto fields = reader.readMap(f->value, f->where(), what);
    if (!fields) return;
    reader.checkKeys(*fields, kSpringClassKeys, what);
    spec.enabled = true;
    if (const Field* k = fields->find("stiffness"))
        if (const auto v = reader.nonNegative(*k, what + ".stiffness")) spec.stiffness = *v;
    if (const Field* c = fields->find("damping"))
        if (const auto v = reader.nonNegative(*c, what + ".damping")) spec.damping = *v;
}

void readSpringList(SceneReader& reader, const Field& f, ClothSpec& cloth,
                    std::int64_t vertexCount) {
    if (f.value.IsNull()) return;
    if (!f.value.IsSequence()) {
        reader.error(f.where(),
                     "cloth.springs.list: expected a list of [i, j, stiffness, rest_length] "
                     "(and optionally damping), got " +
                         describe(f.value));
        return;
    }
    for (std::size_t s = 0; s < f.value.size(); ++s) {
        const YAML::Node item = f.value[s];
        const std::string what = "cloth.springs.list[" + std::to_string(s) + "]";
        if (!item.IsSequence() || item.size() < 4 || item.size() > 5) {
            reader.error(whereOf(item),
                         what +
                             ": expected [i, j, stiffness, rest_length] or [i, j, "
                             "stiffness, rest_length, damping], got " +
                             (item.IsSequence() ? "a list of " + std::to_string(item.size())
                                                : describe(item)));
            continue;
        }
        AuthoredSpring spring;
        bool ok = true;
        Index ends[2] = {0, 0};
        for (std::size_t e = 0; e < 2; ++e) {
            const YAML::Node node = item[e];
            const std::string endWhat = what + (e == 0 ? ".i" : ".j");
            const auto index = reader.integer(node, whereOf(node), endWhat);
            if (!index) {
                ok = false;
            } else if (*index < 0 || (vertexCount > 0 && *index >= vertexCount)) {
                reader.error(whereOf(node),
                             endWhat + " is " + std::to_string(*index) +
                                 "; expected a vertex index" +
                                 (vertexCount > 0
                                      ? " in [0, " + std::to_string(vertexCount - 1) + "]"
                                      : " >= 0"));
                ok = false;
            } else {
                ends[e] = static_cast<Index>(*index);
            }
        }
        if (ok && ends[0] == ends[1]) {
            reader.error(whereOf(item),
                         what + " joins vertex " + std::to_string(ends[0]) + " to itself");
            ok = false;
        }
        const Field stiffness{f.key, f.keyNode, item[2]};
        const Field rest{f.key, f.keyNode, item[3]};
        const auto k = reader.nonNegative(stiffness, what + ".stiffness");
        const auto length = reader.positive(rest, what + ".rest_length");
        std::optional<double> damping = 0.0;
        if (item.size() == 5)
            damping = reader.nonNegative(Field{f.key, f.keyNode, item[4]}, what + ".damping");
        if (!ok || !k || !length || !damping) continue;
        spring.i = ends[0];
        spring.j = ends[1];
        spring.stiffness = *k;
        spring.restLength = *length;
        spring.damping = *damping;
        cloth.springList.push_back(spring);
    }
}

void readSprings(SceneReader& reader, const Field& f, ClothSpec& cloth, std::int64_t vertexCount) {
    if (f.value.IsNull()) return;
    const auto fields = reader.readMap(f.value, f.where(), "cloth.springs");
    if (!fields) return;
    reader.checkKeys(*fields, kSpringsKeys, "cloth.springs");
    // With an authored list, the cloth has exactly the springs written down: a generated
    // class joins them only when named.
    const Field* list = fields->find("list");
    readSpringClass(reader, fields->find("structural"), "structural", cloth.structural, !list);
    readSpringClass(reader, fields->find("shear"), "shear", cloth.shear, !list);
    readSpringClass(reader, fields->find("bend"), "bend", cloth.bend, !list);
    if (list) readSpringList(reader, *list, cloth, vertexCount);
}

}  // namespace

void readCloth(SceneReader& reader, const Field& f, ClothSpec& cloth,
               std::map<std::string, Where>& places) {
    const auto fields = reader.readMap(f.value, f.where(), "cloth");
    if (!fields) return;
    reader.checkKeys(*fields, kClothKeys, "cloth");

    const Field* grid = fields->find("grid");
    const Field* mesh = fields->find("mesh");
    places["cloth"] = f.keyWhere();
    for (const char* key : {"grid", "mesh", "springs", "texture", "mass", "vertex_mass", "density"})
        if (const Field* part = fields->find(key))
            places[std::string("cloth.") + key] = part->where();
    std::int64_t vertexCount = 0;  // known for a grid only
    if (grid && mesh) {
        const Field* second = fields->position(grid) > fields->position(mesh) ? grid : mesh;
        reader.error(second->keyWhere(), "cloth has both `grid` and `mesh`; give exactly one");
    } else if (!grid && !mesh) {
        reader.error(f.keyWhere(), "cloth needs either `grid: {rows, cols, ...}` or `mesh: FILE`");
    }
    if (grid) {
        GridSpec spec;
        const std::size_t before = reader.errorCount();
        readGrid(reader, *grid, spec);
        cloth.grid = spec;
        if (reader.errorCount() == before && !mesh)
            vertexCount = static_cast<std::int64_t>(spec.rows) * spec.cols;
    }
    if (mesh) {
        const auto path = reader.text(*mesh, "cloth.mesh");
        if (path && path->empty())
            reader.error(mesh->where(), "cloth.mesh: the file name is empty");
        else if (path)
            cloth.mesh = *path;
    }
    readMass(reader, *fields, cloth, vertexCount);
    if (const Field* springs = fields->find("springs"))
        readSprings(reader, *springs, cloth, vertexCount);
    if (const Field* texture = fields->find("texture"))
        if (const auto path = reader.text(*texture, "cloth.texture")) cloth.texture = *path;
}

}  // namespace weft::detail

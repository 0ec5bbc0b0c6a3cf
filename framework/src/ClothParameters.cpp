#include <weft/ClothParameters.h>

#include <algorithm>
#include <functional>
#include <limits>

namespace weft {

namespace {

// A field: its spec, and how it reads and writes a ClothSpec. `write` receives a value that
// checkValue already accepted.
struct ClothField {
    ParamSpec spec;
    std::function<ParamValue(const ClothSpec&)> read;
    std::function<void(ClothSpec&, const ParamValue&)> write;
};

ParamSpec makeSpec(std::string name, ParamType type, ParamValue def, std::string group,
                   std::string unit, std::string help) {
    ParamSpec spec;
    spec.name = std::move(name);
    spec.type = type;
    spec.defaultValue = std::move(def);
    spec.group = std::move(group);
    spec.unit = std::move(unit);
    spec.help = std::move(help);
    return spec;
}

ParamSpec withRange(ParamSpec spec, std::optional<double> min, std::optional<double> max = {}) {
    spec.min = min;
    spec.max = max;
    return spec;
}

ParamSpec withChoices(ParamSpec spec, std::vector<std::string> choices) {
    spec.choices = std::move(choices);
    return spec;
}

ParamSpec withFilter(ParamSpec spec, std::string filter) {
    spec.fileFilter = std::move(filter);
    return spec;
}

// The grid the fields of `grid.*` edit; a cloth from a mesh has none until its source is grid.
GridSpec& grid(ClothSpec& cloth) {
    if (!cloth.grid) cloth.grid.emplace();
    return *cloth.grid;
}
GridSpec gridOf(const ClothSpec& cloth) { return cloth.grid.value_or(GridSpec{}); }

[[noreturn]] void refuse(const std::string& field, const std::string& detail) {
    throw ParameterError(kClothName, field, detail);
}

void requirePositive(const std::string& field, double value) {
    if (!(value > 0)) refuse(field, "must be > 0, got " + formatValue(value));
}

ClothField gridSize(const char* name, int GridSpec::*member, const char* help) {
    return {withRange(makeSpec(std::string("grid.") + name, ParamType::Int,
                               std::int64_t{32}, "Grid", "", help),
                      2, std::numeric_limits<Index>::max()),
            [member](const ClothSpec& c) { return ParamValue(std::int64_t{gridOf(c).*member}); },
            [member](ClothSpec& c, const ParamValue& v) {
                grid(c).*member = static_cast<int>(std::get<std::int64_t>(v));
            }};
}

ClothField gridLength(const char* name, double GridSpec::*member, const char* help) {
    const std::string field = std::string("grid.") + name;
    return {makeSpec(field, ParamType::Real, 2.0, "Grid", "m", help),
            [member](const ClothSpec& c) { return ParamValue(gridOf(c).*member); },
            [member, field](ClothSpec& c, const ParamValue& v) {
                requirePositive(field, std::get<double>(v));
                grid(c).*member = std::get<double>(v);
            }};
}

// `structural.enabled`, `.stiffness`, `.damping`, and the same for shear and bend.
void addSpringClass(std::vector<ClothField>& fields, const std::string& key,
                    SpringClassSpec ClothSpec::*member, const SpringClassSpec& defaults,
                    const std::string& what) {
    const std::string group = "Springs: " + key;
    fields.push_back({makeSpec(key + ".enabled", ParamType::Bool, true, group, "",
                               "Generate the " + what + " springs."),
                      [member](const ClothSpec& c) { return ParamValue((c.*member).enabled); },
                      [member](ClothSpec& c, const ParamValue& v) {
                          (c.*member).enabled = std::get<bool>(v);
                      }});
    fields.push_back({withRange(makeSpec(key + ".stiffness", ParamType::Real, defaults.stiffness,
                                         group, "N/m", "Stiffness of each " + what + " spring."),
                                0.0),
                      [member](const ClothSpec& c) { return ParamValue((c.*member).stiffness); },
                      [member](ClothSpec& c, const ParamValue& v) {
                          (c.*member).stiffness = std::get<double>(v);
                      }});
    fields.push_back({withRange(makeSpec(key + ".damping", ParamType::Real, defaults.damping,
                                         group, "N s/m",
                                         "Damping of each " + what + " spring, along it."),
                                0.0),
                      [member](const ClothSpec& c) { return ParamValue((c.*member).damping); },
                      [member](ClothSpec& c, const ParamValue& v) {
                          (c.*member).damping = std::get<double>(v);
                      }});
}

const char* massModeName(MassSpec::Mode mode) {
    switch (mode) {
    case MassSpec::Mode::Total: return "total";
    case MassSpec::Mode::PerVertex: return "per_vertex";
    case MassSpec::Mode::Density: return "density";
    }
    return "total";
}

std::vector<ClothField> makeFields() {
    const ClothSpec defaults;
    std::vector<ClothField> fields;
    fields.push_back(
        {withChoices(makeSpec("source", ParamType::Enum, std::string("grid"), "Source", "",
                              "Where the vertices come from: a generated grid, or the mesh "
                              "file below."),
                     {"grid", "mesh"}),
         [](const ClothSpec& c) { return ParamValue(std::string(c.grid ? "grid" : "mesh")); },
         [](ClothSpec& c, const ParamValue& v) {
             if (std::get<std::string>(v) == "grid") {
                 if (!c.grid) c.grid.emplace();
                 c.mesh.clear();
             } else if (!c.grid) {
                 return;  // a mesh already
             } else if (c.mesh.empty()) {
                 refuse("source", "choose the mesh file (cloth.mesh); the source follows it");
             } else {
                 c.grid.reset();
             }
         }});
    fields.push_back(
        {withFilter(makeSpec("mesh", ParamType::File, std::string(), "Source", "",
                             "A mesh file (OBJ, PLY, STL, glTF, ...), relative to the scene "
                             "file. Setting one makes the cloth this mesh; clearing it gives "
                             "the default grid."),
                    "Meshes (*.obj *.ply *.stl *.gltf *.glb *.fbx *.dae *.off)"),
         [](const ClothSpec& c) { return ParamValue(c.grid ? std::string() : c.mesh); },
         [](ClothSpec& c, const ParamValue& v) {
             c.mesh = std::get<std::string>(v);
             if (c.mesh.empty()) {
                 if (!c.grid) c.grid.emplace();
             } else {
                 c.grid.reset();
             }
         }});
    fields.push_back(gridSize("rows", &GridSpec::rows, "Vertices along the height."));
    fields.push_back(gridSize("cols", &GridSpec::cols, "Vertices along the width."));
    fields.push_back(gridLength("width", &GridSpec::width, "Size along +x."));
    fields.push_back(gridLength("height", &GridSpec::height,
                                "Size along -y (plane xy) or +z (plane xz)."));
    fields.push_back({makeSpec("grid.origin", ParamType::Vec3, Vec3d(-1, 0, 0), "Grid", "m",
                               "Position of vertex 0, the top-left corner."),
                      [](const ClothSpec& c) { return ParamValue(gridOf(c).origin); },
                      [](ClothSpec& c, const ParamValue& v) {
                          grid(c).origin = std::get<Vec3d>(v);
                      }});
    fields.push_back(
        {withChoices(makeSpec("grid.plane", ParamType::Enum, std::string("xy"), "Grid", "",
                              "xy: a hanging curtain; xz: a sheet lying flat."),
                     {"xy", "xz"}),
         [](const ClothSpec& c) {
             return ParamValue(std::string(gridOf(c).plane == GridSpec::Plane::XY ? "xy" : "xz"));
         },
         [](ClothSpec& c, const ParamValue& v) {
             grid(c).plane =
                 std::get<std::string>(v) == "xy" ? GridSpec::Plane::XY : GridSpec::Plane::XZ;
         }});
    fields.push_back(
        {withChoices(makeSpec("mass_mode", ParamType::Enum, std::string("total"), "Mass", "",
                              "total: the cloth's mass, spread by area; per_vertex: each "
                              "vertex's mass; density: mass per square metre."),
                     {"total", "per_vertex", "density"}),
         [](const ClothSpec& c) { return ParamValue(std::string(massModeName(c.mass.mode))); },
         [](ClothSpec& c, const ParamValue& v) {
             const std::string& mode = std::get<std::string>(v);
             const MassSpec::Mode wanted = mode == "total"        ? MassSpec::Mode::Total
                                           : mode == "per_vertex" ? MassSpec::Mode::PerVertex
                                                                  : MassSpec::Mode::Density;
             if (wanted != c.mass.mode) c.mass.perVertex.clear();
             c.mass.mode = wanted;
         }});
    fields.push_back(
        {makeSpec("mass", ParamType::Real, 1.0, "Mass", "kg or kg/m²",
                  "The total mass, each vertex's mass, or the area density, as mass_mode "
                  "says. With a list of masses per vertex, the list's mean (setting it gives "
                  "every vertex that mass)."),
         [](const ClothSpec& c) {
             if (c.mass.perVertex.empty()) return ParamValue(c.mass.value);
             double sum = 0;
             for (double m : c.mass.perVertex) sum += m;
             return ParamValue(sum / static_cast<double>(c.mass.perVertex.size()));
         },
         [](ClothSpec& c, const ParamValue& v) {
             requirePositive("mass", std::get<double>(v));
             c.mass.value = std::get<double>(v);
             c.mass.perVertex.clear();
         }});
    addSpringClass(fields, "structural", &ClothSpec::structural, defaults.structural,
                   "structural (along the rows and columns, or the mesh's edges)");
    addSpringClass(fields, "shear", &ClothSpec::shear, defaults.shear,
                   "shear (across each cell's diagonals)");
    addSpringClass(fields, "bend", &ClothSpec::bend, defaults.bend,
                   "bend (skipping one vertex)");
    fields.push_back(
        {withFilter(makeSpec("texture", ParamType::File, std::string(), "Look", "",
                             "An image drawn on the cloth in the editor, relative to the "
                             "scene file; empty for none."),
                    "Images (*.png *.jpg *.jpeg *.bmp)"),
         [](const ClothSpec& c) { return ParamValue(c.texture); },
         [](ClothSpec& c, const ParamValue& v) { c.texture = std::get<std::string>(v); }});
    return fields;
}

const std::vector<ClothField>& fields() {
    static const std::vector<ClothField> all = makeFields();
    return all;
}

const ClothField& requireField(const std::string& name) {
    for (const ClothField& f : fields())
        if (f.spec.name == name) return f;
    std::string known;
    for (const ClothField& f : fields()) known += (known.empty() ? "" : ", ") + f.spec.name;
    throw ParameterError(kClothName, name, "the cloth has no field '" + name + "' (it has " +
                                               known + ")");
}

}  // namespace

const std::vector<ParamSpec>& clothFieldSpecs() {
    static const std::vector<ParamSpec> specs = [] {
        std::vector<ParamSpec> all;
        for (const ClothField& f : fields()) all.push_back(f.spec);
        return all;
    }();
    return specs;
}

const ParamSpec* findClothField(const std::string& name) {
    for (const ParamSpec& spec : clothFieldSpecs())
        if (spec.name == name) return &spec;
    return nullptr;
}

ParamValue clothFieldValue(const ClothSpec& cloth, const std::string& name) {
    return requireField(name).read(cloth);
}

void setClothField(ClothSpec& cloth, const std::string& name, const ParamValue& value) {
    const ClothField& field = requireField(name);
    const ParamValue checked = checkValue(field.spec, value, kClothName);
    ClothSpec changed = cloth;  // so that a refusal leaves `cloth` as it was
    field.write(changed, checked);
    cloth = std::move(changed);
}

void setClothFieldFromString(ClothSpec& cloth, const std::string& name, const std::string& text) {
    setClothField(cloth, name, parseValue(requireField(name).spec, text, kClothName));
}

}  // namespace weft

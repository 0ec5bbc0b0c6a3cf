// `weft run --export PATH` in every format, each read back here by a reader of its own: PC2
// and MDD parsed byte by byte and compared with the OBJ frames of the same run, value by
// value; glTF through assimp; USDA as text. The skirt of tests/data/skirt_groups.obj numbers
// its vertices in a scrambled order, so that a cache in any other order than the file's
// fails the comparison with the file's own `v` lines.

#include "ObjLines.h"
#include "TestSupport.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <set>

using namespace weft;
using weft::test::readObjLines;
using weft::test::runCli;

namespace {

QString scene(const char* name) {
    return QString::fromStdString(test::dataPath(std::string("scenes/") + name));
}

QByteArray readBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// 32-bit words in either byte order, read whatever the machine's.
std::uint32_t word(const QByteArray& bytes, qsizetype at, bool bigEndian) {
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) {
        const auto byte = std::uint32_t(static_cast<unsigned char>(bytes[at + k]));
        value |= byte << (bigEndian ? 8 * (3 - k) : 8 * k);
    }
    return value;
}
float real(const QByteArray& bytes, qsizetype at, bool bigEndian) {
    const std::uint32_t bits = word(bytes, at, bigEndian);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

struct PointCache {
    int points = 0;
    int frames = 0;
    float startFrame = 0, sampling = 0;  // PC2
    std::vector<float> times;            // MDD
    std::vector<std::vector<Vec3>> positions;
};

PointCache readPc2(const QByteArray& bytes) {
    PointCache cache;
    if (bytes.size() < 32 || bytes.left(12) != QByteArray("POINTCACHE2\0", 12)) return cache;
    if (word(bytes, 12, false) != 1) return cache;
    cache.points = int(word(bytes, 16, false));
    cache.startFrame = real(bytes, 20, false);
    cache.sampling = real(bytes, 24, false);
    cache.frames = int(word(bytes, 28, false));
    if (bytes.size() != 32 + qsizetype(cache.frames) * cache.points * 12) return PointCache{};
    for (int f = 0; f < cache.frames; ++f) {
        std::vector<Vec3> frame;
        for (int p = 0; p < cache.points; ++p) {
            const qsizetype at = 32 + (qsizetype(f) * cache.points + p) * 12;
            frame.emplace_back(real(bytes, at, false), real(bytes, at + 4, false),
                               real(bytes, at + 8, false));
        }
        cache.positions.push_back(frame);
    }
    return cache;
}

PointCache readMdd(const QByteArray& bytes) {
    PointCache cache;
    if (bytes.size() < 8) return cache;
    cache.frames = int(word(bytes, 0, true));
    cache.points = int(word(bytes, 4, true));
    const qsizetype data = 8 + qsizetype(cache.frames) * 4;
    if (bytes.size() != data + qsizetype(cache.frames) * cache.points * 12) return PointCache{};
    for (int f = 0; f < cache.frames; ++f) cache.times.push_back(real(bytes, 8 + 4 * f, true));
    for (int f = 0; f < cache.frames; ++f) {
        std::vector<Vec3> frame;
        for (int p = 0; p < cache.points; ++p) {
            const qsizetype at = data + (qsizetype(f) * cache.points + p) * 12;
            frame.emplace_back(real(bytes, at, true), real(bytes, at + 4, true),
                               real(bytes, at + 8, true));
        }
        cache.positions.push_back(frame);
    }
    return cache;
}

// The `v` lines of every frame_*.obj of a folder, in frame order.
std::vector<std::vector<Vec3>> objFrames(const QString& folder) {
    std::vector<std::vector<Vec3>> frames;
    for (const QString& name : QDir(folder).entryList({"frame_*.obj"}, QDir::Files, QDir::Name))
        frames.push_back(readObjLines((folder + "/" + name).toStdString()).v);
    return frames;
}

// `weft run SCENE --steps 200 --every 20 --export PATH EXTRA...`: frame 0 and 10 more.
test::CliResult exportRun(const QString& sceneFile, const QString& path,
                          const QStringList& extra = {}) {
    return runCli(QStringList{"run", sceneFile, "--steps", "200", "--every", "20", "--export", path,
                              "--quiet"} +
                  extra);
}

// The tuples "(a, b, c)" of a USDA array text, as numbers.
std::vector<Vec3> usdTuples(const QString& text) {
    std::vector<Vec3> tuples;
    static const QRegularExpression tuple("\\(([-0-9.eE+]+), ([-0-9.eE+]+), ([-0-9.eE+]+)\\)");
    for (auto it = tuple.globalMatch(text); it.hasNext();) {
        const auto m = it.next();
        tuples.emplace_back(m.captured(1).toFloat(), m.captured(2).toFloat(),
                            m.captured(3).toFloat());
    }
    return tuples;
}

// The body of a prim `def Mesh "NAME"` up to its closing brace at four spaces.
QString usdPrim(const QString& stage, const QString& name) {
    const qsizetype start = stage.indexOf("def Mesh \"" + name + "\"");
    if (start < 0) return {};
    const qsizetype end = stage.indexOf("\n    }\n", start);
    return stage.mid(start, end - start);
}

const std::string kSkirt = test::dataPath("skirt_groups.obj");

}  // namespace

class TestExport : public QObject {
    Q_OBJECT
private slots:
    void pointCachesHoldTheObjFramesValueByValue() {
        QTemporaryDir dir;
        const auto obj = exportRun(scene("export_skirt.yaml"), dir.filePath("frames"));
        QCOMPARE(obj.exitCode, 0);
        const auto pc2 = exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.pc2"));
        QCOMPARE(pc2.exitCode, 0);
        const auto mdd = exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.mdd"),
                                   {"--frame-rate", "24"});
        QCOMPARE(mdd.exitCode, 0);
        QVERIFY2(pc2.out.contains("11 frames in"), qPrintable(pc2.out));

        const auto frames = objFrames(dir.filePath("frames"));
        QCOMPARE(frames.size(), std::size_t(11));
        const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));
        QCOMPARE(cache.points, 9);
        QCOMPARE(cache.frames, 11);
        QCOMPARE(cache.startFrame, 0.0f);
        QCOMPARE(cache.sampling, 1.0f);
        const PointCache big = readMdd(readBytes(dir.filePath("skirt.mdd")));
        QCOMPARE(big.points, 9);
        QCOMPARE(big.frames, 11);
        for (int f = 0; f < 11; ++f) QCOMPARE(big.times[std::size_t(f)], float(f / 24.0));
        // The OBJ frames print nine digits: every float comes back exactly.
        for (std::size_t f = 0; f < frames.size(); ++f) {
            QCOMPARE(frames[f].size(), std::size_t(9));
            for (std::size_t p = 0; p < 9; ++p) {
                QCOMPARE(cache.positions[f][p], frames[f][p]);
                QCOMPARE(big.positions[f][p], frames[f][p]);
            }
        }
    }

    // The round trip OBJ -> Weft -> PC2: the cache's point k is the original file's vertex k,
    // so that a Mesh Cache modifier on the original mesh plays the simulation.
    void pc2AppliesToTheOriginalVertexOrder() {
        QTemporaryDir dir;
        QCOMPARE(exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.pc2")).exitCode, 0);
        const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));
        const std::vector<Vec3> original = readObjLines(kSkirt).v;
        QCOMPARE(cache.positions.front(), original);
        // The scene pins the file's vertices 3 and 0 (the top corners): they stay, every other
        // vertex falls.
        const std::vector<Vec3>& last = cache.positions.back();
        for (std::size_t p = 0; p < original.size(); ++p) {
            if (p == 3 || p == 0)
                QCOMPARE(last[p], original[p]);
            else
                QVERIFY2(last[p].y() < original[p].y() - 1e-3f, qPrintable(QString::number(p)));
        }
    }

    void pinsByGroupAndColourMoveExactlyThoseVertices() {
        const std::vector<Vec3> original = readObjLines(kSkirt).v;
        const Vec3 offset(0, 0.5f, 0);
        struct Case {
            QStringList set;
            std::set<std::size_t> held;
        };
        // The file's comment: waist = rows 0 and 1, the red vertices = row 0.
        const std::vector<Case> cases{
            {{}, {3, 5, 0, 6, 2, 7}},
            {{"--set", "waist_pins.group=", "--set", "waist_pins.color=1,0,0"}, {3, 5, 0}},
            {{"--set", "waist_pins.group=", "--set", "waist_pins.vertices=1,4"}, {1, 4}}};
        for (const Case& c : cases) {
            QTemporaryDir dir;
            const auto r =
                exportRun(scene("export_skirt_groups.yaml"), dir.filePath("skirt.pc2"), c.set);
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));
            QCOMPARE(cache.frames, 11);
            const std::vector<Vec3>& last = cache.positions.back();
            for (std::size_t p = 0; p < original.size(); ++p) {
                const float error = (last[p] - (original[p] + offset)).norm();
                if (c.held.count(p))
                    QVERIFY2(error < 1e-6f,
                             qPrintable(QString("vertex %1 of %2").arg(p).arg(c.set.join(' '))));
                else
                    QVERIFY2(error > 1e-3f,
                             qPrintable(QString("vertex %1 of %2").arg(p).arg(c.set.join(' '))));
            }
        }
    }

    void gltfReadsBackThroughAssimp_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("binary") << "skirt.glb";
        QTest::newRow("text") << "skirt.gltf";
    }
    void gltfReadsBackThroughAssimp() {
        QFETCH(QString, file);
        QTemporaryDir dir;
        QCOMPARE(exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.pc2")).exitCode, 0);
        const auto r =
            exportRun(scene("export_skirt.yaml"), dir.filePath(file), {"--with-colliders"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));

        Assimp::Importer importer;
        const aiScene* read = importer.ReadFile(dir.filePath(file).toStdString(), 0);
        QVERIFY2(read, importer.GetErrorString());
        // The cloth, the ball (moved by a track) and the floor (still).
        QCOMPARE(read->mNumMeshes, 3u);
        const aiMesh* cloth = nullptr;
        const aiMesh* ball = nullptr;
        const aiMesh* floor = nullptr;
        for (unsigned m = 0; m < read->mNumMeshes; ++m) {
            const std::string name = read->mMeshes[m]->mName.C_Str();
            if (name == "cloth") cloth = read->mMeshes[m];
            if (name == "ball") ball = read->mMeshes[m];
            if (name == "floor") floor = read->mMeshes[m];
        }
        QVERIFY(cloth && ball && floor);
        QCOMPARE(cloth->mNumVertices, 9u);
        QCOMPARE(cloth->mNumFaces, 8u);
        // Frame 0 is the mesh itself, frames 1 to 10 its morph targets.
        QCOMPARE(cloth->mNumAnimMeshes, 10u);
        QCOMPARE(ball->mNumAnimMeshes, 10u);
        QCOMPARE(floor->mNumAnimMeshes, 0u);
        QVERIFY(read->mNumAnimations >= 1);
        for (unsigned k = 0; k < 9; ++k) {
            const aiVector3D& base = cloth->mVertices[k];
            QCOMPARE(Vec3(base.x, base.y, base.z), cache.positions.front()[k]);
            const aiVector3D& last = cloth->mAnimMeshes[9]->mVertices[k];
            QVERIFY((Vec3(last.x, last.y, last.z) - cache.positions.back()[k]).norm() < 1e-5f);
        }
        // The file's texture coordinates, v turned over by the writer and back by assimp.
        QVERIFY(cloth->HasTextureCoords(0));
        const std::vector<Vec2> uvs = readObjLines(kSkirt).vt;
        for (unsigned k = 0; k < 9; ++k) {
            const aiVector3D& t = cloth->mTextureCoords[0][k];
            QVERIFY((Vec2(t.x, t.y) - uvs[k]).norm() < 1e-6f);
        }
    }

    // The scene's texture rides along inside the glTF, byte for byte, as the cloth's colour.
    void gltfEmbedsTheScenesTexture() {
        QTemporaryDir dir;
        const QString file = dir.filePath("skirt.glb");
        const auto r = exportRun(scene("export_skirt_textured.yaml"), file);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        Assimp::Importer importer;
        const aiScene* read = importer.ReadFile(file.toStdString(), 0);
        QVERIFY2(read, importer.GetErrorString());
        QCOMPARE(read->mNumTextures, 1u);
        const aiTexture* texture = read->mTextures[0];
        const QByteArray png = readBytes(QString::fromStdString(test::dataPath("checker_2x2.png")));
        QCOMPARE(texture->mHeight, 0u);  // compressed: mWidth is its size in bytes
        QCOMPARE(qsizetype(texture->mWidth), png.size());
        QCOMPARE(QByteArray(reinterpret_cast<const char*>(texture->pcData), png.size()), png);
        const aiMaterial* material = read->mMaterials[read->mMeshes[0]->mMaterialIndex];
        aiString path;
        QVERIFY(material->GetTexture(aiTextureType_DIFFUSE, 0, &path) == aiReturn_SUCCESS ||
                material->GetTexture(aiTextureType_BASE_COLOR, 0, &path) == aiReturn_SUCCESS);
        QCOMPARE(QString(path.C_Str()), QString("*0"));
    }

    void usdaHoldsPointsOverTimeNormalsAndUvs() {
        QTemporaryDir dir;
        QCOMPARE(exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.pc2")).exitCode, 0);
        const auto r = exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.usda"),
                                 {"--frame-rate", "24", "--with-colliders"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));
        const QString stage = QString::fromUtf8(readBytes(dir.filePath("skirt.usda")));
        QVERIFY(stage.startsWith("#usda 1.0\n"));
        QVERIFY(stage.contains("timeCodesPerSecond = 24\n"));
        QVERIFY(stage.contains("startTimeCode = 0\n"));
        QVERIFY(stage.contains("endTimeCode = 10\n"));
        QVERIFY(stage.contains("defaultPrim = \"Weft\""));

        const QString cloth = usdPrim(stage, "cloth");
        QVERIFY(!cloth.isEmpty());
        QVERIFY(cloth.contains("int[] faceVertexCounts = [3, 3, 3, 3, 3, 3, 3, 3]"));
        // The first face of the file is `f 7 2 9`.
        QVERIFY(cloth.contains("int[] faceVertexIndices = [6, 1, 8, "));
        const qsizetype samples = cloth.indexOf("point3f[] points.timeSamples = {");
        QVERIFY(samples >= 0);
        for (int f = 0; f <= 10; ++f) {
            const qsizetype at = cloth.indexOf(QString("\n            %1: [").arg(f), samples);
            QVERIFY2(at > samples, qPrintable(QString::number(f)));
            const qsizetype end = cloth.indexOf("]", at);
            const std::vector<Vec3> points = usdTuples(cloth.mid(at, end - at));
            QCOMPARE(points.size(), std::size_t(9));
            for (std::size_t p = 0; p < 9; ++p)
                QCOMPARE(points[p], cache.positions[std::size_t(f)][p]);
        }
        QVERIFY(cloth.contains("normal3f[] normals.timeSamples = {"));
        QVERIFY(cloth.contains("interpolation = \"vertex\""));
        QVERIFY(cloth.contains("texCoord2f[] primvars:st = [(1, 1), (0, 0), (0.5, 0.5), "));
        // The ball moves, the floor does not.
        QVERIFY(usdPrim(stage, "ball").contains("point3f[] points.timeSamples = {"));
        const QString floor = usdPrim(stage, "floor");
        QVERIFY(floor.contains("point3f[] points = ["));
        QVERIFY(!floor.contains("timeSamples"));
    }

    void badExportsChangeNothing_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("expected");
        QTest::newRow("unknown extension")
            << "skirt.abc" << QStringList{} << "unknown format '.abc'";
        QTest::newRow("missing folder")
            << "missing/skirt.pc2" << QStringList{} << "missing' does not exist";
        QTest::newRow("a file as folder")
            << "existing.pc2/skirt.usda" << QStringList{} << "does not exist";
        QTest::newRow("unknown group")
            << "existing.pc2" << QStringList{"--set", "pins.vertices=", "--set", "pins.group=belt"}
            << "pins.group: the cloth has no group 'belt' (its mesh file's groups: hem, waist)";
        QTest::newRow("frame rate zero")
            << "existing.pc2" << QStringList{"--frame-rate", "0"} << "--frame-rate";
    }
    void badExportsChangeNothing() {
        QFETCH(QString, path);
        QFETCH(QStringList, extra);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QByteArray old("an older export, kept whole");
        {
            QFile existing(dir.filePath("existing.pc2"));
            QVERIFY(existing.open(QIODevice::WriteOnly));
            existing.write(old);
        }
        const auto r = exportRun(scene("export_skirt.yaml"), dir.filePath(path), extra);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        QCOMPARE(readBytes(dir.filePath("existing.pc2")), old);
        QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
                 QStringList{"existing.pc2"});
    }

    void exportOptionsNeedAnExport() {
        const auto r = runCli({"run", scene("export_skirt.yaml"), "--with-colliders"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--with-colliders goes with --export"), qPrintable(r.err));
    }

    // Blender's own readers: the PC2 through a Mesh Cache modifier on the original OBJ, the
    // glTF through its importer. Only where Blender is installed.
    void blenderPlaysTheExports() {
        const QString blender = QStandardPaths::findExecutable("blender");
        if (blender.isEmpty()) QSKIP("blender is not installed: the Blender round trip is skipped");
        QTemporaryDir dir;
        QCOMPARE(exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.pc2")).exitCode, 0);
        QCOMPARE(exportRun(scene("export_skirt.yaml"), dir.filePath("skirt.glb")).exitCode, 0);
        const PointCache cache = readPc2(readBytes(dir.filePath("skirt.pc2")));
        // Blender prints the last frame's positions of both, one vertex per line, in the
        // original vertex order (the OBJ importer keeps it when asked to).
        const QString script = dir.filePath("check.py");
        {
            QFile file(script);
            QVERIFY(file.open(QIODevice::WriteOnly));
            // Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (beside it in
            // Debian 12) no longer has: the alias is restored for it.
            file.write(R"(import bpy, sys
import numpy
if not hasattr(numpy, "bool"):
    numpy.bool = bool
obj_path, pc2_path, glb_path, frame = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
if hasattr(bpy.ops.wm, "obj_import"):
    bpy.ops.wm.obj_import(filepath=obj_path, forward_axis="Y", up_axis="Z")
else:
    bpy.ops.import_scene.obj(filepath=obj_path, split_mode="OFF", axis_forward="Y", axis_up="Z")
mesh = bpy.context.selected_objects[0]
cache = mesh.modifiers.new("cache", "MESH_CACHE")
cache.cache_format = "PC2"
cache.filepath = pc2_path
cache.frame_start = 1
scene = bpy.context.scene
scene.frame_set(int(frame) + 1)
evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
for v in evaluated.data.vertices:
    print("PC2 %.6f %.6f %.6f" % tuple(v.co))
bpy.ops.import_scene.gltf(filepath=glb_path)
cloth = [o for o in bpy.context.selected_objects if o.type == "MESH"][0]
keys = cloth.data.shape_keys.key_blocks
print("KEYS %d" % len(keys))
for v in keys[-1].data:
    print("GLB %.6f %.6f %.6f" % tuple(v.co))
)");
        }
        QProcess process;
        process.start(blender, {"--background", "--factory-startup", "--python", script, "--",
                                QString::fromStdString(kSkirt), dir.filePath("skirt.pc2"),
                                dir.filePath("skirt.glb"), "10"});
        QVERIFY(process.waitForFinished(300000));
        const QString out = QString::fromUtf8(process.readAllStandardOutput());
        std::vector<Vec3> played, imported;
        for (const QString& line : out.split('\n')) {
            const QStringList n = line.split(' ');
            if (n.size() != 4 || (n[0] != "PC2" && n[0] != "GLB")) continue;
            // The OBJ and its cache keep the file's axes (Blender's identity: forward Y, up
            // Z); the glTF importer turns glTF's Y up into Z up: (x, y, z) arrives as
            // (x, -z, y).
            if (n[0] == "PC2")
                played.emplace_back(n[1].toFloat(), n[2].toFloat(), n[3].toFloat());
            else
                imported.emplace_back(n[1].toFloat(), n[3].toFloat(), -n[2].toFloat());
        }
        QVERIFY2(out.contains("KEYS 11"), qPrintable(out));  // the basis and 10 frames
        QCOMPARE(played.size(), std::size_t(9));
        QCOMPARE(imported.size(), std::size_t(9));
        for (std::size_t p = 0; p < 9; ++p) {
            QVERIFY2((played[p] - cache.positions.back()[p]).norm() < 1e-4f,
                     qPrintable(QString("vertex %1: Blender %2 %3 %4, cache %5 %6 %7")
                                    .arg(p)
                                    .arg(played[p].x())
                                    .arg(played[p].y())
                                    .arg(played[p].z())
                                    .arg(cache.positions.back()[p].x())
                                    .arg(cache.positions.back()[p].y())
                                    .arg(cache.positions.back()[p].z())));
            QVERIFY((imported[p] - cache.positions.back()[p]).norm() < 1e-4f);
        }
    }
};

QTEST_GUILESS_MAIN(TestExport)
#include "test_export.moc"

// Reloading a plugin file that a rebuild replaced (Registry::reloadFile) and carrying a
// component over to the new build (recreateComponent). The plugin is fake_reloadable, built
// as versions 1, 2 and 3 (tests/fakeplugins/fake_reloadable.cpp says how they differ).

#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/RecreateComponent.h>
#include <weft/Registry.h>
#include <weft/StepContext.h>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <fstream>

using namespace weft;

namespace {

std::filesystem::path fakePlugin(const std::string& name) {
    return std::filesystem::path(WEFT_TEST_PLUGIN_DIR) / ("weft_" + name + ".so");
}

std::filesystem::path reloadableBuild(int version) {
    return std::filesystem::path(WEFT_TEST_PLUGIN_DIR) / "reloadable" /
           ("weft_fake_reloadable_v" + std::to_string(version) + ".so");
}

// As a linker does: the new file is written beside the target and renamed over it, so that
// the library loaded from the old file keeps its own (now unlinked) file.
void replaceFile(const std::filesystem::path& from, const std::filesystem::path& target) {
    const std::filesystem::path part = target.string() + ".part";
    std::filesystem::copy_file(from, part, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(part, target);
}

void replaceWithText(const std::filesystem::path& target) {
    const std::filesystem::path part = target.string() + ".part";
    std::ofstream(part) << "an interrupted link left this\n";
    std::filesystem::rename(part, target);
}

const std::vector<std::string> kBuild2Types{"fake_reloadable_force", "fake_reloadable_holder"};

bool contains(const std::string& text, const std::string& fragment) {
    return text.find(fragment) != std::string::npos;
}

bool anyContains(const std::vector<std::string>& notes, const std::string& fragment) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const std::string& n) { return contains(n, fragment); });
}

// The force a component adds to a resting particle, by running its addForces.
Vec3 pushOf(Component& component) {
    Cloth cloth;
    cloth.resize(1);
    StepContext context;
    dynamic_cast<Force&>(component).addForces(context, cloth);
    return cloth.force[0];
}

const PluginFileInfo& recordOf(const Registry& registry, const std::filesystem::path& file) {
    for (const PluginFileInfo& info : registry.files())
        if (info.file == std::filesystem::weakly_canonical(file)) return info;
    throw std::runtime_error("no record for " + file.string());
}

}  // namespace

class TestReload : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init() {
        QVERIFY(dir_.isValid());
        plugin_ = std::filesystem::path(dir_.path().toStdString()) / "weft_fake_reloadable.so";
        std::filesystem::copy_file(reloadableBuild(1), plugin_,
                                   std::filesystem::copy_options::overwrite_existing);
    }

    void theNewBuildReplacesTheTypesAndTheOldComponentsKeepRunning() {
        Registry registry;
        QCOMPARE(registry.loadFile(plugin_).status, PluginStatus::Loaded);
        std::shared_ptr<Component> old = registry.create("fake_reloadable_force");
        old->params().set("gain", 3.0);
        QVERIFY(old->params().contains("legacy_scale"));

        replaceFile(reloadableBuild(2), plugin_);
        const PluginReloadResult result = registry.reloadFile(plugin_);
        QVERIFY2(result.loaded(), result.message.c_str());
        QVERIFY(result.message.empty());
        QCOMPARE(result.file, std::filesystem::weakly_canonical(plugin_));
        QCOMPARE(result.types, kBuild2Types);
        QCOMPARE(result.removedTypes, std::vector<std::string>{"fake_reloadable_marker"});
        QCOMPARE(registry.files().size(), std::size_t(1));
        QCOMPARE(recordOf(registry, plugin_).version, std::string("2.0.0"));
        QCOMPARE(recordOf(registry, plugin_).types, result.types);
        QVERIFY(!registry.find("fake_reloadable_marker"));
        QCOMPARE(registry.originOf("fake_reloadable_force"), result.file.string());

        // New instances come from build 2: it has `boost`, whose default 2 doubles the push
        // of the default gain 1: 2 N along +y.
        std::shared_ptr<Component> fresh = registry.create("fake_reloadable_force");
        QVERIFY(fresh->params().contains("boost"));
        QVERIFY(!fresh->params().contains("legacy_scale"));
        QCOMPARE(pushOf(*fresh), Vec3(0, 2, 0));
        // The old instance still runs build 1's code, from the library it holds: gain 3 gives
        // 3 N, with no boost.
        QCOMPARE(pushOf(*old), Vec3(0, 3, 0));
        old->params().set("gain", 4.0);
        QCOMPARE(pushOf(*old), Vec3(0, 4, 0));
        old.reset();  // build 1's destructor runs, then its library closes
        QCOMPARE(pushOf(*fresh), Vec3(0, 2, 0));
    }

    void reloadingAnUnchangedBuildKeepsItsOwnTypes() {
        Registry registry;
        registry.loadFile(plugin_);
        // The same types declared again by the same file are no duplicates.
        const PluginReloadResult result = registry.reloadFile(plugin_);
        QVERIFY2(result.loaded(), result.message.c_str());
        QCOMPARE(result.types,
                 (std::vector<std::string>{"fake_reloadable_force", "fake_reloadable_holder",
                                           "fake_reloadable_marker"}));
        QVERIFY(result.removedTypes.empty());
        QCOMPARE(registry.components().size(), std::size_t(3));
    }

    void aRefusedRebuildChangesNothingAndSaysWhy() {
        Registry registry;
        registry.loadFile(fakePlugin("fake_good"));
        registry.loadFile(plugin_);
        replaceFile(reloadableBuild(2), plugin_);
        QVERIFY(registry.reloadFile(plugin_).loaded());

        // Not a library at all: the loader's text, naming the plugin file (not the private copy).
        replaceWithText(plugin_);
        PluginReloadResult result = registry.reloadFile(plugin_);
        QCOMPARE(result.status, PluginStatus::LoadError);
        QVERIFY2(contains(result.message, result.file.string()), result.message.c_str());
        QVERIFY2(!contains(result.message, "weft-reload-"), result.message.c_str());
        QCOMPARE(result.types, kBuild2Types);

        // Another ABI version.
        replaceFile(fakePlugin("fake_wrong_abi"), plugin_);
        result = registry.reloadFile(plugin_);
        QCOMPARE(result.status, PluginStatus::AbiMismatch);
        QVERIFY2(contains(result.message, "ABI version 43"), result.message.c_str());

        // Build 3 also declares fake_force, which fake_good provides: refused whole, even its
        // own fake_reloadable_force stays on build 2.
        replaceFile(reloadableBuild(3), plugin_);
        result = registry.reloadFile(plugin_);
        QCOMPARE(result.status, PluginStatus::DuplicateType);
        QVERIFY2(contains(result.message, "'fake_force'"), result.message.c_str());
        QVERIFY2(contains(result.message, "weft_fake_good.so"), result.message.c_str());

        // After all three, build 2 is what the registry has and makes.
        const PluginFileInfo& record = recordOf(registry, plugin_);
        QCOMPARE(record.status, PluginStatus::Loaded);
        QVERIFY(record.message.empty());
        QCOMPARE(record.version, std::string("2.0.0"));
        QCOMPARE(registry.originOf("fake_force"),
                 std::filesystem::weakly_canonical(fakePlugin("fake_good")).string());
        std::shared_ptr<Component> made = registry.create("fake_reloadable_force");
        QVERIFY(made->params().contains("boost"));
        QCOMPARE(pushOf(*made), Vec3(0, 2, 0));
    }

    void aFileRefusedAtFirstLoadsOnceRebuilt() {
        replaceWithText(plugin_);
        Registry registry;
        QCOMPARE(registry.loadFile(plugin_).status, PluginStatus::LoadError);
        replaceFile(reloadableBuild(1), plugin_);
        const PluginReloadResult result = registry.reloadFile(plugin_);
        QVERIFY2(result.loaded(), result.message.c_str());
        QCOMPARE(registry.files().size(), std::size_t(1));
        QCOMPARE(recordOf(registry, plugin_).status, PluginStatus::Loaded);
        QVERIFY(registry.find("fake_reloadable_marker"));
    }

    void aFileNeverSeenIsLoaded() {
        Registry registry;
        const PluginReloadResult result = registry.reloadFile(plugin_);
        QVERIFY2(result.loaded(), result.message.c_str());
        QCOMPARE(result.types.size(), std::size_t(3));
        QVERIFY(registry.find("fake_reloadable_force"));
    }

    void thePrivateCopyIsRemoved() {
        // The copy goes to the temporary folder (TMPDIR): here one of the test's own.
        QTemporaryDir temporary;
        const QByteArray saved = qgetenv("TMPDIR");
        qputenv("TMPDIR", temporary.path().toLocal8Bit());
        {
            Registry registry;
            registry.loadFile(plugin_);
            replaceFile(reloadableBuild(2), plugin_);
            QVERIFY(registry.reloadFile(plugin_).loaded());
            replaceWithText(plugin_);
            QVERIFY(!registry.reloadFile(plugin_).loaded());
            // Build 2, loaded from its copy, still runs after the copy is gone.
            QVERIFY(QDir(temporary.path()).isEmpty());
            QCOMPARE(pushOf(*registry.create("fake_reloadable_force")), Vec3(0, 2, 0));
        }
        if (saved.isNull())
            qunsetenv("TMPDIR");
        else
            qputenv("TMPDIR", saved);
    }

    void aComponentCarriesItsValuesOverAndListsWhatDidNot() {
        Registry registry;
        registry.loadFile(plugin_);
        std::shared_ptr<Component> old = registry.create("fake_reloadable_force");
        old->setName("pusher");
        old->setEnabled(false);
        old->params().set("gain", 3.0);
        old->params().set("legacy_scale", 4.0);
        old->params().set("label", std::string("custom"));
        replaceFile(reloadableBuild(2), plugin_);
        QVERIFY(registry.reloadFile(plugin_).loaded());

        RecreatedComponent made = recreateComponent(registry, *old);
        Component& fresh = *made.component;
        QCOMPARE(fresh.type(), std::string("fake_reloadable_force"));
        QCOMPARE(fresh.name(), std::string("pusher"));
        QVERIFY(fresh.hasExplicitName());
        QVERIFY(!fresh.enabled());
        QCOMPARE(fresh.params().getReal("gain"), 3.0);
        QCOMPARE(fresh.params().getReal("boost"), 2.0);
        QCOMPARE(fresh.params().getInt("label"), std::int64_t(7));  // build 2's default
        // Build 2's push with the carried gain: 3 N times boost 2.
        QCOMPARE(pushOf(fresh), Vec3(0, 6, 0));
        QCOMPARE(made.notes.size(), std::size_t(3));
        QVERIFY(anyContains(made.notes,
                            "pusher.legacy_scale: no longer a parameter of fake_reloadable_force"));
        QVERIFY(anyContains(made.notes, "pusher.label: was string, is now int"));
        QVERIFY(anyContains(made.notes, "pusher.boost: new parameter, default 2"));
    }

    void aValueTheNewBuildRefusesTakesItsDefault() {
        Registry registry;
        registry.loadFile(plugin_);
        std::shared_ptr<Component> old = registry.create("fake_reloadable_force");
        old->params().set("gain", 80.0);  // build 1 allows up to 100 N, build 2 up to 50
        replaceFile(reloadableBuild(2), plugin_);
        QVERIFY(registry.reloadFile(plugin_).loaded());
        RecreatedComponent made = recreateComponent(registry, *old);
        QCOMPARE(made.component->params().getReal("gain"), 1.0);
        QVERIFY(anyContains(made.notes, "fake_reloadable_force.gain"));
        QVERIFY(anyContains(made.notes, "it takes the default 1"));
    }

    void aTypeTheNewBuildDropsCannotBeRecreated() {
        Registry registry;
        registry.loadFile(plugin_);
        std::shared_ptr<Component> marker = registry.create("fake_reloadable_marker");
        replaceFile(reloadableBuild(2), plugin_);
        QVERIFY(registry.reloadFile(plugin_).loaded());
        QVERIFY_THROWS_EXCEPTION(UnknownTypeError, recreateComponent(registry, *marker));
    }

private:
    QTemporaryDir dir_;
    std::filesystem::path plugin_;
};

QTEST_GUILESS_MAIN(TestReload)
#include "test_reload.moc"

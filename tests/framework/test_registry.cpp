// The plugin registry: a good plugin, a wrong ABI, a wrong build key, a file that is not a
// plugin, a library without the entry point, a type declared twice, a throwing registration.

#include "TestSupport.h"

#include <weft/Force.h>
#include <weft/Registry.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cstdlib>
#include <fstream>

using namespace weft;

namespace {

std::filesystem::path fakePlugin(const std::string& name) {
    return std::filesystem::path(WEFT_TEST_PLUGIN_DIR) / ("weft_" + name + ".so");
}

bool contains(const std::string& text, const std::string& fragment) {
    return text.find(fragment) != std::string::npos;
}

}  // namespace

class TestRegistry : public QObject {
    Q_OBJECT
private slots:
    void loadsAGoodPlugin() {
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(fakePlugin("fake_good"));
        QCOMPARE(info.status, PluginStatus::Loaded);
        QVERIFY2(info.message.empty(), info.message.c_str());
        QCOMPARE(info.name, std::string("fake_good"));
        QCOMPARE(info.version, std::string("1.0.0"));
        QCOMPARE(info.types, (std::vector<std::string>{"fake_force", "fake_floor"}));
        const ComponentInfo* force = registry.find("fake_force");
        QVERIFY(force);
        QCOMPARE(force->kind, ComponentKind::Force);
        QCOMPARE(registry.find("fake_floor")->kind, ComponentKind::Collider);
        QCOMPARE(registry.components(ComponentKind::Force).size(), std::size_t(1));

        auto component = registry.create("fake_force");
        QCOMPARE(component->type(), std::string("fake_force"));
        QCOMPARE(component->name(), std::string("fake_force"));
        QVERIFY(dynamic_cast<Force*>(component.get()));
        QVERIFY(component->params().contains("force"));
    }

    void loadingTheSameFileTwiceIsHarmless() {
        Registry registry;
        registry.loadFile(fakePlugin("fake_good"));
        registry.loadFile(fakePlugin("fake_good"));
        QCOMPARE(registry.files().size(), std::size_t(1));
        QCOMPARE(registry.components().size(), std::size_t(2));
    }

    void refusesAnotherAbiVersion() {
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(fakePlugin("fake_wrong_abi"));
        QCOMPARE(info.status, PluginStatus::AbiMismatch);
        QVERIFY2(contains(info.message, "ABI version 43"), info.message.c_str());
        QVERIFY2(contains(info.message, "expects " + std::to_string(kPluginAbiVersion)),
                 info.message.c_str());
        QVERIFY(registry.components().empty());
    }

    void refusesAnotherBuildKeyNamingBoth() {
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(fakePlugin("fake_wrong_build_key"));
        QCOMPARE(info.status, PluginStatus::BuildKeyMismatch);
        QVERIFY2(contains(info.message, "othercc 1.0"), info.message.c_str());
        QVERIFY2(contains(info.message, WEFT_BUILD_KEY_STRING), info.message.c_str());
    }

    void aLibraryWithoutEntryPointIsNotAPlugin() {
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(fakePlugin("not_a_plugin"));
        QCOMPARE(info.status, PluginStatus::NotAPlugin);
        QVERIFY2(contains(info.message, "weft_plugin_entry"), info.message.c_str());
    }

    void aFileThatIsNotALibraryGivesTheLoaderText() {
        QTemporaryDir dir;
        const std::filesystem::path bogus = dir.filePath("weft_bogus.so").toStdString();
        std::ofstream(bogus) << "this is not an ELF file\n";
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(bogus);
        QCOMPARE(info.status, PluginStatus::LoadError);
        QVERIFY2(!info.message.empty(), "dlopen gives a reason");
        QVERIFY2(contains(info.message, "weft_bogus.so"), info.message.c_str());
    }

    void aDuplicateTypeRefusesTheWholePluginAndNamesTheFirst() {
        Registry registry;
        registry.loadFile(fakePlugin("fake_good"));
        const PluginFileInfo& info = registry.loadFile(fakePlugin("fake_duplicate"));
        QCOMPARE(info.status, PluginStatus::DuplicateType);
        QVERIFY2(contains(info.message, "'fake_force'"), info.message.c_str());
        QVERIFY2(contains(info.message, "weft_fake_good.so"), info.message.c_str());
        // Nothing of the refused plugin is registered, not even its other type.
        QVERIFY(!registry.find("fake_other_floor"));
        QCOMPARE(registry.originOf("fake_force"), fakePlugin("fake_good").string());
    }

    void aThrowingRegistrationIsReported() {
        Registry registry;
        const PluginFileInfo& info = registry.loadFile(fakePlugin("fake_throwing"));
        QCOMPARE(info.status, PluginStatus::RegistrationError);
        QVERIFY2(contains(info.message, "out of widgets"), info.message.c_str());
    }

    void scanningADirectoryReportsEveryFile() {
        Registry registry;
        registry.loadDirectories({WEFT_TEST_PLUGIN_DIR});
        // fake_duplicate sorts before fake_good, so here it is fake_good that clashes.
        int loaded = 0, refused = 0;
        for (const PluginFileInfo& file : registry.files())
            (file.status == PluginStatus::Loaded ? loaded : refused)++;
        QCOMPARE(loaded, 1);
        QCOMPARE(refused, 5);
        QCOMPARE(registry.files().size(), std::size_t(6));
    }

    void unknownTypesListTheValidOnes() {
        Registry registry;
        registry.loadFile(fakePlugin("fake_good"));
        try {
            registry.create("fake_wind");
            QFAIL("no error");
        } catch (const UnknownTypeError& e) {
            QVERIFY2(contains(e.what(), "fake_force") && contains(e.what(), "fake_floor"),
                     e.what());
        }
        try {
            registry.create("fake_floor", ComponentKind::Force);
            QFAIL("no error");
        } catch (const UnknownTypeError& e) {
            QVERIFY2(contains(e.what(), "is a collider, not a force"), e.what());
            QVERIFY2(contains(e.what(), "valid force types: fake_force"), e.what());
        }
    }

    void componentsKeepTheirLibraryLoaded() {
        std::shared_ptr<Component> survivor;
        {
            Registry registry;
            registry.loadFile(fakePlugin("fake_good"));
            survivor = registry.create("fake_force");
        }
        // The registry is gone; the plugin's code must still be there to run and destroy.
        survivor->params().set("force", Vec3d(1, 2, 3));
        QCOMPARE(survivor->params().getVec3("force"), Vec3d(1, 2, 3));
        survivor.reset();
    }

    void searchPathOrder() {
        qputenv("WEFT_PLUGIN_PATH", "/first/env:/second/env");
        const auto path = Registry::searchPath({"/from/cli"});
        qunsetenv("WEFT_PLUGIN_PATH");
        QVERIFY(path.size() >= 4);
        QCOMPARE(path[0], std::filesystem::path("/from/cli"));
        QCOMPARE(path[1], std::filesystem::path("/first/env"));
        QCOMPARE(path[2], std::filesystem::path("/second/env"));
        QCOMPARE(path.back(), Registry::builtinPluginDirectory());
        QCOMPARE(path.back().filename(), std::filesystem::path("plugins"));
    }

    void builtinsCannotClash() {
        Registry registry;
        registry.loadFile(fakePlugin("fake_good"));
        ComponentInfo info;
        info.type = "fake_force";
        info.kind = ComponentKind::Force;
        info.create = [] { return std::unique_ptr<Component>(); };
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, registry.addBuiltin(info));
        info.type = "Not Snake";
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, registry.addBuiltin(info));
    }
};

QTEST_GUILESS_MAIN(TestRegistry)
#include "test_registry.moc"

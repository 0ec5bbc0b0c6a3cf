// One grammar for the text of values: a scene's YAML and `--set NAME.PARAM=VALUE` accept the
// same texts, read them as the same values, and refuse the same texts. Each text below is
// given to both, for a parameter of each type whose text form they share; the two answers
// must agree.
//
// The components are this file's own, registered as built-ins, so that no plugin is loaded.

#include "BuiltinType.h"

#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/PluginApi.h>
#include <weft/SceneIO.h>

#include <QtTest>
#include <optional>

using namespace weft;

namespace {

// A force that only holds values: a parameter of each type that has a text form.
class Probe final : public Force {
public:
    Probe() {
        params().boolean("flag", flag_, false);
        // Custom, to hold all 64 bits: integer() binds an int.
        ParamSpec count;
        count.name = "count";
        count.type = ParamType::Int;
        count.defaultValue = std::int64_t(0);
        params().custom(
            count, [this] { return ParamValue(count_); },
            [this](const ParamValue& v) { count_ = std::get<std::int64_t>(v); });
        params().real("strength", strength_, 0.0);
        params().vec3("direction", direction_, Vec3d(0, 0, 0));
        params().intList("indices", indices_, {});
    }
    void addForces(const StepContext&, Cloth&) override {}

private:
    bool flag_ = false;
    std::int64_t count_ = 0;
    double strength_ = 0;
    Vec3d direction_ = Vec3d::Zero();
    IntList indices_;
};

class Still final : public Integrator {
public:
    Still() : Integrator(1e-3, 0.1) {}
    void step(const StepContext&, Cloth&) override {}
};

const Registry& registry() {
    static const std::unique_ptr<Registry> made = [] {
        auto r = std::make_unique<Registry>();
        test::addBuiltinType<Probe>(*r, "probe", "value grammar test");
        test::addBuiltinType<Still>(*r, "still", "value grammar test");
        return r;
    }();
    return *made;
}

// A sound scene with the probe; `line` is one more line of the probe's block map.
std::string sceneText(const std::string& line) {
    return "weft: 1\n"
           "cloth: {grid: {rows: 2, cols: 2}}\n"
           "integrator: {type: still}\n"
           "forces:\n"
           "  - type: probe\n" +
           (line.empty() ? std::string() : "    " + line + "\n");
}

ParamValue probeValue(const Scene& scene, const std::string& parameter) {
    return scene.find("probe")->params().get(parameter);
}

// What the YAML loader makes of `parameter: yamlText`; nothing when it refuses the scene.
std::optional<ParamValue> fromYaml(const std::string& parameter, const std::string& yamlText) {
    try {
        const Scene scene =
            parseScene(sceneText(parameter + ": " + yamlText), "grammar.yaml", registry());
        return probeValue(scene, parameter);
    } catch (const SceneError&) {
        return std::nullopt;
    }
}

// What `--set probe.PARAMETER=TEXT` makes of the text; nothing when it refuses it.
std::optional<ParamValue> fromSet(const std::string& parameter, const std::string& text) {
    Scene scene = parseScene(sceneText(""), "grammar.yaml", registry());
    try {
        scene.setFromAssignment("probe." + parameter + "=" + text);
    } catch (const ParameterError&) {
        return std::nullopt;
    }
    return probeValue(scene, parameter);
}

QString shown(const std::optional<ParamValue>& value) {
    return value ? QString::fromStdString(formatValue(*value)) : QStringLiteral("refused");
}

// Both read the text as the same value, or both refuse it. NaN never reaches a value: every
// real is checked to be finite.
void compare(const std::string& parameter, const std::string& yamlText, const std::string& text) {
    const auto yaml = fromYaml(parameter, yamlText);
    const auto set = fromSet(parameter, text);
    const QString what =
        QString::fromStdString(parameter + ": YAML '" + yamlText + "', --set '" + text + "': ") +
        shown(yaml) + " and " + shown(set);
    QVERIFY2(yaml.has_value() == set.has_value(), qPrintable(what));
    if (yaml) QVERIFY2(*yaml == *set, qPrintable(what));
}

// Texts that YAML reads as one scalar in a block map, and that mean the same on a command line
// (quotes included: YAML reads a quoted scalar as a string, `--set` the quotes as text).
const std::vector<std::string> kWords = {"true",     "false", "True", "FALSE", "tRuE", "yes",
                                         "No",       "ON",    "off",  "y",     "n",    "t",
                                         "f",        "1",     "0",    "2",     "-1",   "+1",
                                         "maybe",    "tru",   "null", "~",     "on1",  "yes!",
                                         "\"true\"", "'no'"};
const std::vector<std::string> kNumbers = {"0",
                                           "1",
                                           "-1",
                                           "+3",
                                           "007",
                                           "-0",
                                           "2.5",
                                           "-0.5",
                                           ".5",
                                           "5.",
                                           "1e3",
                                           "1E3",
                                           "1e-3",
                                           "+1.5e+2",
                                           "2.5e",
                                           "1e999",
                                           "-1e999",
                                           "1e-999",
                                           ".inf",
                                           "-.inf",
                                           "+.inf",
                                           ".Inf",
                                           "inf",
                                           "-inf",
                                           ".nan",
                                           "nan",
                                           "NaN",
                                           "infinity",
                                           "0x10",
                                           "0o17",
                                           "1_000",
                                           "12abc",
                                           "+-1",
                                           "--1",
                                           "-+1",
                                           "e5",
                                           ".",
                                           "+",
                                           "-",
                                           "abc",
                                           "true",
                                           "1.0",
                                           "32.0",
                                           "1e15",
                                           "9007199254740993",
                                           "99999999999999999999",
                                           "-9223372036854775808",
                                           "9223372036854775808",
                                           "\"1.5\"",
                                           "'2'"};

}  // namespace

class TestValueGrammar : public QObject {
    Q_OBJECT
private slots:
    void booleans() {
        for (const std::string& text : kWords) compare("flag", text, text);
    }

    // The YAML 1.2 words are booleans everywhere; 1 and 0 are numbers, and no boolean on
    // either side (they were read as booleans by `--set` once).
    void booleanWordsOnly() {
        QCOMPARE(shown(fromSet("flag", "on")), QString("true"));
        QCOMPARE(shown(fromYaml("flag", "TRUE")), QString("true"));
        QCOMPARE(shown(fromSet("flag", "1")), QString("refused"));
        QCOMPARE(shown(fromYaml("flag", "1")), QString("refused"));
        QCOMPARE(shown(fromSet("flag", "0")), QString("refused"));
        QCOMPARE(shown(fromYaml("flag", "0")), QString("refused"));
    }

    void reals() {
        for (const std::string& text : kNumbers) compare("strength", text, text);
        compare("strength", "", "");
    }

    void integers() {
        for (const std::string& text : kNumbers) compare("count", text, text);
        compare("count", "", "");
        // Read exactly, not through a double.
        QCOMPARE(shown(fromSet("count", "9007199254740993")), QString("9007199254740993"));
    }

    // A vec3 is a YAML list on one side and "x,y,z" on the other; each number is read by the
    // same grammar.
    void vectorElements() {
        for (const std::string& text : kNumbers) {
            if (text.find_first_of("'\"") != std::string::npos) continue;  // no flow scalar
            compare("direction", "[" + text + ", 0, 0]", text + ",0,0");
        }
    }

    void integerListElements() {
        for (const std::string& text : kNumbers) {
            if (text.find_first_of("'\"") != std::string::npos) continue;
            compare("indices", "[1, " + text + "]", "1," + text);
        }
    }

    // Each side keeps its own message for a text it refuses: the scene's points into the
    // file, `--set`'s quotes the command line.
    void refusalsKeepTheirMessages() {
        try {
            parseScene(sceneText("flag: 1"), "grammar.yaml", registry());
            QFAIL("the scene loaded");
        } catch (const SceneError& e) {
            QCOMPARE(e.diagnostics().size(), std::size_t(1));
            QCOMPARE(QString::fromStdString(e.diagnostics()[0].toString()),
                     QString("grammar.yaml:6:11: probe.flag: expected true or false, got '1'"));
        }
        Scene scene = parseScene(sceneText(""), "grammar.yaml", registry());
        try {
            scene.setFromAssignment("probe.flag=1");
            QFAIL("--set took 1 for a boolean");
        } catch (const ParameterError& e) {
            QCOMPARE(QString(e.what()), QString("probe.flag: cannot read '1' as true or false"));
            QCOMPARE(e.component(), std::string("probe"));
            QCOMPARE(e.parameter(), std::string("flag"));
        }
    }
};

QTEST_GUILESS_MAIN(TestValueGrammar)
#include "test_value_grammar.moc"

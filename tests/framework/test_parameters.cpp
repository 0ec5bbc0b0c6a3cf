// Parameter reflection: every type, ranges, conversions, bad values, the revision counter.

#include <weft/ParameterSet.h>

#include <QtTest>
#include <cmath>
#include <limits>

using namespace weft;

namespace {

enum class Mode { Seed, Contact };

// Stands in for a component's members.
struct Owner {
    bool flag = false;
    int count = 0;
    double stiffness = 0;
    Vec3d direction = Vec3d::Zero();
    std::string label;
    std::string texture;
    IntList vertices;
    Mode mode = Mode::Contact;
    ParameterSet params;

    Owner() {
        params.setOwner("spring");
        params.boolean("flag", flag, true).help("A switch.");
        params.integer("count", count, 3).range(1, 10);
        params.real("stiffness", stiffness, 1000)
            .min(0)
            .unit("N/m")
            .group("Material")
            .help("Hooke's k.");
        params.vec3("direction", direction, Vec3d(0, -1, 0)).unit("m/s^2");
        params.string("label", label, "cloth");
        params.file("texture", texture, "").filter("Images (*.png)");
        params.intList("vertices", vertices, {0, 31}).min(0);
        params.enumeration("mode", mode, {"seed", "contact"}, Mode::Seed);
    }
};

}  // namespace

class TestParameters : public QObject {
    Q_OBJECT
private slots:
    void declarationsStoreDefaults() {
        Owner o;
        QCOMPARE(o.flag, true);
        QCOMPARE(o.count, 3);
        QCOMPARE(o.stiffness, 1000.0);
        QVERIFY(o.direction.isApprox(Vec3d(0, -1, 0)));
        QCOMPARE(o.label, std::string("cloth"));
        QCOMPARE(o.vertices, (IntList{0, 31}));
        QCOMPARE(o.mode, Mode::Seed);
        QCOMPARE(o.params.all().size(), std::size_t(8));
        const Parameter* k = o.params.find("stiffness");
        QVERIFY(k);
        QCOMPARE(k->spec.type, ParamType::Real);
        QCOMPARE(k->spec.unit, std::string("N/m"));
        QCOMPARE(k->spec.group, std::string("Material"));
        QCOMPARE(*k->spec.min, 0.0);
        QVERIFY(!k->spec.max);
        QCOMPARE(o.params.find("mode")->spec.choices,
                 (std::vector<std::string>{"seed", "contact"}));
    }

    void typedSetWritesTheMember() {
        Owner o;
        o.params.set("flag", false);
        o.params.set("count", std::int64_t(7));
        o.params.set("stiffness", 250.5);
        o.params.set("direction", Vec3d(1, 2, 3));
        o.params.set("label", std::string("flag"));
        o.params.set("vertices", IntList{4, 5, 6});
        o.params.set("mode", std::string("contact"));
        QCOMPARE(o.flag, false);
        QCOMPARE(o.count, 7);
        QCOMPARE(o.stiffness, 250.5);
        QVERIFY(o.direction.isApprox(Vec3d(1, 2, 3)));
        QCOMPARE(o.label, std::string("flag"));
        QCOMPARE(o.vertices, (IntList{4, 5, 6}));
        QCOMPARE(o.mode, Mode::Contact);
        QCOMPARE(o.params.getString("mode"), std::string("contact"));
        QCOMPARE(o.params.getReal("stiffness"), 250.5);
    }

    void exactConversions() {
        Owner o;
        o.params.set("stiffness", std::int64_t(12));  // an integer for a real
        QCOMPARE(o.stiffness, 12.0);
        o.params.set("count", 4.0);  // an integral real for an int
        QCOMPARE(o.count, 4);
        QVERIFY_THROWS_EXCEPTION(ParameterError, o.params.set("count", 4.5));
    }

    void badValuesAreRefusedAndChangeNothing() {
        Owner o;
        auto expectError = [&](const char* name, const ParamValue& value, const char* fragment) {
            try {
                o.params.set(name, value);
                QFAIL(qPrintable(QString("no error for ") + name));
            } catch (const ParameterError& e) {
                const std::string message = e.what();
                QVERIFY2(message.find(fragment) != std::string::npos, e.what());
                QVERIFY2(message.rfind(std::string("spring.") + name, 0) == 0, e.what());
            }
        };
        expectError("count", std::int64_t(11), "out of range: [1, 10]");
        expectError("count", std::int64_t(0), "out of range");
        expectError("stiffness", -1.0, "at least 0");
        expectError("stiffness", std::numeric_limits<double>::quiet_NaN(), "not a finite number");
        expectError("stiffness", std::numeric_limits<double>::infinity(), "not a finite number");
        expectError("stiffness", std::string("stiff"), "expected a real number");
        expectError("flag", 1.0, "expected true or false");
        expectError("direction", Vec3d(0, std::nan(""), 0), "component 1");
        expectError("mode", std::string("magic"), "one of seed, contact");
        expectError("vertices", IntList{1, -2}, "element -2");
        QCOMPARE(o.count, 3);
        QCOMPARE(o.stiffness, 1000.0);
        QCOMPARE(o.mode, Mode::Seed);
        QCOMPARE(o.vertices, (IntList{0, 31}));
        QCOMPARE(o.params.revision(), std::uint64_t(0));
    }

    void unknownNameListsTheParameters() {
        Owner o;
        try {
            o.params.set("stifness", 1.0);
            QFAIL("no error");
        } catch (const ParameterError& e) {
            const std::string message = e.what();
            QVERIFY(message.find("no parameter 'stifness'") != std::string::npos);
            QVERIFY(message.find("stiffness") != std::string::npos);
            QVERIFY(message.find("vertices") != std::string::npos);
        }
    }

    void textForms() {
        Owner o;
        o.params.setFromString("stiffness", "2.5e3");
        QCOMPARE(o.stiffness, 2500.0);
        o.params.setFromString("direction", "[0, 0, -9.81]");
        QVERIFY(o.direction.isApprox(Vec3d(0, 0, -9.81)));
        o.params.setFromString("direction", "1,2,3");
        QVERIFY(o.direction.isApprox(Vec3d(1, 2, 3)));
        o.params.setFromString("flag", "off");
        QCOMPARE(o.flag, false);
        o.params.setFromString("vertices", "[3, 4]");
        QCOMPARE(o.vertices, (IntList{3, 4}));
        o.params.setFromString("mode", "contact");
        QCOMPARE(o.mode, Mode::Contact);
        QVERIFY_THROWS_EXCEPTION(ParameterError, o.params.setFromString("stiffness", "12abc"));
        QVERIFY_THROWS_EXCEPTION(ParameterError, o.params.setFromString("stiffness", "nan"));
        QVERIFY_THROWS_EXCEPTION(ParameterError, o.params.setFromString("direction", "1,2"));
        QVERIFY_THROWS_EXCEPTION(ParameterError, o.params.setFromString("count", "2.5"));
        QCOMPARE(formatValue(Vec3d(1, 0.5, -2)), std::string("[1, 0.5, -2]"));
        QCOMPARE(formatValue(IntList{0, 31}), std::string("[0, 31]"));
        QCOMPARE(formatValue(0.1), std::string("0.1"));
    }

    void revisionCountsEveryWrite() {
        Owner o;
        QCOMPARE(o.params.revision(), std::uint64_t(0));
        o.params.set("stiffness", 5.0);
        o.params.setFromString("count", "5");
        QCOMPARE(o.params.revision(), std::uint64_t(2));
        o.params.touch();
        QCOMPARE(o.params.revision(), std::uint64_t(3));
        o.params.resetToDefaults();
        QCOMPARE(o.stiffness, 1000.0);
        QCOMPARE(o.count, 3);
        QCOMPARE(o.mode, Mode::Seed);
        QVERIFY(o.params.revision() > 3);
    }

    // A choice renamed (response: seed became stop) keeps its old spelling: set() and
    // setFromString() take it for the new one and leave a note naming the parameter, while
    // reading, listing and the error for a bad value give only the current names. Setting
    // the current spelling, or resetting, drops the note; a refused value keeps it.
    void anOldSpellingSetsItsChoiceWithANote() {
        enum class Response { Stop, Contact };
        Response response = Response::Stop;
        ParameterSet params;
        params.setOwner("ground");
        params.enumeration("response", response, {"stop", "contact"}, Response::Contact)
            .oldSpelling("seed", "stop");
        QVERIFY(params.notes().empty());
        params.set("response", std::string("seed"));
        QCOMPARE(response, Response::Stop);
        QCOMPARE(params.getString("response"), std::string("stop"));
        QCOMPARE(params.find("response")->spec.choices,
                 (std::vector<std::string>{"stop", "contact"}));
        QCOMPARE(params.notes().size(), std::size_t(1));
        QCOMPARE(params.notes()[0].parameter, std::string("response"));
        QCOMPARE(params.notes()[0].text,
                 std::string("ground.response: 'seed' is the old name of 'stop'; it loads as "
                             "'stop', and saving writes 'stop'"));
        QCOMPARE(params.revision(), std::uint64_t(1));
        params.set("response", std::string("contact"));
        QVERIFY(params.notes().empty());
        params.setFromString("response", " seed ");
        QCOMPARE(response, Response::Stop);
        QCOMPARE(params.notes().size(), std::size_t(1));
        params.setFromString("response", "stop");
        QVERIFY(params.notes().empty());
        params.set("response", std::string("seed"));
        try {
            params.set("response", std::string("sed"));
            QFAIL("no error for 'sed'");
        } catch (const ParameterError& e) {
            QCOMPARE(std::string(e.what()),
                     std::string("ground.response: 'sed' is not one of stop, contact"));
        }
        QCOMPARE(response, Response::Stop);
        QCOMPARE(params.notes().size(), std::size_t(1));
        params.resetToDefaults();
        QCOMPARE(response, Response::Contact);
        QVERIFY(params.notes().empty());
    }

    void anOldSpellingOfNoChoiceIsAProgrammingError() {
        enum class Response { Stop, Contact };
        Response response = Response::Stop;
        double real = 0;
        ParameterSet params;
        const std::vector<std::string> choices{"stop", "contact"};
        // Of a choice that does not exist, or spelled as another choice, or not of an enum.
        QVERIFY_THROWS_EXCEPTION(
            std::logic_error,
            params.enumeration("a", response, choices, Response::Stop).oldSpelling("seed", "halt"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error,
                                 params.enumeration("b", response, choices, Response::Stop)
                                     .oldSpelling("contact", "stop"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error,
                                 params.real("c", real, 1.0).oldSpelling("one", "1"));
    }

    void duplicateDeclarationIsAProgrammingError() {
        Owner o;
        double other = 0;
        QVERIFY_THROWS_EXCEPTION(std::logic_error, o.params.real("stiffness", other, 1.0));
    }
};

QTEST_GUILESS_MAIN(TestParameters)
#include "test_parameters.moc"

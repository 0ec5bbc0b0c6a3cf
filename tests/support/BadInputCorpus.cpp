#include "BadInputCorpus.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

namespace weft::test {

namespace {

BadInputCase readCase(const QString& path) {
    BadInputCase badCase;
    badCase.file = path;
    badCase.name = QFileInfo(path).completeBaseName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return badCase;
    bool first = true;
    while (!file.atEnd()) {
        const QString line = QString::fromUtf8(file.readLine()).trimmed();
        if (!line.startsWith('#')) break;
        const QString body = line.mid(1).trimmed();
        const qsizetype colon = body.indexOf(": ");
        const QString key = colon > 0 ? body.left(colon) : QString();
        const QString value = colon > 0 ? body.mid(colon + 2) : QString();
        auto list = [&] {
            QStringList items = value.split(',', Qt::SkipEmptyParts);
            for (QString& item : items) item = item.trimmed();
            return items;
        };
        if (key == "expect")
            badCase.expect << value;
        else if (key == "line")
            badCase.line = value.toInt();
        else if (key == "outcome")
            badCase.outcome = value;
        else if (key == "plugins")
            badCase.plugins = list();
        else if (key == "plugin_files")
            badCase.pluginFiles = list();
        else if (key == "result")
            badCase.result = value;
        else if (key == "export")
            badCase.exportPath = value;
        else if (first)
            badCase.description = body;
        first = false;
    }
    return badCase;
}

}  // namespace

const std::vector<BadInputCase>& badInputCases() {
    static const std::vector<BadInputCase> cases = [] {
        std::vector<BadInputCase> list;
        const QDir folder(QStringLiteral(WEFT_TEST_DATA_DIR) + "/bad");
        for (const QString& name : folder.entryList({"*.yaml"}, QDir::Files, QDir::Name))
            list.push_back(readCase(folder.filePath(name)));
        return list;
    }();
    return cases;
}

bool fillPluginFolder(const BadInputCase& badCase, const QString& folder, QString* error) {
    int order = 0;
    auto copy = [&](const QString& from) {
        const QString to = folder + "/" + QString("%1_").arg(order++, 2, 10, QChar('0')) +
                           QFileInfo(from).fileName();
        if (QFile::copy(from, to)) return true;
        if (error) *error = "cannot copy " + from + " to " + to;
        return false;
    };
    const QString built = QStringLiteral(WEFT_TEST_PLUGIN_DIR);
    for (const QString& plugin : badCase.plugins) {
        // The registry tests' plugins sit in the folder itself, the others in subfolders.
        QString found;
        for (const QString& place : {built, built + "/failing"})
            if (QFileInfo::exists(place + "/weft_" + plugin + ".so"))
                found = place + "/weft_" + plugin + ".so";
        if (found.isEmpty()) {
            if (error) *error = "no test plugin " + plugin + " in " + built;
            return false;
        }
        if (!copy(found)) return false;
    }
    for (const QString& name : badCase.pluginFiles)
        if (!copy(QStringLiteral(WEFT_TEST_DATA_DIR) + "/bad/plugins/" + name)) return false;
    return true;
}

QString matchingLine(const BadInputCase& badCase, const QString& text) {
    const QString fileName = QFileInfo(badCase.file).fileName();
    const QRegularExpression located(QRegularExpression::escape(fileName) + ":" +
                                     QString::number(badCase.line) + ":\\d+: ");
    for (const QString& line : text.split('\n')) {
        if (!line.contains(fileName)) continue;
        if (badCase.line > 0 && !line.contains(located)) continue;
        bool all = true;
        for (const QString& expected : badCase.expect) all = all && line.contains(expected);
        if (all) return line;
    }
    return {};
}

}  // namespace weft::test

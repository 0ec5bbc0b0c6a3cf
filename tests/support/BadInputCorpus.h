#pragma once
// The corpus of bad inputs in tests/data/bad (see its README.md): one scene file per case,
// whose leading comment lines record what loading it must give.
//
//   # expect: TEXT          each one must appear in the message (repeatable)
//   # line: N               the line of the scene file that the message points at
//   # outcome: WORD         refused (default), warning, loads, run_fails or export_refused
//   # export: PATH          for export_refused: the export path, in a fresh folder
//   # plugins: A, B         test plugins of this build to put, in this order, in a --plugin-dir
//   # plugin_files: F       files of tests/data/bad/plugins to put there too
//   # result: P particles, S springs, T triangles   (warning, loads: what the cloth becomes)

#include <QString>
#include <QStringList>
#include <vector>

namespace weft::test {

struct BadInputCase {
    QString name;         // the file name without .yaml
    QString file;         // absolute path of the scene
    QString description;  // the first comment line
    QStringList expect;
    int line = 0;  // 0: no line applies
    QString outcome = "refused";
    QStringList plugins;
    QStringList pluginFiles;
    QString result;
    QString exportPath;  // export_refused: relative to a fresh folder
};

// Every case, in file name order.
const std::vector<BadInputCase>& badInputCases();

// Fills `folder` with the case's plugins (built test plugins and corpus files), named so that
// they load in the order listed; false with *error when one is missing. A case without
// plugins leaves the folder empty.
bool fillPluginFolder(const BadInputCase& badCase, const QString& folder, QString* error);

// The message line that proves the case: the first line of `text` that contains the scene's
// file name, ":LINE:" when the case has a line, and every expected text. Empty when none does.
QString matchingLine(const BadInputCase& badCase, const QString& text);

}  // namespace weft::test

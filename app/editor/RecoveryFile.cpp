#include "RecoveryFile.h"

#include <weft/AtomicFile.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <cmath>
#include <exception>

namespace weft::editor {

bool RecoveryRecord::sameContent(const RecoveryRecord& other) const {
    return sceneName == other.sceneName && displayName == other.displayName &&
           filePath == other.filePath && baseFile == other.baseFile && time == other.time &&
           steps == other.steps && sceneYaml == other.sceneYaml;
}

QByteArray recoveryJson(const RecoveryRecord& record) {
    QJsonObject object;
    object["weft_recovery"] = kRecoveryFormatVersion;
    object["written"] = record.written.toUTC().toString(Qt::ISODateWithMs);
    object["pid"] = record.pid;
    object["scene_name"] = record.sceneName;
    object["display_name"] = record.displayName;
    object["file"] = record.filePath;
    object["base_file"] = record.baseFile;
    // QJsonDocument writes the shortest text that reads back as the same double.
    object["time"] = record.time;
    object["steps"] = static_cast<qint64>(record.steps);
    object["scene"] = QString::fromStdString(record.sceneYaml);
    return QJsonDocument(object).toJson(QJsonDocument::Indented);
}

std::optional<RecoveryRecord> parseRecoveryJson(const QByteArray& json, QString* error) {
    const auto fail = [&](const QString& why) -> std::optional<RecoveryRecord> {
        if (error) *error = why;
        return std::nullopt;
    };
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return fail(QString("not a recovery file: %1 at byte %2")
                        .arg(parseError.errorString())
                        .arg(parseError.offset));
    if (!document.isObject()) return fail("not a recovery file: no JSON object");
    const QJsonObject object = document.object();
    const QJsonValue version = object["weft_recovery"];
    if (!version.isDouble()) return fail("not a recovery file: no \"weft_recovery\" version");
    if (version.toInt() != kRecoveryFormatVersion)
        return fail(QString("recovery format %1, this editor reads %2")
                        .arg(version.toInt())
                        .arg(kRecoveryFormatVersion));

    QStringList missing;
    const auto text = [&](const char* key) {
        const QJsonValue value = object[key];
        if (!value.isString()) missing << key;
        return value.toString();
    };
    const auto number = [&](const char* key) {
        const QJsonValue value = object[key];
        if (!value.isDouble() || !std::isfinite(value.toDouble())) missing << key;
        return value.toDouble();
    };
    RecoveryRecord record;
    record.written = QDateTime::fromString(text("written"), Qt::ISODateWithMs);
    record.pid = static_cast<qint64>(number("pid"));
    record.sceneName = text("scene_name");
    record.displayName = text("display_name");
    record.filePath = text("file");
    record.baseFile = text("base_file");
    record.time = number("time");
    record.steps = static_cast<std::int64_t>(number("steps"));
    record.sceneYaml = text("scene").toStdString();
    if (!missing.isEmpty())
        return fail(QString("the recovery file lacks %1 (or it is not of the right type)")
                        .arg(missing.join(", ")));
    if (!record.written.isValid()) return fail("the recovery file's \"written\" is not a date");
    if (record.time < 0 || record.steps < 0)
        return fail("the recovery file's simulated time or step count is negative");
    return record;
}

bool writeRecoveryFile(const QString& path, const RecoveryRecord& record, QString* error) {
    try {
        writeFileAtomically(path.toStdString(), recoveryJson(record).toStdString());
        return true;
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
}

std::optional<RecoveryRecord> readRecoveryFile(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = path + ": " + file.errorString();
        return std::nullopt;
    }
    QString why;
    auto record = parseRecoveryJson(file.readAll(), &why);
    if (!record && error) *error = path + ": " + why;
    return record;
}

}  // namespace weft::editor

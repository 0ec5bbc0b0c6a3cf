#pragma once
// Mesh files written byte by byte into a temporary folder and loaded as a cloth, for the
// tests of the mesh readers: the cloth, or the message of the BuildError that refused it.

#include <weft/ClothBuilder.h>

#include <QString>
#include <QTemporaryDir>
#include <fstream>
#include <string>

namespace weft::test {

class MeshFileScratch {
public:
    // `defaultName`: the file's name when write() is given none ("mesh.ply").
    explicit MeshFileScratch(std::string defaultName) : defaultName_(std::move(defaultName)) {}

    std::string write(const std::string& bytes, const std::string& name = {}) {
        const std::string file =
            dir_.filePath(QString::fromStdString(name.empty() ? defaultName_ : name)).toStdString();
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << bytes;
        return file;
    }

    // The refusal's message, or what happened instead ("no refusal").
    QString refusal(const std::string& bytes) {
        try {
            loadMeshGeometry(write(bytes));
        } catch (const BuildError& e) {
            if (e.key() != "cloth.mesh")
                return "a BuildError for '" + QString::fromStdString(e.key()) + "'";
            return QString::fromUtf8(e.what());
        }
        return "no refusal";
    }

private:
    QTemporaryDir dir_;
    std::string defaultName_;
};

}  // namespace weft::test

#include "FrameExport.h"

#include "EditorDocument.h"
#include "Viewport.h"

#include <weft/ObjWriter.h>

#include <QImage>
#include <QImageWriter>
#include <cstdio>
#include <exception>

namespace weft::editor {

bool exportFrameAsObj(EditorDocument& document, const QString& path, QString* error) {
    if (!document.hasScene()) {
        if (error) *error = QStringLiteral("There is no scene to export.");
        return false;
    }
    try {
        SimulationController& controller = document.controller();
        controller.locked([&] {
            const Simulation& simulation = controller.simulation();
            char comment[160];
            std::snprintf(comment, sizeof comment, "%s at t = %.6g s (step %lld)",
                          controller.scene().name.c_str(), simulation.time(),
                          static_cast<long long>(simulation.steps()));
            writeObj(path.toStdString(), simulation.cloth(), comment);
        });
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

bool saveScreenshot(Viewport& viewport, const QString& path, QString* error) {
    const QImage image = viewport.grabFramebuffer();
    if (image.isNull()) {
        if (error) *error = QStringLiteral("The viewport has no image to save.");
        return false;
    }
    QImageWriter writer(path, "png");
    if (!writer.write(image)) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, writer.errorString());
        return false;
    }
    return true;
}

}  // namespace weft::editor

#include "HeatMapLegend.h"

#include "ClothRenderer.h"

#include <QLinearGradient>
#include <QPaintEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace weft::editor {

namespace {

constexpr int kTicks = 5;  // labels from 0 to the range
constexpr int kMargin = 8, kBarWidth = 14, kBarHeight = 150;

QString percent(double strain) {
    const double value = 100.0 * strain;
    return QString::number(value, 'g', value < 10 ? 2 : 3) + QStringLiteral(" %");
}

}  // namespace

HeatMapLegend::HeatMapLegend(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("heatMapLegend"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setToolTip(tr("Strain (l - L0) / L0 of the structural springs"));
    resize(sizeHint());
}

void HeatMapLegend::setRange(double strainRange) {
    if (!(strainRange > 0) || !std::isfinite(strainRange) || strainRange == range_) return;
    range_ = strainRange;
    resize(sizeHint());
    update();
}

QStringList HeatMapLegend::labels() const {
    QStringList list;
    for (int t = 0; t < kTicks; ++t) {
        const double strain = range_ * t / (kTicks - 1);
        list << (t == kTicks - 1 ? QStringLiteral("\u2265 ") + percent(strain) : percent(strain));
    }
    return list;
}

QSize HeatMapLegend::sizeHint() const {
    const QFontMetrics metrics = fontMetrics();
    int widest = metrics.horizontalAdvance(tr("strain"));
    for (const QString& label : labels())
        widest = std::max(widest, metrics.horizontalAdvance(label));
    return {3 * kMargin + kBarWidth + widest,
            2 * kMargin + metrics.height() + kBarHeight + metrics.height() / 2 + kMargin / 2};
}

void HeatMapLegend::place(const QSize& parentSize) {
    resize(sizeHint());
    move(parentSize.width() - width() - kMargin, parentSize.height() - height() - kMargin);
}

void HeatMapLegend::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(20, 22, 26, 200));
    painter.drawRoundedRect(rect(), 6, 6);

    const QFontMetrics metrics = fontMetrics();
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(kMargin, kMargin + metrics.ascent(), tr("strain"));
    const int top = kMargin + metrics.height() + metrics.height() / 4;
    const QRect bar(kMargin, top, kBarWidth, kBarHeight);
    QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
    for (int s = 0; s <= 16; ++s) {
        const float t = float(s) / 16.0f;
        const Vec3 c = heatColor(t);
        gradient.setColorAt(t, QColor::fromRgbF(c.x(), c.y(), c.z()));
    }
    painter.fillRect(bar, gradient);
    const QStringList texts = labels();
    for (int t = 0; t < texts.size(); ++t) {
        const int y = bar.bottom() - (bar.height() - 1) * t / (kTicks - 1);
        painter.drawLine(bar.right() + 1, y, bar.right() + 4, y);
        painter.drawText(bar.right() + kMargin, y + metrics.ascent() / 2 - 1, texts[t]);
    }
}

}  // namespace weft::editor

#pragma once
// The strain heat map's legend, over the viewport's corner while the heat map is shown: the
// colour bar of ClothRenderer's heatColor() from 0 to the strain range, with its scale in per
// cent (the top saturates: larger strains have its colour).

#include <QWidget>

namespace weft::editor {

class HeatMapLegend : public QWidget {
    Q_OBJECT
public:
    explicit HeatMapLegend(QWidget* parent = nullptr);

    // The strain (l - L0) / L0 at the hot end.
    void setRange(double strainRange);
    double range() const { return range_; }
    // The labels of the scale, bottom to top ("0 %", ..., "≥ 10 %").
    QStringList labels() const;
    // Moves the legend to the bottom-right corner of a parent of that size.
    void place(const QSize& parentSize);

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double range_ = 0.1;
};

}  // namespace weft::editor

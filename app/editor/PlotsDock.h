#pragma once
// The Plots dock: kinetic, potential and total energy, max and mean strain, torn springs
// and steps per second over simulated time, from the frame cache (PlotData.h), each chart
// with a vertical line at the timeline's cursor and the values there in its title.
// Export CSV… writes the figures, Export PNG… the charts as shown.

#include "PlotData.h"

#include <QWidget>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace weft::editor {

class SimulationController;

class PlotsDock : public QWidget {
    Q_OBJECT
public:
    explicit PlotsDock(SimulationController& controller, QWidget* parent = nullptr);

    // Reads what the cache added and moves the cursor line; the dock calls it on a timer.
    void refresh();
    const PlotData& data() const { return data_; }
    int chartCount() const { return int(charts_.size()); }
    // The points of a quantity's series as drawn (thinned out past a few thousand frames).
    QList<QPointF> points(PlotData::Quantity q) const;
    // The cursor line's time.
    double cursorTime() const { return cursorTime_; }

    bool exportCsv(const QString& path, QString* error = nullptr);
    bool exportPng(const QString& path);

private:
    struct Chart {
        QChart* chart = nullptr;
        QChartView* view = nullptr;
        QValueAxis* x = nullptr;
        QValueAxis* y = nullptr;
        QLineSeries* cursor = nullptr;
        QString title;
        std::vector<PlotData::Quantity> quantities;
    };
    void addChart(const QString& title, std::vector<PlotData::Quantity> quantities);
    void redrawSeries();
    void moveCursor();
    void exportCsvDialog();
    void exportPngDialog();

    SimulationController& controller_;
    PlotData data_;
    std::vector<Chart> charts_;
    std::vector<QLineSeries*> series_;  // by PlotData::Quantity
    QWidget* grid_ = nullptr;
    double cursorTime_ = 0;
    int cursorRow_ = -1;
};

}  // namespace weft::editor

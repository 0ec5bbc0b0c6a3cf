#include "PlotsDock.h"

#include "SimulationController.h"

#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::editor {

namespace {
// More points than this per series are thinned out evenly (the last frame always drawn).
constexpr int kMaxPoints = 2000;
constexpr int kRefreshMs = 250;
}  // namespace

PlotsDock::PlotsDock(SimulationController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
    series_.resize(PlotData::QuantityCount, nullptr);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    grid_ = new QWidget(this);
    auto* grid = new QGridLayout(grid_);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    layout->addWidget(grid_, 1);

    addChart(tr("Energy (J)"), {PlotData::Kinetic, PlotData::Potential, PlotData::Total});
    addChart(tr("Strain (%)"), {PlotData::MaxStrain, PlotData::MeanStrain});
    addChart(tr("Torn springs"), {PlotData::TornSprings});
    addChart(tr("Steps per second"), {PlotData::StepsPerSecond});
    for (std::size_t c = 0; c < charts_.size(); ++c) grid->addWidget(charts_[c].view, 0, int(c));

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    auto* csv = new QPushButton(tr("Export CSV…"), this);
    auto* png = new QPushButton(tr("Export PNG…"), this);
    csv->setObjectName("plotsExportCsv");
    png->setObjectName("plotsExportPng");
    csv->setFocusPolicy(Qt::NoFocus);
    png->setFocusPolicy(Qt::NoFocus);
    buttons->addWidget(csv);
    buttons->addWidget(png);
    layout->addLayout(buttons);
    connect(csv, &QPushButton::clicked, this, &PlotsDock::exportCsvDialog);
    connect(png, &QPushButton::clicked, this, &PlotsDock::exportPngDialog);

    auto* timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &PlotsDock::refresh);
    timer->start(kRefreshMs);
}

void PlotsDock::addChart(const QString& title, std::vector<PlotData::Quantity> quantities) {
    Chart c;
    c.title = title;
    c.quantities = quantities;
    c.chart = new QChart;
    c.chart->setTitle(title);
    c.chart->setMargins(QMargins(0, 0, 0, 0));
    QFont small = c.chart->font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() - 2));
    QFont titleFont = small;
    titleFont.setBold(true);
    c.chart->setTitleFont(titleFont);
    c.chart->legend()->setFont(small);
    c.chart->legend()->setVisible(quantities.size() > 1);
    c.chart->legend()->setAlignment(Qt::AlignTop);
    c.x = new QValueAxis;
    c.x->setLabelFormat("%.3g s");
    c.x->setLabelsFont(small);
    c.x->setTitleFont(small);
    c.x->setTickCount(5);
    c.y = new QValueAxis;
    c.y->setLabelFormat("%.3g");
    c.y->setLabelsFont(small);
    c.y->setTickCount(4);
    c.chart->addAxis(c.x, Qt::AlignBottom);
    c.chart->addAxis(c.y, Qt::AlignLeft);
    for (PlotData::Quantity q : quantities) {
        auto* series = new QLineSeries;
        series->setName(PlotData::shortName(q));
        c.chart->addSeries(series);
        series->attachAxis(c.x);
        series->attachAxis(c.y);
        series_[q] = series;
    }
    c.cursor = new QLineSeries;
    c.cursor->setName(tr("cursor"));
    c.cursor->setPen(QPen(QColor(200, 40, 40), 1, Qt::DashLine));
    c.chart->addSeries(c.cursor);
    c.cursor->attachAxis(c.x);
    c.cursor->attachAxis(c.y);
    c.chart->legend()->markers(c.cursor).value(0)->setVisible(false);
    c.view = new QChartView(c.chart, grid_);
    c.view->setRenderHint(QPainter::Antialiasing);
    c.view->setMinimumSize(160, 150);
    charts_.push_back(c);
}

void PlotsDock::refresh() {
    if (data_.update(controller_.cache())) redrawSeries();
    moveCursor();
}

QList<QPointF> PlotsDock::points(PlotData::Quantity q) const {
    return series_[q] ? series_[q]->points() : QList<QPointF>();
}

void PlotsDock::redrawSeries() {
    const int n = data_.size();
    const int stride = std::max(1, (n + kMaxPoints - 1) / kMaxPoints);
    for (Chart& c : charts_) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (PlotData::Quantity q : c.quantities) {
            QList<QPointF> points;
            points.reserve(n / stride + 2);
            for (int r = 0; r < n; r += stride) points.append({data_.time(r), data_.value(r, q)});
            if (n > 0 && (n - 1) % stride != 0)
                points.append({data_.time(n - 1), data_.value(n - 1, q)});
            for (const QPointF& p : points) {
                lo = std::min(lo, p.y());
                hi = std::max(hi, p.y());
            }
            series_[q]->replace(points);
        }
        if (!(lo <= hi)) lo = 0, hi = 1;
        if (lo >= 0) lo = 0;  // counts, rates and strains from zero
        const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1e-9, 0.05 * std::abs(hi) + 0.5);
        c.y->setRange(lo == 0 ? 0 : lo - pad, hi + pad);
        const double t0 = n ? data_.time(0) : 0, t1 = n ? data_.time(n - 1) : 1;
        c.x->setRange(t0, t1 > t0 ? t1 : t0 + 1e-3);
    }
    cursorRow_ = -2;  // the values in the titles are read again
}

void PlotsDock::moveCursor() {
    const int frame = controller_.cursor();
    const int row = frame < 0 ? data_.size() - 1 : std::min(frame, data_.size() - 1);
    if (row == cursorRow_) return;
    cursorRow_ = row;
    cursorTime_ = row >= 0 ? data_.time(row) : 0.0;
    for (Chart& c : charts_) {
        c.cursor->replace(QList<QPointF>{{cursorTime_, c.y->min()}, {cursorTime_, c.y->max()}});
        QStringList values;
        if (row >= 0)
            for (PlotData::Quantity q : c.quantities)
                values << QString::number(data_.value(row, q), 'g', 4);
        c.chart->setTitle(values.isEmpty() ? c.title
                                           : QString("%1: %2").arg(c.title, values.join(" / ")));
    }
}

bool PlotsDock::exportCsv(const QString& path, QString* error) {
    refresh();
    return data_.writeCsv(path, error);
}

bool PlotsDock::exportPng(const QString& path) {
    refresh();
    return grid_->grab().save(path, "PNG");
}

void PlotsDock::exportCsvDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Export Plots as CSV"), "plots.csv",
                                                tr("CSV files (*.csv)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(".csv", Qt::CaseInsensitive)) path += ".csv";
    QString error;
    if (!exportCsv(path, &error)) QMessageBox::warning(this, tr("Export CSV"), error);
}

void PlotsDock::exportPngDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Export Plots as PNG"), "plots.png",
                                                tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(".png", Qt::CaseInsensitive)) path += ".png";
    if (!exportPng(path))
        QMessageBox::warning(this, tr("Export PNG"), tr("Cannot write %1.").arg(path));
}

}  // namespace weft::editor

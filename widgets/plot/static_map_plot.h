#pragma once

#include <QString>
#include <QWidget>
#include <array>
#include <vector>

#include "common/result.h"
#include "plant/static_map.h"

class QCustomPlot;
class QCPGraph;

namespace airmotor {

/// A named band of the output axis, e.g. the low-speed region 0..380 rev/min.
struct OutputRegion {
  QString name;
  double from = 0.0;
  double to = 0.0;
};

/// One labelled sweep of StaticMapPlot::setSweeps(), e.g. a model's or a plant's.
struct StaticMapSweep {
  QString name;  ///< its legend entry ("model arx", "plant sim:low")
  std::vector<StaticMapPoint> points;
};

/// Steady output against command from static-map sweeps: the rising and the falling sweep as
/// two curves (hysteresis shows as the gap between them), over shaded operating regions, or
/// several labelled sweeps side by side. Axes name the quantities and units; the context menu
/// exports PNG, PDF or SVG.
class StaticMapPlot : public QWidget {
  Q_OBJECT

 public:
  explicit StaticMapPlot(QWidget* parent = nullptr);

  /// Shows one sweep against |u| (the simulator's command magnitude), the rising curve named
  /// "Command increasing" and the falling one "Command decreasing", both axes from zero;
  /// `inputLabel`/`outputLabel` are the axis labels with units.
  void setMap(const std::vector<StaticMapPoint>& points, const QString& inputLabel,
              const QString& outputLabel, const std::vector<OutputRegion>& regions = {});
  /// Shows the sweeps against the signed command u, each in a colour of its own with a legend
  /// entry of its name: the rising curve solid with circles, the falling one dashed with
  /// triangles, as two grey key entries ("Command increasing", "Command decreasing") explain;
  /// the legend sits above the axes. The axes fit the points with a 5 % margin.
  void setSweeps(const std::vector<StaticMapSweep>& sweeps, const QString& inputLabel,
                 const QString& outputLabel);

  QCustomPlot* customPlot() const { return plot_; }
  /// The curves of the first sweep (setMap()'s); null after setSweeps() with no sweep.
  QCPGraph* risingGraph() const { return sweepGraph(0, true); }
  QCPGraph* fallingGraph() const { return sweepGraph(0, false); }
  /// The sweeps shown and the rising or falling curve of sweep `sweep` (null out of range).
  int sweepCount() const { return int(sweeps_.size()); }
  QCPGraph* sweepGraph(int sweep, bool rising) const;
  Status exportTo(const QString& path, int width = 0, int height = 0) const;

 private:
  void showContextMenu(const QPoint& pos);
  QCPGraph* addCurve(const QString& name, const QColor& colour, bool rising);
  // The legend in a row above the axes, `columns` entries wide, or inside them at the top left
  // (one column: `columns` 0).
  void placeLegend(bool above, int columns);

  QCustomPlot* plot_;
  std::vector<std::array<QCPGraph*, 2>> sweeps_;  // rising, falling
};

}  // namespace airmotor

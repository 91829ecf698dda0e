#pragma once

#include <QString>
#include <QWidget>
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

/// Steady output against command from a static-map sweep: the rising and the falling sweep as
/// two curves (hysteresis shows as the gap between them) over shaded operating regions. Axes
/// name the quantities and units; the context menu exports PNG, PDF or SVG.
class StaticMapPlot : public QWidget {
  Q_OBJECT

 public:
  explicit StaticMapPlot(QWidget* parent = nullptr);

  /// Shows the points; `inputLabel`/`outputLabel` are the axis labels with units.
  void setMap(const std::vector<StaticMapPoint>& points, const QString& inputLabel,
              const QString& outputLabel, const std::vector<OutputRegion>& regions = {});

  QCustomPlot* customPlot() const { return plot_; }
  QCPGraph* risingGraph() const { return rising_; }
  QCPGraph* fallingGraph() const { return falling_; }
  Status exportTo(const QString& path, int width = 0, int height = 0) const;

 private:
  void showContextMenu(const QPoint& pos);

  QCustomPlot* plot_;
  QCPGraph* rising_;
  QCPGraph* falling_;
};

}  // namespace airmotor

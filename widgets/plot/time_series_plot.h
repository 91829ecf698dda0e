#pragma once

#include <QList>
#include <QString>
#include <QWidget>

#include "common/result.h"
#include "signal/time_series.h"

class QCustomPlot;
class QCPGraph;
class QCPAxisRect;
class QCPRange;

namespace airmotor {

/// A plot of one TimeSeries: the outputs in an upper panel and the inputs in a lower one, over a
/// shared time axis in seconds; each panel's value axis names its channels and units, and each
/// has a legend. Mouse wheel zooms, dragging pans, a double-click resets the view; the context
/// menu resets the view or exports the plot as PNG, PDF or SVG.
class TimeSeriesPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TimeSeriesPlot(QWidget* parent = nullptr);

  /// Replaces what is shown by the channels of `series`; `title` (e.g. the file name) is drawn
  /// above the panels when not empty.
  void setSeries(const TimeSeries& series, const QString& title = {});
  /// Replaces the data of the graphs in place when `series` has the same channels as what is
  /// shown (a live record growing), else does setSeries(series, title). The time axis then spans
  /// [0, timeSpan] when timeSpan > 0 (the run's planned duration), else the data; value axes
  /// follow the data.
  void updateSeries(const TimeSeries& series, const QString& title = {}, double timeSpan = 0.0);
  /// Removes every panel and graph.
  void clear();

  /// The underlying QCustomPlot (for tests and exports).
  QCustomPlot* customPlot() const { return plot_; }
  /// The graph showing the channel with this name, or nullptr.
  QCPGraph* graph(const QString& channelName) const;
  /// Number of graphs, one per channel shown.
  int graphCount() const;
  /// Number of panels (axis rects): 0, 1 or 2.
  int panelCount() const;

  /// Fits all axes to the data.
  void resetView();
  /// Exports as plot_export.h's exportPlot does.
  Status exportTo(const QString& path, int width = 0, int height = 0) const;

 private:
  QCPAxisRect* addPanel(const std::vector<Channel>& channels, const QString& role,
                        const Eigen::VectorXd& time, int& colorIndex);
  void showContextMenu(const QPoint& pos);
  bool showsChannelsOf(const TimeSeries& series) const;
  /// Fits the value axes to the data and the time axis to `time` (the data when empty); one
  /// replot.
  void fitAxes(const QCPRange& time);

  QCustomPlot* plot_;
};

/// "name (unit)" or "name" when the unit is empty.
QString channelLabel(const Channel& channel);

}  // namespace airmotor

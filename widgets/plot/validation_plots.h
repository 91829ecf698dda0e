#pragma once
// The plots of model validation: measured output against predictions over a record with the
// estimation/test split marked, and one residual correlation test as a stem plot with its 95 %
// band shaded and the verdict in the title.

#include <QString>
#include <QWidget>
#include <vector>

#include "validate/correlation.h"

class QCustomPlot;
class QCPItemStraightLine;
class QCPItemText;
class QPoint;

namespace airmotor {

/// Lines over a common time axis (s): the first is the measured output (black), the others
/// predictions; a dashed vertical line marks where the test part starts. Legend, zoom/pan,
/// double-click resets, context menu exports PNG/PDF/SVG.
class OverlayPlot : public QWidget {
  Q_OBJECT

 public:
  struct Line {
    QString name;
    std::vector<double> t;
    std::vector<double> values;
  };

  explicit OverlayPlot(QWidget* parent = nullptr);
  /// Replaces the lines; `yLabel` names the quantity with its unit, `splitTime` (s) is where the
  /// test part starts (NaN: no marker).
  void setLines(const std::vector<Line>& lines, const QString& title, const QString& yLabel,
                double splitTime);
  void clear();
  int lineCount() const;
  /// Points of line i (0 = measured).
  int pointCount(int line) const;
  QCustomPlot* customPlot() const { return plot_; }

 private:
  void showContextMenu(const QPoint& pos);
  QCustomPlot* plot_;
  QCPItemStraightLine* split_;
  QCPItemText* splitLabel_;
};

/// One correlation test: a stem per lag, the band +-b shaded, the lags outside drawn in red,
/// and "PASS" / "FAIL" / "n/a" in the title with the number of lags outside; a test failed
/// whatever its values (CorrelationTest::failedBecause) shows "FAIL" and the reason as tooltip.
class CorrelationPlot : public QWidget {
  Q_OBJECT

 public:
  explicit CorrelationPlot(QWidget* parent = nullptr);
  void setTest(const CorrelationTest& test, const QString& subtitle = {});
  void clear();
  /// Stems shown (one per lag); 0 when cleared.
  int stemCount() const;
  /// The badge in the title: "PASS", "FAIL", "n/a" or "" when cleared.
  QString verdict() const { return verdict_; }
  QCustomPlot* customPlot() const { return plot_; }

  /// The symbol of a test as the study writes it: "phi_ee(tau)", ...
  static QString testLabel(CorrelationKind kind);

 private:
  void showContextMenu(const QPoint& pos);
  QCustomPlot* plot_;
  QString verdict_;
};

}  // namespace airmotor

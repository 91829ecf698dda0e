#pragma once
// The plots of model validation: measured output against predictions over a record with the
// estimation/test split marked, one residual correlation test as a stem plot with its 95 %
// band shaded and the verdict in the title, and the fit against the prediction horizon (issue
// 22, item 6).

#include <QString>
#include <QWidget>
#include <utility>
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

/// Fit (%) against the prediction horizon in samples, on a logarithmic axis, the free run at its
/// right end (tick "free run"). A curve per model and part: the test part solid, the estimation
/// part dashed, a model's two in one colour. A horizon whose prediction diverged or failed has
/// no point (a gap). Legend, zoom/pan, double-click resets, context menu exports PNG/PDF/SVG.
class HorizonPlot : public QWidget {
  Q_OBJECT

 public:
  struct Curve {
    QString name;                    ///< the legend's text
    int model = 0;                   ///< the colour: curves of one model share it
    bool test = true;                ///< solid (test part) or dashed (estimation part)
    std::vector<int> horizons;       ///< samples ahead, 0 for the free run (validate/prediction.h)
    std::vector<double> fitPercent;  ///< NaN where there is no prediction
  };

  explicit HorizonPlot(QWidget* parent = nullptr);
  void setCurves(const std::vector<Curve>& curves, const QString& title);
  void clear();
  int curveCount() const;
  /// The points of curve i, as (x on the plot's axis, fit %); x of the free run is past the
  /// largest horizon.
  std::vector<std::pair<double, double>> points(int curve) const;
  QCustomPlot* customPlot() const { return plot_; }

 private:
  void showContextMenu(const QPoint& pos);
  QCustomPlot* plot_;
};

}  // namespace airmotor

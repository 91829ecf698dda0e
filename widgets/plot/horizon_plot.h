#pragma once
// Error against prediction horizon (issue 22, item 6): how a model's fit falls from one step
// ahead to the free run, one curve per model and part.

#include <QString>
#include <QWidget>
#include <vector>

class QCustomPlot;
class QPoint;

namespace airmotor {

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

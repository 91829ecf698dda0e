#pragma once
// The step response of a PI loop as the study's Fig. 17-18 show it, for any number of runs.

#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <span>
#include <vector>

#include "common/result.h"
#include "plant/plant.h"
#include "plot/plot_export.h"

class QCustomPlot;
class QCPGraph;
class QCPItemRect;
class QCPItemText;
class QCPRange;
class QPoint;

namespace airmotor {

/// Two stacked plots over a shared time axis (s): above, the measured output (solid) and the
/// setpoint (dashed); below, the applied control signal u (solid), the controller's output before
/// the limit stage (dotted, optional), the limits (dash-dot) and the time in saturation (shaded).
/// Holds any number of runs, each in a colour of its own with its name in the upper legend: at
/// most one live run, which grows sample by sample (appending is cheap; while it runs the time
/// axis spans its planned duration), and the kept runs overlaid. A run under a gain schedule
/// also marks, behind the upper plot's traces, which region was in force: a shaded band per
/// stretch of one region, its name at the band's top and a legend entry per region (the newest
/// such run's; the older ones' bands are hidden). Wheel zooms, dragging pans (the view then stops
/// following the live run), a double-click resets it; the context menu toggles the unlimited
/// output and exports PNG, PDF or SVG.
class StepResponsePlot : public QWidget {
  Q_OBJECT

 public:
  /// One sample of a loop: time (s), setpoint r and measurement y (output units), applied u and
  /// the controller's request uUnsat (input units), and the gain schedule's region in force (an
  /// index into the run's region names; -1 without a schedule).
  struct Sample {
    double t = 0.0;
    double r = 0.0;
    double y = 0.0;
    double u = 0.0;
    double uUnsat = 0.0;
    int region = -1;
  };
  /// A stretch of samples under one region of a gain schedule: from the first sample's time to
  /// the last one's plus a sample (s), and the region's index.
  struct RegionBand {
    double from = 0.0;
    double to = 0.0;
    int region = 0;
  };

  explicit StepResponsePlot(QWidget* parent = nullptr);
  ~StepResponsePlot() override;

  /// The plant's input and output: the value axes' titles and units ("Speed (rev/min)",
  /// "Control signal (counts)").
  void setSignals(const SignalInfo& input, const SignalInfo& output);
  QString outputAxisLabel() const;
  QString inputAxisLabel() const;

  /// Starts a live run named `name` (its legend entry); returns its index. `duration` (s) is the
  /// planned length, which the time axis spans while it runs; [uMin, uMax] is its limit stage's
  /// range in input units (an infinite end draws no line). `regions` names a gain schedule's
  /// regions (empty: none), which the samples' `region` indexes. A live run still open is kept
  /// first.
  int beginRun(const QString& name, double duration, double uMin, double uMax,
               const QStringList& regions = {});
  /// Appends samples (in time order) to the live run and redraws; nothing without a live run.
  void appendSamples(std::span<const Sample> samples);
  /// The live run ends and is kept under `name` (empty: its name so far).
  void finishRun(const QString& name = {});
  /// The live run ends and stays only as the preview does (setPreview): kept last until the
  /// next run begins, clearRuns() or clearPreview() (a relay test's oscillation, which is not a
  /// run of the loop). `name` as for finishRun().
  void finishRunAsPreview(const QString& name = {});
  /// Drops the live run (one that recorded nothing worth keeping).
  void discardLiveRun();
  /// Removes every run (and the preview).
  void clearRuns();
  /// Shows what gains would do before they are applied: `samples` as a run named `name`, its
  /// output dashed, kept last (run index runCount() - 1 while shown) and replacing an earlier
  /// preview. beginRun(), clearRuns() and clearPreview() remove it. Nothing while a run is live.
  void setPreview(const QString& name, std::span<const Sample> samples, double uMin, double uMax);
  void clearPreview();
  bool hasPreview() const { return preview_; }

  int runCount() const { return int(runs_.size()); }
  bool hasLiveRun() const { return live_; }
  QString runName(int run) const;
  QColor runColour(int run) const;
  /// Samples of run `run` (0 for an unknown index).
  int pointCount(int run) const;
  /// The run's graphs: measured output, setpoint, applied u, u before the limit, and the lower
  /// and upper limit lines (nullptr for an infinite limit or an unknown run).
  QCPGraph* outputGraph(int run) const;
  QCPGraph* setpointGraph(int run) const;
  QCPGraph* controlGraph(int run) const;
  QCPGraph* unlimitedGraph(int run) const;
  QCPGraph* lowerLimitGraph(int run) const;
  QCPGraph* upperLimitGraph(int run) const;
  /// The region names beginRun() was given for run `run`, and the bands of its regions in time
  /// order (empty for an unknown run or one without a schedule).
  QStringList regionNames(int run) const;
  std::vector<RegionBand> regionBands(int run) const;
  /// Whether run `run`'s region bands are drawn (only the newest run with regions has them
  /// shown, with their legend entries).
  bool showsRegions(int run) const;
  /// Shaded intervals where the limit stage changed u, and their total length in s.
  int saturationBandCount(int run) const;
  double saturatedTime(int run) const;
  /// Graphs in both plots together (six per run with finite limits).
  int graphCount() const;
  /// The texts of the legend entries, the upper plot's first.
  QStringList legendNames() const;

  /// Whether the dotted controller output before the limit is drawn (default on).
  void setShowUnlimited(bool show);
  bool showsUnlimited() const { return showUnlimited_; }

  QCustomPlot* outputPlot() const { return top_; }
  QCustomPlot* controlPlot() const { return bottom_; }

  /// Fits the axes to every run (the live one's planned duration included) and follows the live
  /// run again.
  void resetView();
  /// Writes both plots, stacked, to `path` as .png, .pdf or .svg (by its suffix); width/height 0
  /// = the widget's size; a PNG is rendered at `dpi` (as exportPlot, plot_export.h). Fails
  /// naming the file when the format is unknown, the dpi out of range or it cannot be written.
  Status exportTo(const QString& path, int width = 0, int height = 0, double dpi = 96.0) const;
  /// What draws both plots, stacked, into an export's size (plot_export.h); each plot's legend
  /// wraps for that width. The plots on screen are laid out again afterwards.
  FigurePainter figurePainter() const;
  /// The size exportTo uses for width/height 0: the widget's, at least 320 x 280.
  QSize exportSize() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Band {
    QCPItemRect* rect;
    double from;
    double to;
  };
  struct RegionMark {
    QCPItemRect* rect;
    QCPItemText* label;
    RegionBand band;
  };
  struct Run {
    QString name;
    QStringList regions;
    std::vector<RegionMark> marks;
    QColor colour;
    double duration = 0.0;
    QCPGraph* y = nullptr;
    QCPGraph* r = nullptr;
    QCPGraph* u = nullptr;
    QCPGraph* uUnsat = nullptr;
    QCPGraph* lower = nullptr;
    QCPGraph* upper = nullptr;
    std::vector<Band> bands;
    bool saturated = false;  // at the last sample
    double tEnd = 0.0, ts = 0.0;
    double yMin, yMax, uMin, uMax, wMin, wMax;  // running ranges (y and r; u; u before the limit)
  };

  const Run* run(int index) const;
  void extendLimits(Run& run);
  void addRegionSample(Run& run, int region, double from, double to);
  /// The newest run with regions, or -1.
  int regionRun() const;
  void showRegionsOfNewest();
  void placeRegionLabels();
  void removeLastRun();
  void rebuildLegends();
  void fitAxes();
  void replotBoth();
  void showContextMenu(QCustomPlot* plot, const QPoint& pos);

  QCustomPlot* top_;
  QCustomPlot* bottom_;
  std::vector<Run> runs_;
  bool live_ = false;
  bool preview_ = false;  // the last run is a preview
  bool follow_ = true;
  bool showUnlimited_ = true;
  int nextColour_ = 0;
  SignalInfo input_;
  SignalInfo output_;
};

}  // namespace airmotor

#pragma once

#include <QDialog>
#include <atomic>
#include <memory>
#include <vector>

#include "jobs/job.h"
#include "plant/static_map.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace airmotor {

class StaticMapPlot;

/// Tools > Static map: sweeps the command of the simulated air motor slowly up and down and
/// plots steady speed against |command| -- the dead zone, the three speed regions and the
/// hysteresis, the plot a lab starts with. The sweep runs on a job of its own (jobs/job.h).
class StaticMapDialog : public QDialog {
  Q_OBJECT

 public:
  explicit StaticMapDialog(QWidget* parent = nullptr);
  ~StaticMapDialog() override;

  /// Starts a sweep with the dialog's settings; false (reason in statusText()) on bad settings.
  bool run();
  void stop();
  bool isRunning() const { return running_; }
  void setSweep(const StaticMapOptions& options);
  /// Offers another simulator, a preset file's spec ("sim:FILE.json", an exercise student's
  /// motor), under `label`, and selects it.
  void addPlant(const QString& spec, const QString& label);
  const std::vector<StaticMapPoint>& points() const { return points_; }
  StaticMapPlot* plot() const { return plot_; }
  QString statusText() const;

 signals:
  void sweepFinished();

 private:
  void finish(Result<std::vector<StaticMapPoint>> result);

  QComboBox* plant_;
  QComboBox* direction_;
  QDoubleSpinBox* from_;
  QDoubleSpinBox* to_;
  QSpinBox* levels_;
  QDoubleSpinBox* settle_;
  QDoubleSpinBox* average_;
  QPushButton* run_;
  QPushButton* stop_;
  QProgressBar* progress_;
  QLabel* status_;
  StaticMapPlot* plot_;
  std::vector<StaticMapPoint> points_;
  bool running_ = false;
  std::shared_ptr<Result<std::vector<StaticMapPoint>>> result_;  ///< posted by the sweep's job
  Job job_;  // last: destroyed (stopped and waited for) before the widgets its deliveries use
};

}  // namespace airmotor

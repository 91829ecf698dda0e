#pragma once

#include <QJsonObject>
#include <QWidget>

#include "io/plant_spec.h"
#include "plant/sample_loop.h"
#include "signal/time_series.h"

class QCheckBox;
class QComboBox;
class QDialog;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace airmotor {

class ExcitationDesigner;
class HardwarePanel;
class LoopJob;

/// The Acquisition dock: pick a plant (the simulated air motor at a preset, or "Hardware...": a
/// rig behind a backend URI, see HardwarePanel), design the excitation, set sample time and
/// duration, and run it paced in real time or as fast as possible. The run happens on a LoopJob
/// thread; the dock reports the growing record at a bounded rate (`liveRecord`) and, at the end,
/// the whole record
/// (`recordFinished`), which is also on disk from the first sample on. Hardware runs are always
/// paced; their counters (samples, dropped, overruns, timeouts, retries, latency) follow the
/// live plot, and a lost device ends the run with its message, the samples so far kept.
class AcquisitionDock : public QWidget {
  Q_OBJECT

 public:
  explicit AcquisitionDock(QWidget* parent = nullptr);
  ~AcquisitionDock() override;

  /// Starts a run with the current settings; false (and the reason in statusText()) when the
  /// plant cannot be opened, the excitation is invalid or the record file cannot be created.
  bool start();
  void stop();
  bool isRunning() const;

  /// Settings, for tests and for restoring a session.
  void setPlant(const QString& spec);
  /// The spec of the Hardware... choice (setPlant(hardwareSpec()) selects it).
  static QString hardwareSpec();
  bool isHardware() const;
  HardwarePanel* hardwarePanel() const { return hardware_; }
  /// Adds a plant spec (e.g. "sim:/path/preset.json") to the choices and selects it; false and
  /// the reason in statusText() when the spec does not describe a plant.
  bool addPlant(const QString& spec);
  /// Opens the parameter editor for the current plant (the Parameters... button).
  void editParameters();
  QString plant() const;
  void setTiming(double ts, double duration, bool realtime);
  /// The simulator's seed (its noise and supply fluctuation).
  void setSeed(int seed);
  ExcitationDesigner* excitationDesigner() const { return designer_; }
  QString statusText() const;
  /// The dock's settings for a project file (issue 23): the plant, sample time, duration, pacing,
  /// the simulator's seed and the excitation (docs/formats.md); applySettingsJson() takes what
  /// it finds of them (a plant no longer available, or a malformed value, is left as it is).
  QJsonObject settingsJson() const;
  void applySettingsJson(const QJsonObject& o);
  /// Folder where records are written as they arrive (default: the user's data folder).
  void setRecordFolder(const QString& folder);
  /// A project file to record into instead (each run a new data set, committed every 0.1 s);
  /// empty: CSV files in the record folder.
  void setProjectFile(const QString& path);
  /// The last run's record: its data set name in the project, or its CSV file's name.
  const QString& recordName() const { return recordName_; }

 signals:
  /// A run started recording into `path`: a new CSV file in the record folder, or the project
  /// file.
  void recordStarted(const QString& path);
  /// The record so far, at most ~20 times a second while running; `duration` is the planned one.
  void liveRecord(const airmotor::TimeSeries& record, double duration);
  /// The run ended (completed, stopped or failed): every sample, and the file that holds them.
  void recordFinished(const airmotor::TimeSeries& record, const QString& path,
                      const QString& message);

 private:
  void plantChanged();
  void updateExcitationSummary();
  void finished(const TimeSeries& record, const SampleLoopSummary& summary);
  void setRunning(bool running);
  QString newRecordPath() const;
  QString projectFile_;
  QString recordName_;

  QComboBox* plant_;
  QLabel* excitation_;
  QPushButton* design_;
  QPushButton* parameters_;
  QDoubleSpinBox* ts_;
  QDoubleSpinBox* duration_;
  QCheckBox* realtime_;
  QSpinBox* seed_;
  QPushButton* start_;
  QPushButton* stop_;
  QProgressBar* progress_;
  QLabel* status_;
  HardwarePanel* hardware_;
  QDialog* designerDialog_;
  ExcitationDesigner* designer_;
  LoopJob* job_;
  QString recordFolder_;
  std::vector<PlantPreset> presets_;
};

}  // namespace airmotor

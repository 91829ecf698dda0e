#pragma once

#include <QGroupBox>
#include <QString>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>

#include "common/result.h"
#include "control/closed_loop.h"
#include "control/tuning.h"
#include "jobs/job.h"
#include "plant/plant.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace airmotor {

/// The Control dock's "Tuning" group: a method (SIMC or ITAE), one button that suggests PI gains
/// and cancels while they are being worked out, the suggestion in words, and Apply. The tuning
/// runs on a worker thread (suggestPiGains with a stop token); the panel reads what it tunes for
/// from its owner through a SetupSource when Suggest is pressed, and hands the gains back through
/// gainsApplied().
class ControlTuningPanel : public QGroupBox {
  Q_OBJECT

 public:
  /// Opens a fresh plant, reset with `seed`; called on a worker thread.
  using PlantFactory = std::function<Result<std::unique_ptr<Plant>>(std::uint64_t seed)>;

  /// The loop to tune for, as its owner's settings stand.
  struct Setup {
    PlantFactory open;                      ///< empty: no plant is chosen
    QString plant;                          ///< the plant's label, for the texts
    SignalInfo input, output;               ///< its signals (their units label the suggestion)
    Result<InputRange> limits = Error{""};  ///< the limit stage, or why the limit is invalid
    double setpoint = 0.0;                  ///< output units
    double duration = 0.0;                  ///< s, of each simulation
    AntiWindup antiWindup = AntiWindup::None;
    double tt = 0.0;  ///< back-calculation tracking time, s; 0 = Ti / 2
    std::uint64_t seed = 0;
  };
  /// Called on the GUI thread when Suggest is pressed and again when the suggestion is in (for
  /// the units of the plant chosen then).
  using SetupSource = std::function<Setup()>;

  explicit ControlTuningPanel(SetupSource source, QWidget* parent = nullptr);
  /// Stops a tuning and waits for it.
  ~ControlTuningPanel() override;

  /// Suggests gains by `method` for the loop the source describes, on a worker thread;
  /// suggestionFinished follows. False, with the reason shown and sent by refused(), when a
  /// suggestion is being worked out, no plant is chosen or the limit is invalid.
  bool suggestGains(TuningMethod method);
  /// Asks the tuning to stop; suggestionFinished(false) follows. Never blocks.
  void cancelSuggestion();
  bool isSuggesting() const { return tuning_.isRunning(); }
  /// The last successful suggestion.
  const std::optional<TuningResult>& suggestion() const { return suggestion_; }
  /// Emits gainsApplied with the suggested gains (nothing without a suggestion).
  void applySuggestion();

 signals:
  /// Apply was pressed (or applySuggestion() called): Kp and Ki to use.
  void gainsApplied(double kp, double ki);
  void suggestionFinished(bool succeeded);
  /// suggestGains() refused to start, for this reason.
  void refused(const QString& reason);

 private:
  void finishSuggestion();

  SetupSource source_;
  QComboBox* method_;
  QPushButton* suggest_;
  QLabel* suggestionText_;
  QPushButton* apply_;

  std::optional<TuningResult> suggestion_;
  QString inputUnit_, outputUnit_;                 // of the plant being tuned, kept from the start
  std::shared_ptr<Result<TuningResult>> outcome_;  ///< posted by the tuning's job
  Job tuning_;  // last: destroyed (stopped and waited for) before what its delivery uses
};

}  // namespace airmotor

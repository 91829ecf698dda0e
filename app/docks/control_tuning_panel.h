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
class QSlider;
class QTimer;

namespace airmotor {

/// The Control dock's "Tuning" group: a method (SIMC or ITAE), one button that suggests PI gains
/// and cancels while they are being worked out, the suggestion in words, a preview of what the
/// gains would do before they are applied (issue 23, as MATLAB's PID Tuner: their step on the
/// plant itself with the margins on the FOPDT, predicted overshoot and settling, and warnings),
/// a robust-to-fast slider (SIMC's closed-loop time constant tauC from 8 theta to theta / 4;
/// the middle is the suggestion itself), and Apply, which applies the gains previewed. The
/// tuning and every preview run on a worker thread (with a stop token); the panel reads what it
/// tunes for from its owner through a SetupSource when Suggest is pressed, hands the preview to
/// it through previewReady() and the gains through gainsApplied().
class ControlTuningPanel : public QGroupBox {
  Q_OBJECT

 public:
  /// Opens a fresh plant, reset with `seed`; called on a worker thread.
  using PlantFactory = std::function<Result<std::unique_ptr<Plant>>(std::uint64_t seed)>;

  /// The loop to tune for, as its owner's settings stand.
  struct Setup {
    PlantFactory open;                      ///< empty: no plant is chosen
    QString plant;                          ///< the plant's label, for the texts
    QString key;                            ///< its key ("sim:low", a model's name), for files
    double ts = 0.0;                        ///< its sample time, s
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
  /// Emits gainsApplied with the gains previewed (the suggestion's, or the slider's; nothing
  /// without a suggestion).
  void applySuggestion();
  /// The slider: 0 the suggestion itself; otherwise SIMC with tauC = theta 2^(-position / 2),
  /// from kRobust (tauC = 8 theta, slow and robust) to kFast (theta / 4). A new preview follows.
  static constexpr int kRobust = -6;
  static constexpr int kFast = 4;
  void setResponsePosition(int position);
  int responsePosition() const;
  /// The gains the preview shows and Apply applies (those of the suggestion until the slider
  /// moves); empty without a suggestion.
  std::optional<PiGains> previewGains() const;
  /// The last preview, when it is for previewGains(); empty while one is being worked out.
  const std::optional<GainPreview>& preview() const { return preview_; }
  /// The preview's text (metrics, margins, warnings), as shown.
  QString previewText() const;

 signals:
  /// Apply was pressed (or applySuggestion() called): Kp and Ki to use.
  void gainsApplied(double kp, double ki);
  void suggestionFinished(bool succeeded);
  /// A preview is in: its step from rest, named for the legend, with its limit stage's range.
  void previewReady(const QString& name, const ClosedLoopRun& run, double uMin, double uMax);
  /// The preview is gone (a new suggestion is being worked out, or it failed).
  void previewCleared();
  /// suggestGains() refused to start, for this reason.
  void refused(const QString& reason);

 private:
  void finishSuggestion();
  void finishPreview();
  void startPreview();
  void showPreview();

  SetupSource source_;
  QComboBox* method_;
  QPushButton* suggest_;
  QLabel* suggestionText_;
  QPushButton* apply_;
  QSlider* response_;
  QLabel* responseText_;
  QLabel* previewText_;
  QTimer* previewTimer_;  // starts a preview once the slider rests

  std::optional<TuningResult> suggestion_;
  std::optional<GainPreview> preview_;
  std::function<Result<std::unique_ptr<Plant>>()> makePlant_;  // of the suggestion
  TuningRequest request_;                                      // of the suggestion
  QString plantName_;
  bool previewing_ = false;         // the job works out a preview (not a suggestion)
  bool previewPending_ = false;     // the slider moved while a preview was being worked out
  QString inputUnit_, outputUnit_;  // of the plant being tuned, kept from the start
  std::shared_ptr<Result<TuningResult>> outcome_;        ///< posted by the tuning's job
  std::shared_ptr<Result<GainPreview>> previewOutcome_;  ///< posted by the job with either
  Job tuning_;  // last: destroyed (stopped and waited for) before what its delivery uses
};

}  // namespace airmotor

#pragma once
// The Control dock's "Relay test" group (issue 25): Astrom and Hagglund's relay auto-tuning on a
// worker thread, its oscillation handed to the dock's plot as it happens, and its result.

#include <QGroupBox>
#include <QString>
#include <mutex>
#include <optional>
#include <vector>

#include "common/result.h"
#include "control/relay.h"
#include "docks/control_tuning_panel.h"
#include "jobs/job.h"
#include "plant/plant.h"
#include "plot/step_response_plot.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace airmotor {

/// The "Relay test" group: a rule (Ziegler-Nichols, Tyreus-Luyben, SIMC), the relay's amplitude
/// and hysteresis (auto by default) and the cycles to measure, one button that runs the test
/// (runRelayTest, control/relay.h) on the owner's plant at its setpoint within its limit and
/// cancels it while it runs, the result (Ku, Pu, the FOPDT they imply and the rule's gains) in
/// words, and Apply, which hands the gains to the owner. The test runs on a worker thread as
/// fast as the plant computes, so never on the rig; its samples (t, r, y, u) come back to the GUI
/// thread under a lock, at most 20 batches a second (samplesArrived).
class ControlRelayPanel : public QGroupBox {
  Q_OBJECT

 public:
  using Setup = ControlTuningPanel::Setup;
  using SetupSource = ControlTuningPanel::SetupSource;

  /// `source` is asked, on the GUI thread, what to test when the test is started.
  explicit ControlRelayPanel(SetupSource source, QWidget* parent = nullptr);
  /// Stops a test and waits for it.
  ~ControlRelayPanel() override;

  /// Starts a relay test with the panel's settings on the source's plant, setpoint, limit and
  /// seed; testStarted follows at once, testFinished when it ends. False (reason shown and sent
  /// by refused()) while a test or a loop runs, on the rig, without a plant or with an invalid
  /// limit.
  bool startTest();
  /// Asks the test to stop; testFinished(false, ...) follows. Never blocks.
  void cancelTest();
  bool isTesting() const { return job_.isRunning(); }
  /// The last test that succeeded (cleared when one starts).
  const std::optional<RelayResult>& result() const { return result_; }
  /// Its gains by the chosen rule; empty without a result.
  std::optional<PiGains> gains() const;
  /// Emits gainsApplied with gains() (nothing without a result).
  void applyGains();

  /// The settings: the rule; the relay's amplitude d (input units, 0 = 10 % of the limit's
  /// span), its hysteresis (output units, NaN = 3 noise deviations) and the periods measured.
  void setRule(RelayRule rule);
  RelayRule rule() const;
  void setAmplitude(double d);
  void setHysteresis(double eps);
  void setCycles(int cycles);
  /// The owner's plant's units, for the fields and the result.
  void setUnits(const SignalInfo& input, const SignalInfo& output);
  /// Whether the owner's plant can take a relay test (not the rig: the test runs as fast as the
  /// plant computes); the button is disabled with `reason` as its tooltip when it cannot.
  void setAvailable(bool available, const QString& reason = {});
  /// A loop run of the owner's is going (its plot is the run's): no test meanwhile.
  void setLoopRunning(bool running);
  /// The result in words, as shown.
  QString resultText() const;
  QPushButton* testButton() const { return test_; }

 signals:
  /// A test started: the plot's live run with the limit stage's range [uMin, uMax] (input
  /// units) for at most `duration` s (its holds and the longest relay).
  void testStarted(double uMin, double uMax, double duration);
  /// Samples of the test's run since the last batch: t, r, y and u (uUnsat = u).
  void samplesArrived(const std::vector<airmotor::StepResponsePlot::Sample>& samples);
  /// The test ended: whether it measured Ku and Pu, and the name for its trace (the result, or
  /// why there is none).
  void testFinished(bool succeeded, const QString& name);
  /// Apply was pressed (or applyGains() called): Kp and Ki to use.
  void gainsApplied(double kp, double ki);
  /// startTest() refused to start, for this reason.
  void refused(const QString& reason);

 private:
  void takeSamples();
  void finishTest();
  void showResult();
  void updateButton();

  SetupSource source_;
  QComboBox* rule_;
  QDoubleSpinBox* amplitude_;
  QDoubleSpinBox* hysteresis_;
  QSpinBox* cycles_;
  QPushButton* test_;
  QPushButton* apply_;
  QLabel* summary_;

  QString unavailable_;  // why no test can run on the plant, empty when one can
  bool loopRunning_ = false;
  QString inputUnit_, outputUnit_;  // of the plant tested, kept from the start
  double ts_ = 0.0;                 // its sample time, s
  std::optional<RelayResult> result_;

  // Shared with the test's thread under mutex_.
  std::mutex mutex_;
  std::vector<StepResponsePlot::Sample> fresh_;
  std::shared_ptr<Result<RelayResult>> outcome_;  ///< posted by the test's job
  Job job_;  // last: destroyed (stopped and waited for) before what its work uses
};

}  // namespace airmotor

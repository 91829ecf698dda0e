#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <mutex>
#include <optional>

#include "common/result.h"
#include "io/backend.h"
#include "io/rig_profile.h"
#include "jobs/job.h"
#include "plant/plant.h"
#include "plant/sample_loop.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace airmotor {

/// What a hardware run has done so far, written on the loop's thread and read by the GUI.
struct HardwareCounters {
  Eigen::Index reads = 0;     ///< samples the device gave
  Eigen::Index overruns = 0;  ///< samples whose work ended after the next deadline
  BackendStats stats;         ///< the backend's, as of the last request
};

/// The counters of one run, shared between its plant (on the loop's thread) and the dock.
class HardwareMonitor {
 public:
  HardwareCounters snapshot() const;
  void update(const HardwareCounters& c);

 private:
  mutable std::mutex mutex_;
  HardwareCounters counters_;
};

/// The result of a connection check (open, one read, close), made off the GUI thread.
struct HardwareProbe {
  bool ok = false;
  double reading = 0.0;
  std::string message;
};

/// The Hardware... plant choice of the Acquisition and Control docks (DESIGN.md section 7): a
/// backend URI, an optional rig profile file (default: the virtual rig's profile for the URI's
/// scheme), a Connect/Disconnect button whose check runs on a worker thread, a status indicator
/// (disconnected / connecting... / connected with the last reading / error with its message)
/// and the counters of the running hardware loop.
///
/// The plant it makes (makePlant) opens the backend on the thread of its first sample() -- the
/// loop's -- because a backend is used on the thread that opened it, and closes it in
/// makeSafe(), which the runner calls last, on that same thread.
class HardwarePanel : public QWidget {
  Q_OBJECT

 public:
  enum class State { Disconnected, Connecting, Connected, Error };

  explicit HardwarePanel(QWidget* parent = nullptr);
  ~HardwarePanel() override;

  QString uri() const;
  void setUri(const QString& uri);
  /// A rig profile JSON file; empty for the default of the URI's scheme.
  QString profileFile() const;
  void setProfileFile(const QString& path);
  /// The rig profile the settings name: the one edited with "Edit profile..." (until another
  /// file is chosen), else read from the file, else the default for the URI's scheme.
  Result<RigProfile> profile() const;
  /// Uses `profile` for the next Connect and run (as the editor's OK does); `file` is where it
  /// was saved, empty when only in memory.
  void setEditedProfile(const RigProfile& profile, const QString& file);

  /// Checks the connection on a worker thread (open, one read, close); stateChanged follows.
  void connectRig();
  void disconnectRig();
  State state() const { return state_; }
  bool isConnected() const { return state_ == State::Connected; }
  /// The indicator's text ("connected: 123 rev/min", "error: ...").
  QString stateText() const;

  /// A plant for one run at the current URI and profile, not yet connected (see above); its
  /// counters go to monitor() from now on. Call on the GUI thread.
  Result<std::unique_ptr<Plant>> makePlant();
  std::shared_ptr<HardwareMonitor> monitor() const { return monitor_; }

  /// While a run goes the settings are locked; `recorded` counts the samples in the record.
  void setRunning(bool running);
  bool isRunning() const { return running_; }
  void showCounters(Eigen::Index recorded);
  /// The run ended: the counters with the loop's own overruns; a failure (a lost device) or a
  /// safe stop that could not be written puts the indicator to the error with its message.
  /// Returns the counters as one line, then what the safe stop did ("; the actuator was set to
  /// its safe value 0 counts").
  QString runEnded(const SampleLoopSummary& summary, Eigen::Index recorded);
  QString countersText() const;

 signals:
  void stateChanged(airmotor::HardwarePanel::State state);
  /// The user chose or typed a URI or a profile file (not setUri / setProfileFile).
  void uriEdited(const QString& uri);
  void profileFileEdited(const QString& path);

 private:
  void setState(State state, const QString& text);
  void probeFinished(const HardwareProbe& probe);
  void browseProfile();
  void editProfile();
  QString countersLine(const HardwareCounters& c, Eigen::Index recorded,
                       Eigen::Index overruns) const;

  QComboBox* uri_;
  bool running_ = false;
  QLineEdit* profile_;
  QPushButton* browse_;
  QPushButton* edit_;
  std::optional<RigProfile> edited_;  ///< from the editor; dropped when another file is chosen
  QPushButton* connect_;
  QLabel* indicator_;
  QLabel* counters_;
  State state_ = State::Disconnected;
  QString stateText_;
  QString probedUri_;
  std::string outputUnit_;
  std::shared_ptr<HardwareMonitor> monitor_;
  bool probeAgain_ = false;  ///< Connect pressed again while an earlier check still runs
  /// The connection check; last, so that its destructor waits for a check still running (at
  /// most the backend's own timeouts, as the application's exit would anyway).
  Job probe_;
};

}  // namespace airmotor

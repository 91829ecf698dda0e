#include "docks/hardware_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "dialogs/rig_profile_dialog.h"
#include "io/backend_uri.h"
#include "io/hardware_plant.h"

namespace airmotor {
namespace {

using Clock = std::chrono::steady_clock;

Result<RigProfile> profileFor(const QString& uri, const QString& file) {
  if (file.trimmed().isEmpty()) return defaultRigProfile(uri.trimmed().toStdString());
  return readRigProfile(file.trimmed());
}

// A rig as a Plant that connects on the thread of its first sample() (the loop's), and
// disconnects in makeSafe() on that thread; its counters go to a HardwareMonitor.
class LazyHardwarePlant : public Plant {
 public:
  LazyHardwarePlant(std::string uri, RigProfile profile, std::shared_ptr<HardwareMonitor> monitor)
      : uri_(std::move(uri)),
        profile_(std::move(profile)),
        ts_(profile_.ts),
        monitor_(std::move(monitor)) {}
  ~LazyHardwarePlant() override {
    if (plant_) plant_->makeSafe();
  }

  std::string name() const override { return uri_; }
  double ts() const override { return ts_; }
  Status setTs(double ts) override {
    if (!(ts > 0.0)) return Error{"the sample time must be positive"};
    ts_ = ts;
    return plant_ ? plant_->setTs(ts) : Status{};
  }
  SignalInfo input() const override { return profile_.input; }
  SignalInfo output() const override { return profile_.output; }
  double safeInput() const override { return profile_.safeInput; }
  void reset(std::uint64_t seed) override {
    if (plant_) plant_->reset(seed);
  }
  Status sample() override {
    if (!plant_) {
      if (opened_) return Error{uri_ + ": the connection was closed"};
      Result<std::unique_ptr<Backend>> backend = makeBackend(uri_, profile_);
      if (!backend) return backend.error();
      Result<std::unique_ptr<HardwarePlant>> plant =
          HardwarePlant::open(std::move(backend).value(), profile_);
      if (!plant) return plant.error();
      plant_ = std::move(plant).value();
      opened_ = true;
      if (Status st = plant_->setTs(ts_); !st) return st;
      start_ = Clock::now();
    } else if (Status st = plant_->sample(); !st) {
      publish();
      return st;
    }
    ++counters_.reads;
    publish();
    return {};
  }
  double measure() const override { return plant_ ? plant_->measure() : 0.0; }
  double step(double u) override {
    if (!plant_) throw std::runtime_error(uri_ + ": not connected");
    double y = 0.0;
    try {
      y = plant_->step(u);
    } catch (...) {
      publish();
      throw;
    }
    // The work of sample k ended after the deadline of sample k + 1 (as the runner counts).
    const auto deadline =
        start_ + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>(ts_ * double(counters_.reads)));
    if (Clock::now() > deadline) ++counters_.overruns;
    publish();
    return y;
  }
  SafeStop makeSafe() override {
    if (!plant_) return {};
    SafeStop done = plant_->makeSafe();
    publish();
    plant_.reset();  // disconnects, on the thread that connected
    return done;
  }

 private:
  void publish() {
    if (plant_) counters_.stats = plant_->backend().stats();
    monitor_->update(counters_);
  }

  std::string uri_;
  RigProfile profile_;
  double ts_;
  std::shared_ptr<HardwareMonitor> monitor_;
  std::unique_ptr<HardwarePlant> plant_;
  bool opened_ = false;
  Clock::time_point start_;
  HardwareCounters counters_;
};

QString ms(double seconds) {
  return QString::number(seconds * 1000.0, 'f', 1);
}

}  // namespace

HardwareCounters HardwareMonitor::snapshot() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void HardwareMonitor::update(const HardwareCounters& c) {
  std::lock_guard lock(mutex_);
  counters_ = c;
}

HardwarePanel::HardwarePanel(QWidget* parent)
    : QWidget(parent),
      uri_(new QComboBox),
      profile_(new QLineEdit),
      browse_(new QPushButton(tr("Browse..."))),
      edit_(new QPushButton(tr("Edit profile..."))),
      connect_(new QPushButton(tr("Connect"))),
      indicator_(new QLabel),
      counters_(new QLabel),
      monitor_(std::make_shared<HardwareMonitor>()) {
  setObjectName(QStringLiteral("hardwarePanel"));
  uri_->setEditable(true);
  uri_->addItems({QStringLiteral("modbus-tcp://127.0.0.1:1502"),
                  QStringLiteral("modbus-rtu:///dev/ttyUSB0?baud=19200&unit=1"),
                  QStringLiteral("firmata:///dev/ttyACM0?baud=57600")});
  uri_->setInsertPolicy(QComboBox::NoInsert);
  uri_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  uri_->setMinimumContentsLength(22);
  uri_->setToolTip(
      tr("The rig's backend: modbus-tcp://HOST:PORT[?unit=N], "
         "modbus-rtu:///dev/ttyUSB0?baud=19200&unit=1 or firmata:///dev/ttyACM0?baud=57600. "
         "The virtual rig (airmotor-rig --modbus-tcp 127.0.0.1:1502) serves the simulator."));
  profile_->setPlaceholderText(tr("default for the URI's scheme"));
  profile_->setToolTip(
      tr("A rig profile (JSON: channels, scaling, limits, safe value, sample time); empty takes "
         "the virtual rig's profile for the URI's scheme"));
  browse_->setToolTip(tr("Choose a rig profile file"));
  edit_->setToolTip(
      tr("Edit the rig profile (channels, scaling, limits, safe value, valves, registers or "
         "pins); the edited profile is used for the next Connect and run"));
  connect_->setToolTip(
      tr("Check the connection: connect, take one reading and disconnect, off the GUI thread"));
  indicator_->setWordWrap(true);
  indicator_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  indicator_->setObjectName(QStringLiteral("hardwareState"));
  counters_->setWordWrap(true);
  counters_->setObjectName(QStringLiteral("hardwareCounters"));
  counters_->setToolTip(
      tr("Samples read, samples dropped (read but not recorded), overruns (work past the next "
         "deadline), backend timeouts and retries, and the request latency"));

  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->addWidget(new QLabel(tr("URI")), 0, 0);
  grid->addWidget(uri_, 0, 1, 1, 2);
  grid->addWidget(connect_, 0, 3);
  grid->addWidget(new QLabel(tr("Rig profile")), 1, 0);
  grid->addWidget(profile_, 1, 1, 1, 2);
  grid->addWidget(browse_, 1, 3);
  grid->addWidget(edit_, 1, 4);
  grid->addWidget(indicator_, 2, 0, 1, 5);
  grid->addWidget(counters_, 3, 0, 1, 5);
  grid->setColumnStretch(1, 1);

  connect(connect_, &QPushButton::clicked, this, [this] {
    if (state_ == State::Connected || state_ == State::Connecting)
      disconnectRig();
    else
      connectRig();
  });
  connect(browse_, &QPushButton::clicked, this, &HardwarePanel::browseProfile);
  connect(edit_, &QPushButton::clicked, this, &HardwarePanel::editProfile);
  // Another device or profile is not the one that was checked.
  connect(uri_, &QComboBox::currentTextChanged, this, [this] {
    if (state_ == State::Connected || state_ == State::Error) disconnectRig();
  });
  // What the user chose or typed (not a setUri from a project or a test) is offered on.
  connect(uri_, &QComboBox::textActivated, this, [this] { emit uriEdited(uri()); });
  connect(uri_->lineEdit(), &QLineEdit::textEdited, this, [this] { emit uriEdited(uri()); });
  connect(profile_, &QLineEdit::textChanged, this, [this] {
    edited_.reset();
    profile_->setPlaceholderText(tr("default for the URI's scheme"));
    if (state_ == State::Connected || state_ == State::Error) disconnectRig();
  });
  connect(profile_, &QLineEdit::textEdited, this,
          [this] { emit profileFileEdited(profileFile()); });
  setState(State::Disconnected, {});
}

HardwarePanel::~HardwarePanel() = default;

QString HardwarePanel::uri() const {
  return uri_->currentText().trimmed();
}

void HardwarePanel::setUri(const QString& uri) {
  uri_->setCurrentText(uri);
}

QString HardwarePanel::profileFile() const {
  return profile_->text().trimmed();
}

void HardwarePanel::setProfileFile(const QString& path) {
  profile_->setText(path);
}

Result<RigProfile> HardwarePanel::profile() const {
  if (edited_) return *edited_;
  return profileFor(uri(), profileFile());
}

void HardwarePanel::setEditedProfile(const RigProfile& profile, const QString& file) {
  setProfileFile(file);  // drops an earlier edit
  edited_ = profile;
  profile_->setPlaceholderText(
      tr("edited profile '%1', not saved").arg(QString::fromStdString(profile.name)));
  if (state_ == State::Connected || state_ == State::Error) disconnectRig();
}

void HardwarePanel::editProfile() {
  RigProfileDialog dialog(this);
  // A built-in profile (the default for the scheme) is a template: Save as... writes a copy.
  if (Result<RigProfile> current = profile())
    dialog.setProfile(*current, edited_ ? QString() : profileFile());
  if (dialog.exec() != QDialog::Accepted) return;
  const RigProfile edited = dialog.profile();
  // The file names the profile only while it holds these very values.
  Result<RigProfile> onDisk =
      dialog.source().isEmpty() ? Result<RigProfile>(Error{""}) : readRigProfile(dialog.source());
  const bool saved = onDisk && rigProfileToJson(*onDisk) == rigProfileToJson(edited);
  setEditedProfile(edited, saved ? dialog.source() : QString());
}

void HardwarePanel::browseProfile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Rig profile"), profileFile(),
                                                    tr("Rig profiles (*.json)"));
  if (path.isEmpty()) return;
  setProfileFile(path);
  emit profileFileEdited(profileFile());
}

void HardwarePanel::connectRig() {
  if (state_ == State::Connecting) return;
  const QString uri = this->uri();
  Result<RigProfile> profile = this->profile();
  if (!profile) {
    setState(State::Error, QString::fromStdString(profile.message()));
    return;
  }
  Result<std::unique_ptr<Backend>> made = makeBackend(uri.toStdString(), *profile);
  if (!made) {
    setState(State::Error, QString::fromStdString(made.message()));
    return;
  }
  probedUri_ = uri;
  outputUnit_ = profile->output.unit;
  setState(State::Connecting, tr("connecting to %1...").arg(uri));
  // An earlier check still waiting for its device: this one starts when it ends.
  if (probe_.isRunning()) {
    probeAgain_ = true;
    return;
  }
  // Opened, read and closed on the job's thread: the GUI never waits for the device.
  std::shared_ptr<Backend> backend(std::move(made).value().release());
  startTask(
      probe_,
      [backend]() {
        HardwareProbe probe;
        if (Status st = backend->open(); !st) {
          probe.message = st.message();
          return probe;
        }
        Result<double> y = backend->read();
        backend->close();
        if (!y) {
          probe.message = y.message();
          return probe;
        }
        probe.ok = true;
        probe.reading = *y;
        return probe;
      },
      [this](const HardwareProbe& probe) { probeFinished(probe); });
}

void HardwarePanel::probeFinished(const HardwareProbe& probe) {
  if (std::exchange(probeAgain_, false)) {
    if (state_ == State::Connecting) connectRig();  // the check asked for last
    return;
  }
  if (state_ != State::Connecting) return;  // disconnected meanwhile
  if (!probe.ok) {
    setState(State::Error, QString::fromStdString(probe.message));
    return;
  }
  setState(State::Connected, tr("%1 %2 at %3")
                                 .arg(probe.reading, 0, 'f', 1)
                                 .arg(QString::fromStdString(outputUnit_), probedUri_));
}

void HardwarePanel::disconnectRig() {
  setState(State::Disconnected, {});
}

void HardwarePanel::setState(State state, const QString& text) {
  const bool changed = state != state_ || text != stateText_;
  state_ = state;
  stateText_ = text;
  QString colour, word;
  switch (state) {
    case State::Disconnected:
      colour = QStringLiteral("#808080");
      word = tr("disconnected");
      break;
    case State::Connecting:
      colour = QStringLiteral("#c08000");
      word = tr("connecting…");
      break;
    case State::Connected:
      colour = QStringLiteral("#108030");
      word = tr("connected");
      break;
    case State::Error:
      colour = QStringLiteral("#b00020");
      word = tr("error");
      break;
  }
  indicator_->setText(QStringLiteral("<span style=\"color:%1\">&#9679;</span> <b>%2</b>%3")
                          .arg(colour, word,
                               text.isEmpty() || state == State::Connecting
                                   ? QString()
                                   : QStringLiteral(": ") + text.toHtmlEscaped()));
  connect_->setText(state == State::Connected || state == State::Connecting ? tr("Disconnect")
                                                                            : tr("Connect"));
  if (changed) emit stateChanged(state);
}

QString HardwarePanel::stateText() const {
  QString word;
  switch (state_) {
    case State::Disconnected:
      return tr("disconnected");
    case State::Connecting:
      return tr("connecting…");
    case State::Connected:
      word = tr("connected");
      break;
    case State::Error:
      word = tr("error");
      break;
  }
  return stateText_.isEmpty() ? word : word + QStringLiteral(": ") + stateText_;
}

Result<std::unique_ptr<Plant>> HardwarePanel::makePlant() {
  Result<RigProfile> profile = this->profile();
  if (!profile) return profile.error();
  if (std::string e = profile->validate(); !e.empty())
    return Error{tr("rig profile '%1': %2")
                     .arg(QString::fromStdString(profile->name), QString::fromStdString(e))
                     .toStdString()};
  if (backendScheme(uri().toStdString()).empty())
    return Error{tr("'%1' is not a backend URI").arg(uri()).toStdString()};
  monitor_ = std::make_shared<HardwareMonitor>();
  return std::unique_ptr<Plant>(
      std::make_unique<LazyHardwarePlant>(uri().toStdString(), *profile, monitor_));
}

void HardwarePanel::setRunning(bool running) {
  running_ = running;
  for (QWidget* w : std::initializer_list<QWidget*>{uri_, profile_, browse_, edit_, connect_})
    w->setEnabled(!running);
  if (running) counters_->setText(countersLine({}, 0, 0));
}

QString HardwarePanel::countersLine(const HardwareCounters& c, Eigen::Index recorded,
                                    Eigen::Index overruns) const {
  const Eigen::Index dropped = std::max<Eigen::Index>(0, c.reads - recorded);
  return tr("samples %1 · dropped %2 · overruns %3 · timeouts %4 · retries %5 · latency %6 ms "
            "(max %7 ms)")
      .arg(recorded)
      .arg(dropped)
      .arg(overruns)
      .arg(c.stats.timeouts)
      .arg(c.stats.retries)
      .arg(ms(c.stats.lastLatency), ms(c.stats.maxLatency));
}

void HardwarePanel::showCounters(Eigen::Index recorded) {
  const HardwareCounters c = monitor_->snapshot();
  // A sample read but not yet handed to the record is in flight, not dropped.
  HardwareCounters shown = c;
  shown.reads = std::min(c.reads, recorded);
  counters_->setText(countersLine(shown, recorded, c.overruns));
}

QString HardwarePanel::runEnded(const SampleLoopSummary& summary, Eigen::Index recorded) {
  const HardwareCounters c = monitor_->snapshot();
  const QString line = countersLine(c, recorded, summary.overruns);
  counters_->setText(line);
  // What the safe stop did, in core's words (English, as the device's messages are).
  const QString safe = QString::fromStdString(summary.safeStop.message);
  if (summary.safeStop.failed())
    setState(State::Error, safe);
  else if (summary.end == LoopEnd::Failed)
    setState(State::Error, QString::fromStdString(summary.message));
  return safe.isEmpty() ? line : line + QStringLiteral("; ") + safe;
}

QString HardwarePanel::countersText() const {
  return counters_->text();
}

}  // namespace airmotor

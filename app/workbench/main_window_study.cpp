// Tools > Set up the study: the settings `airmotor paper` uses (study/study_scenario.h), put into
// the docks, so that the README's walkthrough gives paper's numbers for the same seed.
#include <QStatusBar>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "excitation/excitation_designer.h"
#include "io/plant_spec.h"
#include "study/study_scenario.h"
#include "workbench/main_window.h"

namespace airmotor {

bool MainWindow::setUpStudy(std::uint64_t seed) {
  const study::Scenario& s = study::kFeasible;
  Result<PlantPreset> preset = describePlant(study::kPlant);
  if (!preset) {
    statusBar()->showMessage(QString::fromStdString(preset.message()));
    return false;
  }
  acquisition_->setPlant(QString::fromLatin1(study::kPlant));
  acquisition_->excitationDesigner()->setSpec(
      study::excitation(s, preset->uMin, preset->uMax, seed));
  acquisition_->setTiming(study::kTs, s.duration, false);
  acquisition_->setSeed(int(seed));
  training_->setOptions(study::fitOptions(s, study::StudyModel::Mlp, seed));
  training_->setSplit(study::kSplit);
  control_->setGains(s.kp, s.ki);
  control_->setSetpoint(s.setpoint);
  control_->setLimit(QString::fromLatin1(s.limit));
  control_->setAntiWindup(AntiWindup::None);
  control_->setDuration(study::kRunSeconds);
  control_->setPaced(false);
  dock(QStringLiteral("AcquisitionDock"))->raise();
  statusBar()->showMessage(
      tr("The study is set up (seed %1, as airmotor paper --seed %1): Start the acquisition; "
         "train the NARX MLP, then Study > Elman network and Study > ANFIS in the Training "
         "dock; validate; run the PI on the ANFIS model without and with anti-windup.")
          .arg(seed));
  return true;
}

}  // namespace airmotor

#include "workbench/workbench_menus.h"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>

#include "dialogs/user_guide_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "workbench/main_window.h"
#include "workbench/settings_dialog.h"

namespace airmotor {
namespace {

void bringForward(MainWindow& window, const char* dockName) {
  if (QDockWidget* d = window.dock(QString::fromLatin1(dockName))) {
    d->show();
    d->raise();
  }
}

}  // namespace

void addRunMenu(MainWindow& window) {
  QMenu* run = window.menuBar()->addMenu(MainWindow::tr("&Run"));
  MainWindow* w = &window;
  run->addAction(MainWindow::tr("Start &acquisition"), QKeySequence(MainWindow::tr("Ctrl+R")), w,
                 [w] {
                   bringForward(*w, "AcquisitionDock");
                   w->acquisitionDock()->start();
                 });
  run->addAction(MainWindow::tr("Stop a&cquisition"), QKeySequence(MainWindow::tr("Ctrl+Shift+R")),
                 w, [w] { w->acquisitionDock()->stop(); });
  run->addSeparator();
  run->addAction(MainWindow::tr("&Train model"), QKeySequence(MainWindow::tr("Ctrl+T")), w, [w] {
    bringForward(*w, "TrainingDock");
    w->trainingDock()->train();
  });
  run->addAction(MainWindow::tr("Ca&ncel training"), QKeySequence(MainWindow::tr("Ctrl+Shift+T")),
                 w, [w] { w->trainingDock()->cancel(); });
  run->addAction(MainWindow::tr("&Validate models"), QKeySequence(MainWindow::tr("Ctrl+Shift+V")),
                 w, [w] {
                   bringForward(*w, "ValidationDock");
                   w->validationDock()->validate();
                 });
  run->addSeparator();
  run->addAction(MainWindow::tr("Start &control run"), QKeySequence(MainWindow::tr("F5")), w, [w] {
    bringForward(*w, "ControlDock");
    w->controlDock()->start();
  });
  run->addAction(MainWindow::tr("St&op control run"), QKeySequence(MainWindow::tr("Shift+F5")), w,
                 [w] { w->controlDock()->stop(); });
  run->addSeparator();
  // One key that stops every loop at once, the same in every language (issue 23): a rig run is
  // left at its safe value, the samples so far are kept, a training keeps its best epoch.
  QAction* stopAll =
      run->addAction(MainWindow::tr("Stop &everything"), QKeySequence(Qt::Key_Escape), w, [w] {
        w->acquisitionDock()->stop();
        w->controlDock()->stop();
        w->controlDock()->relayPanel()->cancelTest();
        w->controlDock()->schedulePanel()->cancelTuning();
        w->controlDock()->cancelSuggestion();
        w->trainingDock()->cancel();
      });
  stopAll->setObjectName(QStringLiteral("stopEverythingAction"));
  stopAll->setToolTip(
      MainWindow::tr("Stop the acquisition, the control run and the training (Esc)"));
}

void addSettingsAction(QMenu* tools, MainWindow& window) {
  tools->addSeparator();
  MainWindow* w = &window;
  tools->addAction(MainWindow::tr("Se&ttings..."), QKeySequence::Preferences, w, [w] {
    SettingsDialog dialog(w);
    dialog.exec();
  });
}

void addHelpMenu(MainWindow& window) {
  QMenu* help = window.menuBar()->addMenu(MainWindow::tr("&Help"));
  MainWindow* w = &window;
  help->addAction(MainWindow::tr("&User guide"), QKeySequence::HelpContents, w, [w] {
    auto* guide = w->findChild<UserGuideDialog*>();
    if (!guide) guide = new UserGuideDialog(w);
    guide->show();
    guide->raise();
    guide->activateWindow();
  });
  help->addSeparator();
  help->addAction(MainWindow::tr("&About"), w, [w] { showAboutBox(w); });
}

}  // namespace airmotor

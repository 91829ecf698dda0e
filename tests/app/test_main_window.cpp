#include <qcustomplot.h>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QTranslator>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "dialogs/csv_import_dialog.h"
#include "dialogs/static_map_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/anfis_dock.h"
#include "docks/control_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/plant_spec.h"
#include "plant/static_map.h"
#include "plot/presentation.h"
#include "plot/time_series_plot.h"
#include "simulator_record.h"
#include "study/study_scenario.h"
#include "train/fit.h"
#include "workbench/main_window.h"

using namespace airmotor;

namespace {

const QString kTanks = QStringLiteral(AIRMOTOR_SHARED_DATA "/cascaded-tanks/estimation.csv");

// What a dock shows inside its scroll area.
QWidget* content(QDockWidget* dock) {
  auto* area = dock ? qobject_cast<QScrollArea*>(dock->widget()) : nullptr;
  return area ? area->widget() : nullptr;
}

// Accepts the import dialog as soon as it is shown (it is modal).
void acceptImportDialogSoon() {
  QTimer::singleShot(0, [] {
    auto* dialog = qobject_cast<CsvImportDialog*>(QApplication::activeModalWidget());
    QVERIFY(dialog);
    dialog->accept();
  });
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  // Issue 23: the rig's URI is typed once -- what the user types or picks in one dock's
  // Hardware panel is the other's too; a project's own settings (setUri) stay each dock's.
  void theRigUriIsTypedOnce() {
    MainWindow window;
    HardwarePanel* acquisition = window.acquisitionDock()->hardwarePanel();
    HardwarePanel* control = window.controlDock()->hardwarePanel();
    auto* line = acquisition->findChild<QComboBox*>()->lineEdit();
    QVERIFY(line);
    line->selectAll();
    QTest::keyClicks(line, QStringLiteral("modbus-tcp://127.0.0.1:1600"));
    QCOMPARE(acquisition->uri(), QStringLiteral("modbus-tcp://127.0.0.1:1600"));
    QCOMPARE(control->uri(), QStringLiteral("modbus-tcp://127.0.0.1:1600"));
    control->setUri(QStringLiteral("firmata:///dev/ttyACM0"));  // as a project restores it
    QCOMPARE(acquisition->uri(), QStringLiteral("modbus-tcp://127.0.0.1:1600"));
    control->setRunning(true);  // a running loop keeps its own
    line->selectAll();
    QTest::keyClicks(line, QStringLiteral("modbus-tcp://127.0.0.1:1700"));
    QCOMPARE(control->uri(), QStringLiteral("firmata:///dev/ttyACM0"));
    control->setRunning(false);
  }

  // Issue 23, presentation mode: the interface's type 1.4 times, every plot's 1.6 times (also
  // one that appears afterwards), remembered, and all of it back when it is switched off.
  void presentationModeEnlargesEverythingAndRestoresIt() {
    const QFont before = QApplication::font();
    {
      MainWindow window;
      window.show();
      QAction* action = nullptr;
      for (QAction* a : window.findChildren<QAction*>())
        if (a->text().remove(QLatin1Char('&')) == QStringLiteral("Presentation mode")) action = a;
      QVERIFY(action && action->isCheckable());
      action->trigger();
      QVERIFY(window.presentationMode());
      QVERIFY(action->isChecked());
      QCOMPARE(QApplication::font().pointSizeF(), 1.4 * before.pointSizeF());
      QCOMPARE(plotPresentation(window.dataPlot()->findChild<QCustomPlot*>()), 1.6);
      auto* later = new QCustomPlot(&window);  // a plot made afterwards, scaled when shown
      later->show();
      QCOMPARE(plotPresentation(later), 1.6);
      QVERIFY(QSettings().value(QStringLiteral("View/presentation")).toBool());
      action->trigger();
      QVERIFY(!window.presentationMode());
      QCOMPARE(QApplication::font(), before);
      QCOMPARE(plotPresentation(later), 1.0);
      window.setPresentationMode(true);  // closed in presentation mode: the font comes back
    }
    QCOMPARE(QApplication::font(), before);
    QSettings().remove(QStringLiteral("View/presentation"));
  }

  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_main_window");
    QSettings().clear();
  }

  void hasTheFiveWorkflowDocks() {
    MainWindow window;
    QVERIFY(window.dock("AcquisitionDock"));
    QCOMPARE(content(window.dock("AcquisitionDock")), window.acquisitionDock());
    QVERIFY(window.dock("TrainingDock"));
    QCOMPARE(content(window.dock("TrainingDock")), window.trainingDock());
    QVERIFY(window.dock("ValidationDock"));
    QCOMPARE(content(window.dock("ValidationDock")), window.validationDock());
    QCOMPARE(content(window.dock("AnfisDock")), window.anfisDock());
    QVERIFY(window.dock("ControlDock"));
    QCOMPARE(content(window.dock("ControlDock")), window.controlDock());
  }

  // Issue 23: the window fits a projector's 1280 x 768 (its docks scroll), and View > Reset
  // layout brings every dock back and fits the window to the screen.
  void fitsSmallScreensAndResetsItsLayout() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QSize least = window.minimumSizeHint().expandedTo(window.minimumSize());
    QVERIFY2(least.width() <= 1280 && least.height() <= 768,
             qPrintable(QStringLiteral("%1 x %2").arg(least.width()).arg(least.height())));
    window.resize(1280, 768);
    QTRY_COMPARE(window.size(), QSize(1280, 768));

    window.dock("ControlDock")->hide();
    window.dock("AcquisitionDock")->setFloating(true);
    QAction* reset = nullptr;
    for (QAction* a : window.findChildren<QAction*>())
      if (a->text() == QStringLiteral("&Reset layout")) reset = a;
    QVERIFY(reset);
    reset->trigger();
    QVERIFY(window.dock("ControlDock")->isVisible());
    QVERIFY(!window.dock("AcquisitionDock")->isFloating());
    QCOMPARE(window.dockWidgetArea(window.dock("AcquisitionDock")), Qt::LeftDockWidgetArea);
    QCOMPARE(window.dockWidgetArea(window.dock("ControlDock")), Qt::BottomDockWidgetArea);
    const QSize screen = window.screen()->availableGeometry().size();
    QTRY_VERIFY(window.width() <= std::max(screen.width(), least.width()) &&
                window.height() <= std::max(screen.height(), least.height()));
  }

  // Issue 2: File > Open data plots the cascaded-tanks estimation record, all 1024 points.
  void opensTheCascadedTanksRecord() {
    // Without the shared data next to the repository the window would show its error box and
    // wait for an answer: fail at once instead.
    QVERIFY2(QFile::exists(kTanks),
             qPrintable(QString(kTanks) + " is missing (AIRMOTOR_SHARED_DATA)"));
    MainWindow window;
    window.show();
    QSignalSpy loaded(&window, &MainWindow::dataLoaded);
    QSignalSpy failed(&window, &MainWindow::loadFailed);
    acceptImportDialogSoon();
    window.openDataFile(kTanks);
    QVERIFY2(loaded.wait(10000) || !loaded.isEmpty(),
             failed.isEmpty() ? "no signal" : qPrintable(failed.first().first().toString()));
    QCOMPARE(window.data().size(), Eigen::Index(1024));
    QCOMPARE(window.data().ts(), 4.0);
    TimeSeriesPlot* plot = window.dataPlot();
    QVERIFY(plot->graph("u_V"));
    QVERIFY(plot->graph("y_V"));
    QCOMPARE(plot->graph("u_V")->data()->size(), 1024);
    QCOMPARE(plot->graph("y_V")->data()->size(), 1024);
    QCOMPARE(plot->graph("y_V")->data()->at(0)->value, 5.205);
    QCOMPARE(plot->graph("y_V")->data()->at(1023)->key, 4092.0);
    QCOMPARE(plot->graph("y_V")->name(), QStringLiteral("y_V (V)"));
    QVERIFY(window.windowTitle().contains("estimation.csv"));
  }

  void aBadFileIsReportedNotPlotted() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.csv");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("t,u,y\n0,1,2\n1,oops,3\n");
    f.close();
    MainWindow window;
    QSignalSpy failed(&window, &MainWindow::loadFailed);
    window.loadData(path, CsvReadOptions{});
    QVERIFY(failed.wait(10000));
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains("bad.csv:3") && message.contains("'u'"), qPrintable(message));
    QVERIFY(window.data().empty());
    QCOMPARE(window.dataPlot()->graphCount(), 0);
  }

  void restoresDocksAndGeometry() {
    // Comfortably above the window's minimum (which grows with the docks' contents).
    const QSize wanted =
        MainWindow().minimumSizeHint().expandedTo(QSize(1400, 860)) + QSize(111, 51);
    {
      MainWindow window;
      window.show();
      window.resize(wanted);
      window.dock("ControlDock")->hide();
      window.close();  // saves the state
    }
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.size(), wanted);
    QVERIFY(window.dock("ControlDock")->isHidden());
    QVERIFY(!window.dock("TrainingDock")->isHidden());
  }

  // A model renamed or deleted in the Training dock is renamed or withdrawn in the Validation,
  // ANFIS and Control docks it was given to; a name another model has is refused.
  void renamedAndDeletedModelsFollowInEveryDock() {
    MainWindow window;
    const TimeSeries data = test::simulatorRecord(600);
    for (ModelKind kind : {ModelKind::Arx, ModelKind::Anfis}) {
      FitOptions o;
      o.model = kind;
      if (kind == ModelKind::Anfis) o.algorithm = Algorithm::Hybrid;
      o.epochs = 3;
      Result<FitResult> fit = fitModel(data.slice(0, 300), nullptr, o);
      QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
      TrainingDock::TrainedModel m;
      m.name = kind == ModelKind::Arx ? "arx" : "anfis";
      m.model = std::shared_ptr<const Model>(std::move(fit->model));
      m.data.ts = 0.055;
      window.trainingDock()->addModel(std::move(m));
    }
    TrainingDock* training = window.trainingDock();
    ValidationDock* validation = window.validationDock();
    AnfisDock* anfis = window.anfisDock();
    ControlDock* control = window.controlDock();
    QCOMPARE(validation->modelNames(), QStringList({"arx", "anfis"}));
    QCOMPARE(anfis->modelNames(), QStringList({"anfis"}));
    QVERIFY(control->setPlant("arx") && control->setPlant("anfis"));
    const int plants = control->plantCount();

    QSignalSpy renamed(training, &TrainingDock::modelRenamed);
    QVERIFY(!training->renameModel(0, "anfis"));  // taken
    QVERIFY2(training->statusText().contains("\"anfis\""), qPrintable(training->statusText()));
    QVERIFY(!training->renameModel(0, "  "));
    QVERIFY(renamed.isEmpty());
    QCOMPARE(training->models()[0].name, QString("arx"));
    QVERIFY(training->renameModel(1, "anfis 16 rules"));
    QCOMPARE(renamed.size(), 1);
    QCOMPARE(validation->modelNames(), QStringList({"arx", "anfis 16 rules"}));
    QCOMPARE(anfis->modelNames(), QStringList({"anfis 16 rules"}));
    QVERIFY(!control->setPlant("anfis"));
    QVERIFY(control->setPlant("anfis 16 rules"));  // and it stays the plant chosen
    QCOMPARE(control->plantCount(), plants);
    QVERIFY(control->plant().contains("anfis 16 rules"));

    QVERIFY(training->removeModel(1));
    QCOMPARE(training->models().size(), std::size_t(1));
    QCOMPARE(validation->modelNames(), QStringList({"arx"}));
    QCOMPARE(anfis->modelCount(), 0);
    QVERIFY(anfis->model() == nullptr);  // the editor emptied
    QVERIFY(!control->setPlant("anfis 16 rules"));
    QCOMPARE(control->plantCount(), plants - 1);
    QVERIFY(control->setPlant("arx"));
  }

  // The README's "Five minutes with the study", through the docks as a user clicks it: Tools >
  // Set up the study, Start, Train, Study > Elman and Study > ANFIS, Validate, then the PI on the
  // ANFIS model without and with anti-windup. It must give what the README promises (issue 19,
  // item 5): every model's free run fits the test half by at least 70 %, both runs reach the
  // setpoint, the windup overshoot is at least 20 % and anti-windup at least halves it, and the
  // 38 % limit is -778 .. 778 counts, as on the motor.
  // Issue 23: no key is bound to two actions, in English nor in either translation (a
  // translator may move a shortcut), and Esc is one of them.
  void noKeyIsBoundTwice_data() {
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QString();
    QTest::newRow("de") << QStringLiteral("de");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
  }
  void noKeyIsBoundTwice() {
    QFETCH(QString, language);
    QTranslator translator;
    if (!language.isEmpty()) {
      QVERIFY(translator.load(QLocale(language), QStringLiteral("airmotor"), QStringLiteral("_"),
                              QStringLiteral(":/i18n")));
      QVERIFY(QCoreApplication::installTranslator(&translator));
    }
    QStringList bound;
    {
      MainWindow window;
      QHash<QString, QString> owner;  // key -> the action's text
      for (QAction* a : window.findChildren<QAction*>()) {
        for (const QKeySequence& key : a->shortcuts()) {
          const QString k = key.toString(QKeySequence::PortableText);
          QVERIFY2(
              !owner.contains(k),
              qPrintable(QStringLiteral("%1: '%2' and '%3'").arg(k, owner.value(k), a->text())));
          owner.insert(k, a->text());
        }
      }
      bound = owner.keys();
    }
    QCoreApplication::removeTranslator(&translator);
    for (const char* key : {"Esc", "Ctrl+R", "Ctrl+Shift+R", "Ctrl+Shift+E", "F5", "Shift+F5"})
      QVERIFY2(bound.contains(QString::fromLatin1(key)), key);
  }

  // Issue 23: Esc (Run > Stop everything) stops an acquisition and a control run at once.
  void escapeStopsEveryLoop() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    MainWindow window;
    QAction* stopAll = window.findChild<QAction*>(QStringLiteral("stopEverythingAction"));
    QVERIFY(stopAll);
    QCOMPARE(stopAll->shortcut(), QKeySequence(Qt::Key_Escape));
    AcquisitionDock* acquisition = window.acquisitionDock();
    acquisition->setRecordFolder(dir.path());
    QVERIFY2(acquisition->start(), qPrintable(acquisition->statusText()));
    ControlDock* control = window.controlDock();
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(acquisition->isRunning());
    QVERIFY(control->isRunning());
    stopAll->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!acquisition->isRunning() && !control->isRunning(), 10000);
  }

  void theReadmeWalkthroughGivesTheStudysResult() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    MainWindow window;
    auto* setUp = window.findChild<QAction*>(QStringLiteral("setUpStudyAction"));
    QVERIFY(setUp);
    setUp->trigger();

    AcquisitionDock* acquisition = window.acquisitionDock();
    acquisition->setRecordFolder(dir.path());
    QSignalSpy recorded(acquisition, &AcquisitionDock::recordFinished);
    QVERIFY2(acquisition->start(), qPrintable(acquisition->statusText()));
    QVERIFY(recorded.wait(120000));
    const Eigen::Index samples =
        Eigen::Index(std::floor(study::kFeasible.duration / study::kTs + 1e-9));
    QCOMPARE(window.data().size(), samples);

    TrainingDock* training = window.trainingDock();
    QCOMPARE(training->split(), study::kSplit);
    QSignalSpy trained(training, &TrainingDock::trainingFinished);
    auto* studyButton = training->findChild<QToolButton*>();
    QVERIFY(studyButton && studyButton->menu());
    const QList<QAction*> studyModels = studyButton->menu()->actions();
    QCOMPARE(studyModels.size(), 3);
    for (int m = 0; m < 3; ++m) {
      if (m > 0) studyModels[m]->trigger();  // the set-up chose the NARX MLP
      QVERIFY2(training->train(), qPrintable(training->statusText()));
      QVERIFY(trained.wait(240000));
      QVERIFY2(trained.last()[0].toBool(), qPrintable(training->statusText()));
    }
    QCOMPARE(int(training->models().size()), 3);
    QCOMPARE(training->models()[2].summary.epochs > 0, true);

    ValidationDock* validation = window.validationDock();
    QSignalSpy validated(validation, &ValidationDock::validationFinished);
    QVERIFY2(validation->validate(), qPrintable(validation->statusText()));
    QVERIFY(validated.wait(120000));
    for (int m = 0; m < 3; ++m) {
      const double fit = validation->validationJson(m)["sets"]
                             .toObject()["test"]
                             .toObject()["mpo"]
                             .toObject()["fit_percent"]
                             .toDouble();
      QVERIFY2(fit >= 70.0, qPrintable(QStringLiteral("model %1: free-run test fit %2 %")
                                           .arg(training->models()[std::size_t(m)].name)
                                           .arg(fit)));
    }

    ControlDock* control = window.controlDock();
    QVERIFY(control->setPlant(training->models()[2].name));  // the ANFIS model
    QSignalSpy ran(control, &ControlDock::runFinished);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(ran.wait(60000));
    control->setAntiWindup(AntiWindup::Clamp);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(ran.wait(60000));
    QCOMPARE(control->runCount(), 2);
    const auto reached = [](const ClosedLoopRun& run, double r) {
      return (run.y.array() - r).abs().minCoeff() <= 0.02 * std::abs(r);
    };
    const ControlDock::RunRecord &none = control->runs()[0], &clamp = control->runs()[1];
    for (const ControlDock::RunRecord* run : {&none, &clamp}) {
      QCOMPARE(run->result.loop.end, LoopEnd::Completed);
      QVERIFY2(reached(run->result, study::kFeasible.setpoint), qPrintable(run->name));
      QCOMPARE(std::lround(run->limits.min), -778L);
      QCOMPARE(std::lround(run->limits.max), 778L);
      QVERIFY(run->result.u.minCoeff() >= run->limits.min - 1e-9);
      QVERIFY(run->result.u.maxCoeff() <= run->limits.max + 1e-9);
    }
    const double without = none.result.metrics.overshootPercent;
    const double with = clamp.result.metrics.overshootPercent;
    qInfo("seed %d: overshoot %.2f %% without anti-windup, %.2f %% with it",
          int(study::kDefaultSeed), without, with);
    QVERIFY2(without >= 20.0 && with <= 0.5 * without,
             qPrintable(QStringLiteral("overshoot %1 % without anti-windup, %2 % with it")
                            .arg(without)
                            .arg(with)));
  }

  // Tools > Static map sweeps the simulator on its job and hands back what the engine's sweep
  // gives for the same plant (the sweep itself is tested in tests/core/test_static_map.cpp).
  void staticMapDialogSweepsOnItsJob() {
    MainWindow window;
    StaticMapDialog* dialog = window.staticMapDialog();
    StaticMapOptions o;
    o.from = -700;
    o.to = -900;
    o.levels = 3;
    o.settle = 1.0;
    o.average = 0.5;
    dialog->setSweep(o);
    QSignalSpy finished(dialog, &StaticMapDialog::sweepFinished);
    QVERIFY2(dialog->run(), qPrintable(dialog->statusText()));
    QVERIFY(dialog->isRunning());
    QVERIFY(finished.wait(60000));
    QVERIFY(!dialog->isRunning());
    Result<std::unique_ptr<Plant>> plant = openPlant(simulatorPresets().front().spec);
    QVERIFY(plant.ok());
    Result<std::vector<StaticMapPoint>> truth = sweepStaticMap(**plant, o);
    QVERIFY(truth.ok());
    QCOMPARE(dialog->points().size(), truth->size());
    for (std::size_t i = 0; i < truth->size(); ++i) {
      QCOMPARE(dialog->points()[i].u, (*truth)[i].u);
      QCOMPARE(dialog->points()[i].y, (*truth)[i].y);
    }
  }

  void excitationDesignerIsReachable() {
    MainWindow window;
    ExcitationDesigner* designer = window.excitationDesigner();
    QVERIFY(designer);
    QVERIFY(designer == window.excitationDesigner());
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"

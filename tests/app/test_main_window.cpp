#include <qcustomplot.h>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "docks/acquisition_dock.h"
#include "docks/anfis_dock.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "plot/time_series_plot.h"
#include "simulator_record.h"
#include "train/fit.h"
#include "workbench/csv_import_dialog.h"
#include "workbench/main_window.h"

using namespace airmotor;

namespace {

const QString kTanks = QStringLiteral(AIRMOTOR_SHARED_DATA "/cascaded-tanks/estimation.csv");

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
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_main_window");
    QSettings().clear();
  }

  void hasTheFiveWorkflowDocks() {
    MainWindow window;
    QVERIFY(window.dock("AcquisitionDock"));
    QCOMPARE(window.dock("AcquisitionDock")->widget(), window.acquisitionDock());
    QVERIFY(window.dock("TrainingDock"));
    QCOMPARE(window.dock("TrainingDock")->widget(), window.trainingDock());
    QVERIFY(window.dock("ValidationDock"));
    QCOMPARE(window.dock("ValidationDock")->widget(), window.validationDock());
    QCOMPARE(window.dock("AnfisDock")->widget(), window.anfisDock());
    QVERIFY(window.dock("ControlDock"));
    QCOMPARE(window.dock("ControlDock")->widget(), window.controlDock());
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

  void excitationDesignerIsReachable() {
    MainWindow window;
    ExcitationDesigner* designer = window.excitationDesigner();
    QVERIFY(designer);
    QVERIFY(designer == window.excitationDesigner());
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"

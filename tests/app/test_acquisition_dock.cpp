// The Acquisition dock drives the simulated air motor off the GUI thread.
#include <qcustomplot.h>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "docks/acquisition_dock.h"
#include "excitation/excitation_designer.h"
#include "io/csv.h"
#include "plot/time_series_plot.h"
#include "workbench/main_window.h"

using namespace airmotor;

class TestAcquisitionDock : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_acquisition_dock");
  }

  // The study's low-speed PRBS on the default preset, as fast as possible.
  void recordsTheLowSpeedPrbs() {
    QTemporaryDir dir;
    AcquisitionDock dock;
    dock.setRecordFolder(dir.path());
    dock.setPlant("sim:low");
    const ExcitationSpec spec = dock.excitationDesigner()->spec();
    QCOMPARE(spec.min, -850.0);  // the preset's levels
    QCOMPARE(spec.max, -650.0);
    dock.setTiming(0.055, 20.0, false);
    QSignalSpy finished(&dock, &AcquisitionDock::recordFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(20000));
    const auto record = finished.first().at(0).value<TimeSeries>();
    const QString path = finished.first().at(1).toString();
    QCOMPARE(record.size(), Eigen::Index(363));  // floor(20 / 0.055)
    QCOMPARE(record.ts(), 0.055);
    QCOMPARE(record.inputs().front().unit, std::string("counts"));
    QCOMPARE(record.outputs().front().unit, std::string("rev/min"));
    for (Eigen::Index k = 0; k < record.size(); ++k) {
      QVERIFY(record.u()[k] == -850.0 || record.u()[k] == -650.0);
      QVERIFY(record.y()[k] >= 0.0 && record.y()[k] <= 500.0);
    }
    Result<TimeSeries> onDisk = readCsv(path);
    QVERIFY2(onDisk.ok(), onDisk.ok() ? "" : onDisk.message().c_str());
    QVERIFY(onDisk->y() == record.y());
  }

  // Paced in real time, the window shows the record growing and keeps it when stopped.
  void aLiveRunCanBeStoppedAndBecomesTheDataSet() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    AcquisitionDock* dock = window.acquisitionDock();
    dock->setRecordFolder(dir.path());
    dock->setTiming(0.055, 600.0, true);
    QSignalSpy live(dock, &AcquisitionDock::liveRecord);
    QSignalSpy finished(dock, &AcquisitionDock::recordFinished);
    QVERIFY2(dock->start(), qPrintable(dock->statusText()));
    QVERIFY(dock->isRunning());
    QTest::qWait(700);
    QVERIFY(live.count() >= 3);
    QVERIFY(window.dataPlot()->graph("y"));  // the live plot
    dock->stop();
    QVERIFY(finished.wait(5000));
    QVERIFY(!dock->isRunning());
    const auto record = finished.first().at(0).value<TimeSeries>();
    QVERIFY(record.size() >= 8 && record.size() < 40);
    QCOMPARE(window.data().size(), record.size());
    QCOMPARE(window.dataPlot()->graph("y")->data()->size(), int(record.size()));
    QCOMPARE(readCsv(finished.first().at(1).toString())->size(), record.size());
  }
};

QTEST_MAIN(TestAcquisitionDock)
#include "test_acquisition_dock.moc"

// The Acquisition dock drives the simulated air motor off the GUI thread.
#include <qcustomplot.h>
#include <QElapsedTimer>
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
    QElapsedTimer clock;
    clock.start();
    QVERIFY2(dock->start(), qPrintable(dock->statusText()));
    QVERIFY(dock->isRunning());
    // Wait on state, not on the clock (issue 20, item 6): the live record has grown to 8
    // samples, shown at least 3 times on the way.
    const auto liveSamples = [&live] {
      return live.isEmpty() ? Eigen::Index(0) : live.last().at(0).value<TimeSeries>().size();
    };
    QTRY_VERIFY_WITH_TIMEOUT(live.count() >= 3 && liveSamples() >= 8, 30000);
    QVERIFY(window.dataPlot()->graph("y"));  // the live plot
    dock->stop();
    QVERIFY(finished.wait(5000));
    const double seconds = double(clock.elapsed()) / 1000.0;
    QVERIFY(!dock->isRunning());
    const auto record = finished.first().at(0).value<TimeSeries>();
    // What was shown is kept, and the run was paced (never ahead of 55 ms a sample) and
    // stopped long before its 600 s.
    QVERIFY(record.size() >= 8);
    QVERIFY2(double(record.size()) <= seconds / 0.055 + 2,
             qPrintable(QString("%1 samples in %2 s").arg(record.size()).arg(seconds)));
    QCOMPARE(window.data().size(), record.size());
    QCOMPARE(window.dataPlot()->graph("y")->data()->size(), int(record.size()));
    QCOMPARE(readCsv(finished.first().at(1).toString())->size(), record.size());
  }
};

QTEST_MAIN(TestAcquisitionDock)
#include "test_acquisition_dock.moc"

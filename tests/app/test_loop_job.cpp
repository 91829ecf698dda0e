// Running a loop off the GUI thread (app/workbench/loop_job.h).
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include "io/csv.h"
#include "test_plants.h"
#include "workbench/loop_job.h"

using namespace airmotor;
using airmotor::test::FirstOrderPlant;

class TestLoopJob : public QObject {
  Q_OBJECT

 private slots:
  void recordsEverySampleToMemoryAndDisk() {
    QTemporaryDir dir;
    LoopJob job;
    QSignalSpy finished(&job, &LoopJob::finished);
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(200, -1, 2);
    SampleLoopOptions options;
    options.samples = 200;
    const QString path = dir.filePath("run.csv");
    QVERIFY(job.start(std::make_unique<FirstOrderPlant>(), playSignal(u), options, path).ok());
    QVERIFY(job.isRunning());
    QVERIFY(finished.wait(10000));
    QVERIFY(!job.isRunning());
    const auto record = finished.first().at(0).value<TimeSeries>();
    const auto summary = finished.first().at(1).value<SampleLoopSummary>();
    QCOMPARE(summary.end, LoopEnd::Completed);
    QCOMPARE(record.size(), Eigen::Index(200));
    double y = 0;
    for (Eigen::Index k = 0; k < 200; ++k) {
      QCOMPARE(record.u()[k], u[k]);
      QCOMPARE(record.y()[k], y);
      y = 0.9 * y + 0.5 * u[k];
    }
    Result<TimeSeries> onDisk = readCsv(path);
    QVERIFY2(onDisk.ok(), onDisk.ok() ? "" : onDisk.message().c_str());
    QVERIFY(onDisk->u() == record.u());
    QVERIFY(onDisk->y() == record.y());
    QCOMPARE(onDisk->ts(), 0.01);
    // Both carry the plant's actuator (issue 19): input -1 .. 2 V, at rest at 0.
    QVERIFY(actuatorOf(record) == (Actuator{-1.0, 2.0, 0.0}));
    QVERIFY(actuatorOf(*onDisk) == (Actuator{-1.0, 2.0, 0.0}));
  }

  void stopKeepsWhatWasRecorded() {
    QTemporaryDir dir;
    LoopJob job;
    QSignalSpy finished(&job, &LoopJob::finished);
    QSignalSpy updated(&job, &LoopJob::updated);
    SampleLoopOptions options;
    options.samples = 100000;
    options.realtime = true;  // 0.01 s per sample: 1000 s if nobody stops it
    const QString path = dir.filePath("run.csv");
    QElapsedTimer clock;
    clock.start();
    QVERIFY(job.start(std::make_unique<FirstOrderPlant>(), playSignal(Eigen::VectorXd::Ones(1)),
                      options, path)
                .ok());
    // Wait on state, not on the clock (issue 20, item 6): 30 samples in, and the GUI told.
    QTRY_VERIFY_WITH_TIMEOUT(job.samplesDone() >= 30 && updated.count() >= 1, 30000);
    job.stop();
    QVERIFY(finished.wait(5000));
    const double seconds = double(clock.elapsed()) / 1000.0;
    const auto record = finished.first().at(0).value<TimeSeries>();
    QCOMPARE(finished.first().at(1).value<SampleLoopSummary>().end, LoopEnd::Cancelled);
    QVERIFY(record.size() >= 30);  // what was recorded before the stop is kept
    // Paced: never ahead of 0.01 s a sample, however late the machine; so the stop ended it.
    QVERIFY2(double(record.size()) <= seconds / 0.01 + 2,
             qPrintable(QString("%1 samples in %2 s").arg(record.size()).arg(seconds)));
    QCOMPARE(readCsv(path)->size(), record.size());
    // The GUI hears at most ~20 times a second however fast the samples come (100 a second
    // here): against the time it ran, a Qt coarse timer firing up to 5 % early.
    QVERIFY2(updated.count() <= seconds * 20 / 0.95 + 2,
             qPrintable(QString("%1 updates in %2 s").arg(updated.count()).arg(seconds)));
  }

  void aSecondStartWhileRunningIsRefused() {
    QTemporaryDir dir;
    LoopJob job;
    SampleLoopOptions options;
    options.samples = 1000;
    options.realtime = true;
    QVERIFY(job.start(std::make_unique<FirstOrderPlant>(), playSignal(Eigen::VectorXd::Ones(1)),
                      options, dir.filePath("a.csv"))
                .ok());
    Status again = job.start(std::make_unique<FirstOrderPlant>(),
                             playSignal(Eigen::VectorXd::Ones(1)), options, dir.filePath("b.csv"));
    QVERIFY(!again.ok());
    job.stop();
  }

  void anUnwritableRecordFileIsRefused() {
    LoopJob job;
    SampleLoopOptions options;
    options.samples = 10;
    Status s = job.start(std::make_unique<FirstOrderPlant>(), playSignal(Eigen::VectorXd::Ones(1)),
                         options, "/nonexistent-dir/run.csv");
    QVERIFY(!s.ok());
    QVERIFY(s.message().find("/nonexistent-dir/run.csv") != std::string::npos);
    QVERIFY(!job.isRunning());
  }
};

QTEST_MAIN(TestLoopJob)
#include "test_loop_job.moc"

// Background jobs (app/jobs/job.h) and the sampled loop on one (app/jobs/loop_job.h).
#include <QAbstractEventDispatcher>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif
#include <chrono>
#include <thread>
#include <vector>

#include "io/csv.h"
#include "jobs/job.h"
#include "jobs/loop_job.h"
#include "test_plants.h"

using namespace airmotor;
using airmotor::test::FirstOrderPlant;

class TestLoopJob : public QObject {
  Q_OBJECT

 private slots:
  // Job: what the work posts runs on the GUI thread, in order and all of it, before finished;
  // the work runs on a thread with Qt's event dispatcher (what a hardware backend needs).
  void aJobDeliversEverythingInOrderBeforeItFinishes() {
    Job job(nullptr, 20);
    QSignalSpy finished(&job, &Job::finished), failed(&job, &Job::failed);
    std::vector<int> seen;
    bool deliveredOnGuiThread = true, finishedAfterAll = false;
    std::atomic<bool> dispatcher{false}, offGuiThread{false};
    connect(&job, &Job::finished, this, [&] { finishedAfterAll = seen.size() == 1000; });
    QVERIFY(job.start([&](std::stop_token) {
      dispatcher = QAbstractEventDispatcher::instance() != nullptr;
      offGuiThread = QThread::currentThread() != qApp->thread();
      for (int i = 0; i < 1000; ++i)
        job.post([&, i] {
          deliveredOnGuiThread = deliveredOnGuiThread && QThread::currentThread() == qApp->thread();
          seen.push_back(i);
        });
      return Status{};
    }));
    QVERIFY(job.isRunning());
    QVERIFY(!job.start([](std::stop_token) { return Status{}; }));  // one at a time
    QVERIFY(finished.wait(10000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(failed.count(), 0);
    QVERIFY(!job.isRunning());
    QVERIFY(finishedAfterAll);
    QVERIFY(deliveredOnGuiThread);
    QVERIFY(dispatcher);
    QVERIFY(offGuiThread);
    for (int i = 0; i < 1000; ++i)
      QCOMPARE(seen[std::size_t(i)], i);
  }

  // Progress comes in batches at most every interval, however often the work posts.
  void aJobReportsAtABoundedRate() {
    Job job(nullptr, 100);
    QSignalSpy progressed(&job, &Job::progressed), finished(&job, &Job::finished);
    int delivered = 0;
    QElapsedTimer clock;
    clock.start();
    QVERIFY(job.start([&](std::stop_token) {
      const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
      while (std::chrono::steady_clock::now() < end) {
        job.post([&] { ++delivered; });
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      return Status{};
    }));
    QVERIFY(finished.wait(10000));
    const double elapsedMs = double(clock.elapsed());
    // One batch per 100 ms tick while it ran, and the last one at its end.
    QVERIFY2(
        progressed.count() <= int(elapsedMs / 100.0) + 2,
        qPrintable(QStringLiteral("%1 batches in %2 ms").arg(progressed.count()).arg(elapsedMs)));
    QVERIFY(progressed.count() >= 2);
    QVERIFY(delivered > progressed.count());  // many posts to a batch
  }

  // A work that fails reports its message once, and no finished.
  void aFailingJobReportsItsMessage() {
    Job job;
    QSignalSpy finished(&job, &Job::finished), failed(&job, &Job::failed);
    QVERIFY(job.start([](std::stop_token) { return Status{Error{"the device went away"}}; }));
    QVERIFY(failed.wait(10000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(failed.first().at(0).toString(), QStringLiteral("the device went away"));
    QCOMPARE(finished.count(), 0);
    QVERIFY(!job.isRunning());
    // And the job can run again.
    QVERIFY(job.start([](std::stop_token) { return Status{}; }));
    QVERIFY(finished.wait(10000));
  }

  // The destructor asks the work to stop and waits for it: the work sees its stop token and
  // nothing it posts runs afterwards.
  void destroyingAJobStopsAndWaitsForIt() {
    std::atomic<bool> started{false}, sawStop{false}, ended{false};
    {
      Job job;
      QVERIFY(job.start([&](std::stop_token stop) {
        started = true;
        while (!stop.stop_requested())
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        sawStop = true;
        job.post([] { QFAIL("a delivery ran after the job was destroyed"); });
        ended = true;
        return Status{};
      }));
      QTRY_VERIFY(started);
    }
    QVERIFY(sawStop);
    QVERIFY(ended);  // the destructor returned only after the work had
    QCoreApplication::processEvents();
  }

  // requestStop ends a work that honours its token, and finished follows.
  void aStoppedJobFinishes() {
    Job job;
    QSignalSpy finished(&job, &Job::finished);
    QVERIFY(job.start([](std::stop_token stop) {
      while (!stop.stop_requested())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return Status{};
    }));
    job.requestStop();
    QVERIFY(finished.wait(10000));
    QVERIFY(!job.isRunning());
  }

  // stopAndWait: the work's end is reported before it returns (what it posted, then finished).
  void stopAndWaitReportsTheEndAtOnce() {
    Job job;
    QSignalSpy finished(&job, &Job::finished);
    bool delivered = false;
    QVERIFY(job.start([&](std::stop_token stop) {
      while (!stop.stop_requested())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      job.post([&] { delivered = true; });
      return Status{};
    }));
    job.stopAndWait();
    QVERIFY(delivered);
    QCOMPARE(finished.count(), 1);
    QVERIFY(!job.isRunning());
    // The thread's queued end is not reported again, not even once a second run has started.
    QVERIFY(job.start([](std::stop_token stop) {
      while (!stop.stop_requested())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return Status{};
    }));
    QCoreApplication::processEvents();
    QCOMPARE(finished.count(), 1);
    QVERIFY(job.isRunning());
    job.requestStop();
    QVERIFY(finished.wait(10000));
    QCOMPARE(finished.count(), 2);
  }

  // startTask: the value computed on the job's thread reaches `done` on this thread once, as
  // the job ends, with the job free again (done may start the next task).
  void aTaskDeliversItsValueAsTheJobEnds() {
    Job job;
    QSignalSpy finished(&job, &Job::finished);
    std::vector<int> got;
    Qt::HANDLE worker = nullptr;
    QVERIFY(startTask(
        job,
        [&] {
          worker = QThread::currentThreadId();
          return 41;
        },
        [&](int v) {
          QVERIFY(!job.isRunning());
          QCOMPARE(QThread::currentThread(), QCoreApplication::instance()->thread());
          got.push_back(v);
          if (got.size() == 1)
            QVERIFY(startTask(
                job, [] { return 42; }, [&](int w) { got.push_back(w); }));
        }));
    QTRY_COMPARE(got.size(), std::size_t(2));
    QCOMPARE(got, (std::vector<int>{41, 42}));
    QVERIFY(worker != QThread::currentThreadId());
    QCOMPARE(finished.count(), 2);
    QVERIFY(!job.isRunning());
  }

  // A task refused because the job is busy never delivers, not even when the running one ends.
  void aRefusedTaskNeverDelivers() {
    Job job;
    std::atomic<bool> release{false};
    int first = 0, second = 0;
    QVERIFY(startTask(
        job,
        [&] {
          while (!release)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          return 1;
        },
        [&](int) { ++first; }));
    QVERIFY(!startTask(
        job, [] { return 2; }, [&](int) { ++second; }));
    release = true;
    QTRY_COMPARE(first, 1);
    QCoreApplication::processEvents();
    QCOMPARE(second, 0);
    QCOMPARE(first, 1);
  }

  // stopAndWait waits for a task (it has no stop token) and delivers its value before returning.
  void stopAndWaitDeliversATasksValue() {
    Job job;
    std::atomic<bool> started{false};
    QString got;
    QVERIFY(startTask(
        job,
        [&] {
          started = true;
          // Work that takes a while, so that stopAndWait has a running task to wait for (the
          // sleeps in the other works here are their pace between looks at a stop token).
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          return QStringLiteral("written");
        },
        [&](const QString& v) { got = v; }));
    QTRY_VERIFY(started);
    job.stopAndWait();
    QCOMPARE(got, QStringLiteral("written"));
  }

  // A background job's thread runs at a lower priority than the GUI (Linux: nice +10), and so
  // do the threads it starts (the training's worker team); a normal job's at the process's.
  void aBackgroundJobYieldsTheCores() {
#if defined(__linux__)
    const int base = getpriority(PRIO_PROCESS, 0);
    auto niceOfJob = [](Job::Priority priority) {
      Job job;
      job.setPriority(priority);
      std::atomic<int> own{-100}, child{-100};
      QSignalSpy finished(&job, &Job::finished);
      job.start([&](std::stop_token) {
        own = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
        std::thread([&] { child = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())); }).join();
        return Status{};
      });
      finished.wait(10000);
      return std::pair<int, int>(own, child);
    };
    const auto [normal, normalChild] = niceOfJob(Job::Priority::Normal);
    QCOMPARE(normal, base);
    QCOMPARE(normalChild, base);
    const auto [background, backgroundChild] = niceOfJob(Job::Priority::Background);
    QCOMPARE(background, std::min(base + 10, 19));
    QCOMPARE(backgroundChild, background);
    QCOMPARE(getpriority(PRIO_PROCESS, 0), base);  // the GUI thread keeps its own
#else
    QSKIP("thread priorities are checked on Linux");
#endif
  }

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

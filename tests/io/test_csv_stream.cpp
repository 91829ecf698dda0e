// Writing a record as it arrives (io/csv_stream.h).
#include <QTemporaryDir>
#include <QtTest>

#include "io/csv.h"
#include "io/csv_stream.h"

using namespace airmotor;

namespace {

TimeSeries layout() {
  return TimeSeries::create(0.055, {{"u", "counts", Eigen::VectorXd(0)}},
                            {{"y", "rev/min", Eigen::VectorXd(0)}})
      .value()
      .withMetadata("source", "test");
}

}  // namespace

class TestCsvStream : public QObject {
  Q_OBJECT

 private slots:
  // Every row appended is in the file once flushed, before the writer is closed.
  void rowsAreOnDiskWhileRecording() {
    QTemporaryDir dir;
    const QString path = dir.filePath("rec.csv");
    auto writer = CsvStreamWriter::open(path, layout(), /*flushInterval=*/0.0);
    QVERIFY(writer.ok());
    for (int k = 0; k < 100; ++k) {
      const double row[] = {-850.0 + k, 3.5 * k};
      QVERIFY((*writer)->append(k * 0.055, row).ok());
    }
    Result<TimeSeries> sofar = readCsv(path);  // another reader, writer still open
    QVERIFY2(sofar.ok(), sofar.ok() ? "" : sofar.message().c_str());
    QCOMPARE(sofar->size(), Eigen::Index(100));
    QCOMPARE(sofar->ts(), 0.055);
    QCOMPARE(sofar->u()[99], -751.0);
    QCOMPARE(sofar->y()[99], 346.5);
    QCOMPARE(sofar->outputs().front().unit, std::string("rev/min"));
    QCOMPARE(sofar->metadata().at("source"), std::string("test"));
    QVERIFY((*writer)->close().ok());
    QCOMPARE((*writer)->rows(), 100LL);
  }

  void destroyingTheWriterKeepsTheRows() {
    QTemporaryDir dir;
    const QString path = dir.filePath("rec.csv");
    {
      auto writer = CsvStreamWriter::open(path, layout(), 10.0);
      QVERIFY(writer.ok());
      const double row[] = {1.0, 2.0};
      QVERIFY((*writer)->append(0.0, row).ok());
      QVERIFY((*writer)->append(0.055, row).ok());
    }
    QCOMPARE(readCsv(path)->size(), Eigen::Index(2));
  }

  void errorsNameTheFile() {
    auto bad = CsvStreamWriter::open("/nonexistent-dir/rec.csv", layout());
    QVERIFY(!bad.ok());
    QVERIFY(bad.message().find("/nonexistent-dir/rec.csv") != std::string::npos);
    QTemporaryDir dir;
    auto writer = CsvStreamWriter::open(dir.filePath("rec.csv"), layout());
    const double three[] = {1, 2, 3};
    Status wrong = (*writer)->append(0.0, three);
    QVERIFY(!wrong.ok());
    QVERIFY(wrong.message().find("rec.csv") != std::string::npos);
    QVERIFY(wrong.message().find("needs 2 values") != std::string::npos);
    QVERIFY((*writer)->close().ok());
    const double two[] = {1, 2};
    QVERIFY(!(*writer)->append(0.0, two).ok());
  }
};

QTEST_APPLESS_MAIN(TestCsvStream)
#include "test_csv_stream.moc"

// Issue 17, item 3: the malformed files of ../shared/repro (tests/repro_cases.h) read the way
// the workbench reads them -- a model loaded into the Control dock, a data file opened, a
// project opened, a simulator preset added to the Acquisition dock, a rig profile named in a
// Hardware panel -- are refused with a message naming the file and the field, in process,
// without a large allocation or a second of processor time. A project keeps what it can: the
// record or model at fault is named in a warning, the rest opens.
#include <sys/resource.h>

#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>
#include <QtTest>
#include <iterator>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "repro_cases.h"
#include "workbench/main_window.h"

using namespace airmotor;
using namespace airmotor::test;

namespace {

struct Usage {
  double cpuSeconds = 0.0;  // this process, every thread
  long maxRssKb = 0;
};

Usage usageNow() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return {double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) +
              double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec),
          u.ru_maxrss};
}

// The text of the warning box open on top of `window` (closing it), or "" when there is none.
QString takeWarning(QWidget& window) {
  QString text;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (box && box->isVisible() && box->parentWidget() == &window) {
      text += box->text();
      box->close();
    }
  }
  return text;
}

}  // namespace

class TestReproFiles : public QObject {
  Q_OBJECT

 private slots:
  void refusedByTheWorkbench_data() {
    QTest::addColumn<int>("row");
    for (int i = 0; i < int(std::size(kReproCases)); ++i)
      QTest::newRow(kReproCases[i].file) << i;
  }
  void refusedByTheWorkbench() {
    QFETCH(int, row);
    const ReproCase& c = kReproCases[row];
    const QString file = reproFile(c.file);
    const QString field = QString::fromLatin1(c.field);
    const Usage before = usageNow();
    QString message;
    switch (c.load) {
      case ReproLoad::Model: {
        QVERIFY(!window_.controlDock()->loadModel(file, 0.055));
        message = window_.controlDock()->statusText();
        break;
      }
      case ReproLoad::Data: {
        QSignalSpy failed(&window_, &MainWindow::loadFailed);
        window_.loadData(file, CsvReadOptions{});
        QVERIFY(failed.count() == 1 || failed.wait(20000));
        message = failed[0][0].toString();
        QVERIFY(!takeWarning(window_).isEmpty());
        break;
      }
      case ReproLoad::Preset: {
        QVERIFY(!window_.acquisitionDock()->addPlant("sim:" + file));
        message = window_.acquisitionDock()->statusText();
        break;
      }
      case ReproLoad::Rig: {
        HardwarePanel* panel = window_.acquisitionDock()->hardwarePanel();
        panel->setProfileFile(file);
        Result<RigProfile> profile = panel->profile();
        QVERIFY(!profile.ok());
        message = QString::fromStdString(profile.message());
        panel->setProfileFile(QString());
        break;
      }
      case ReproLoad::Project: {
        QSignalSpy opened(&window_, &MainWindow::projectOpened);
        window_.openProject(file);
        QVERIFY(opened.wait(20000));
        message = takeWarning(window_);
        // What the file holds besides the damage is there: the data sets that read, every
        // readable model (none here), the models' problems named.
        std::vector<std::string> names;
        for (const ProjectSeries& s : window_.dataSets())
          names.push_back(s.name);
        const bool badRecord = QString::fromLatin1(c.file).contains("chunk_rows");
        const std::vector<std::string> expected =
            badRecord ? std::vector<std::string>{"aprbs on sim:medium"}
                      : std::vector<std::string>{"prbs on sim:low", "aprbs on sim:medium"};
        QCOMPARE(names, expected);
        QVERIFY(window_.trainingDock()->models().empty());
        if (field.isEmpty()) {
          // The version 1 file without checksums: nothing to tell (tests/repro_cases.h).
          QVERIFY2(message.isEmpty(), qPrintable(message));
        } else {
          QVERIFY2(
              message.contains(badRecord ? "data set 'prbs on sim:low'" : "model 'elman-huge'"),
              qPrintable(message));
        }
        break;
      }
    }
    if (!field.isEmpty()) {
      QVERIFY2(message.contains(file), qPrintable(message));
      QVERIFY2(message.contains(field), qPrintable(message));
    }
    const Usage after = usageNow();
    qInfo("%.3f s processor, resident peak +%ld kB: %s", after.cpuSeconds - before.cpuSeconds,
          after.maxRssKb - before.maxRssKb, qPrintable(message.simplified().left(160)));
    if (!kSanitized) {
      QVERIFY2(after.cpuSeconds - before.cpuSeconds < 1.0,
               qPrintable(QStringLiteral("%1 s").arg(after.cpuSeconds - before.cpuSeconds)));
      QVERIFY2(after.maxRssKb - before.maxRssKb < 100 * 1024,
               qPrintable(QStringLiteral("+%1 kB").arg(after.maxRssKb - before.maxRssKb)));
    }
  }

 private:
  MainWindow window_;
};

QTEST_MAIN(TestReproFiles)
#include "test_repro_files.moc"

#include <qcustomplot.h>
#include <QComboBox>
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "excitation/excitation_designer.h"
#include "io/csv.h"
#include "plot/time_series_plot.h"

using namespace airmotor;

class TestExcitationDesigner : public QObject {
  Q_OBJECT

 private slots:
  void studyPresetGivesTheStudysPrbs() {
    ExcitationDesigner designer;
    auto* preset = designer.findChild<QComboBox*>();
    QVERIFY(preset);
    QSignalSpy changed(&designer, &ExcitationDesigner::signalChanged);
    preset->setCurrentIndex(1);
    emit preset->activated(1);
    QVERIFY(!changed.isEmpty());
    const ExcitationSpec spec = designer.spec();
    QCOMPARE(spec.kind, SignalKind::Prbs);
    QCOMPARE(spec.min, -850.0);
    QCOMPARE(spec.max, -650.0);
    QCOMPARE(spec.ts, 0.055);
    const TimeSeries& s = designer.signal();
    QCOMPARE(s.size(), Eigen::Index(1000));
    QCOMPARE(s.inputs().front().unit, std::string("counts"));
    int highs = 0;
    for (Eigen::Index k = 0; k < s.size(); ++k) {
      QVERIFY(s.u()[k] == -850.0 || s.u()[k] == -650.0);
      highs += s.u()[k] == -650.0;
    }
    QVERIFY(highs > 300 && highs < 700);
    QCOMPARE(designer.preview()->graph("u")->data()->size(), 1000);
    QVERIFY(designer.statusText().contains("period"));
  }

  // Issue 19: the multi-level PRBS is a choice of the Signal box; its Levels box sets how many
  // equally spaced levels the signal visits.
  void multilevelPrbsFromTheSignalBox() {
    ExcitationDesigner designer;
    ExcitationSpec spec;
    spec.samples = 2000;
    spec.min = -850;
    spec.max = -650;
    spec.clockPeriod = 5;
    designer.setSpec(spec);
    const QList<QComboBox*> boxes = designer.findChildren<QComboBox*>();
    QComboBox* kind = nullptr;
    QComboBox* levels = nullptr;
    for (QComboBox* b : boxes) {
      if (b->findData(int(SignalKind::MultilevelPrbs)) >= 0) kind = b;
      if (b->findData(7) >= 0 && b->count() == 3) levels = b;
    }
    QVERIFY(kind && levels);
    kind->setCurrentIndex(kind->findData(int(SignalKind::MultilevelPrbs)));
    levels->setCurrentIndex(levels->findData(3));
    QCOMPARE(designer.spec().kind, SignalKind::MultilevelPrbs);
    QCOMPARE(designer.spec().levels, 3);
    const Eigen::VectorXd u = designer.signal().u();
    QCOMPARE(std::set<double>(u.data(), u.data() + u.size()), (std::set<double>{-850, -750, -650}));
    QVERIFY2(designer.statusText().contains("3 levels"), qPrintable(designer.statusText()));
  }

  void invalidParametersKeepTheLastSignal() {
    ExcitationDesigner designer;
    ExcitationSpec spec;
    spec.kind = SignalKind::Aprbs;
    spec.samples = 400;
    spec.ts = 0.1;
    designer.setSpec(spec);
    QCOMPARE(designer.signal().size(), Eigen::Index(400));
    spec.holdMin = 3.0;
    spec.holdMax = 1.0;
    spec.samples = 500;
    designer.setSpec(spec);
    QVERIFY(designer.statusText().startsWith("Cannot generate"));
    QVERIFY2(designer.statusText().contains("hold"), qPrintable(designer.statusText()));
    QCOMPARE(designer.signal().size(), Eigen::Index(400));
  }

  void savedCsvReadsBackExactly() {
    QTemporaryDir dir;
    ExcitationDesigner designer;
    ExcitationSpec spec;
    spec.kind = SignalKind::Multisine;
    spec.samples = 256;
    spec.ts = 0.01;
    spec.min = -2;
    spec.max = 3;
    designer.setUnit("V");
    designer.setSpec(spec);
    const QString path = dir.filePath("ms.csv");
    QCOMPARE(designer.saveCsv(path), QString());
    CsvReadOptions options;
    options.outputColumns.clear();
    Result<TimeSeries> back = readCsv(path, options);
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->size(), Eigen::Index(256));
    QCOMPARE(back->ts(), 0.01);
    QCOMPARE(back->inputs().front().unit, std::string("V"));
    QVERIFY(back->u() == designer.signal().u());
    QCOMPARE(back->u().minCoeff(), -2.0);
    QCOMPARE(back->u().maxCoeff(), 3.0);
  }
};

QTEST_MAIN(TestExcitationDesigner)
#include "test_excitation_designer.moc"

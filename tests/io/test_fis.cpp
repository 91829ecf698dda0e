// ANFIS models as .fis files (io/fis.h): a written and re-read model predicts bit for bit the
// same; a .fis as MATLAB writes it evaluates to hand-computed values; bad files name the line.
#include <QtTest>
#include <cmath>

#include "common/random.h"
#include "io/fis.h"
#include "test_support.h"
#include "train/fit.h"

using namespace airmotor;

namespace {

TimeSeries record(Eigen::Index n) {
  Random random(3);
  Eigen::VectorXd u(n), y(n);
  double state = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    u[k] = random.uniform(-850, -650);
    state = 0.8 * state + 0.2 * std::tanh((-u[k] - 700) / 80.0) * 380;
    y[k] = state;
  }
  return TimeSeries::create(0.055, {{"u", "counts", u}}, {{"y", "rev/min", y}}).value();
}

// MATLAB's style: comments, a shared constant output MF, default methods spelled out.
const char* kHandWritten = R"(% written by hand in MATLAB's format
[System]
Name='demo'
Type='sugeno'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='speed'
Range=[0 10]
NumMFs=2
MF1='low':'gaussmf',[2 0]
MF2='high':'trimf',[0 10 20]

[Input2]
Name='command'
Range=[-1 1]
NumMFs=1
MF1='any':'gbellmf',[1 2 0]

[Output1]
Name='out'
Range=[0 1]
NumMFs=2
MF1='a':'linear',[1 2 3]
MF2='b':'constant',[5]

[Rules]
1 1, 1 (1) : 1
2 1, 2 (1) : 1
)";

}  // namespace

class TestFis : public QObject {
  Q_OBJECT

 private slots:
  void roundTripPredictsIdentically() {
    const TimeSeries data = record(300);
    FitOptions o;
    o.model = ModelKind::Anfis;
    o.force = true;  // a short record on purpose: past the ANFIS size rule (issue 18)
    o.algorithm = Algorithm::Hybrid;
    o.epochs = 10;
    Result<FitResult> fit = fitModel(data.slice(0, 200), nullptr, o);
    QVERIFY(fit.ok());
    const auto& model = dynamic_cast<const NarxAnfis&>(*fit->model);
    Result<NarxAnfis> back = parseFis(fisText(model), "m.fis");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->structure().ny, 2);
    QCOMPARE(back->structure().nu, 2);
    QCOMPARE(back->structure().nk, 1);
    QVERIFY(back->parameters() == model.parameters());  // bit for bit (17 digits)
    QVERIFY(back->anfis().rangeLow() == model.anfis().rangeLow());
    QVERIFY(back->predictOsa(data) == model.predictOsa(data));
    QVERIFY(back->simulate(data) == model.simulate(data));
  }

  void matlabStyleFileEvaluatesByHand() {
    Result<NarxAnfis> m = parseFis(kHandWritten, "demo.fis");
    QVERIFY2(m.ok(), m.ok() ? "" : m.message().c_str());
    // Names that are not regressor names: a static map of two inputs.
    QCOMPARE(m->structure().ny, 0);
    QCOMPARE(m->structure().inputs, 2);
    // x = (4, 0.5): w1 = exp(-16/8) * 1/(1+0.5^4), w2 = 0.4 * 1/(1+0.5^4);
    // f1 = 4 + 2*0.5 + 3 = 8, f2 = 5; out = (w1 f1 + w2 f2) / (w1 + w2).
    const double bell = 1.0 / (1.0 + std::pow(0.5, 4));
    const double w1 = std::exp(-2.0) * bell, w2 = 0.4 * bell;
    const double expected = (w1 * 8.0 + w2 * 5.0) / (w1 + w2);
    const double x[2] = {4.0, 0.5};
    QVERIFY(std::abs(m->anfis().evaluate(x) - expected) < 1e-14);
    // Outside the range the input is clipped, as evalfis does: speed 12 counts as 10.
    const double outside[2] = {12.0, 0.5}, edge[2] = {10.0, 0.5};
    QCOMPARE(m->anfis().evaluate(outside), m->anfis().evaluate(edge));
  }

  void badFilesNameTheLine_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("says");
    QTest::newRow("mamdani") << "Type='sugeno'"
                             << "Type='mamdani'" << 4 << "sugeno";
    QTest::newRow("don't care") << "2 1, 2 (1) : 1"
                                << "0 1, 2 (1) : 1" << 37 << "don't-care";
    QTest::newRow("weight") << "2 1, 2 (1) : 1"
                            << "2 1, 2 (0.5) : 1" << 37 << "weights";
    QTest::newRow("or rule") << "2 1, 2 (1) : 1"
                             << "2 1, 2 (1) : 2" << 37 << "AND";
    QTest::newRow("mf type") << "'trimf',[0 10 20]"
                             << "'sigmf',[0 10]" << 20 << "sigmf";
    QTest::newRow("mf params") << "'gaussmf',[2 0]"
                               << "'gaussmf',[2]" << 19 << "parameters";
    QTest::newRow("bad width") << "'gaussmf',[2 0]"
                               << "'gaussmf',[-2 0]" << 19 << "sigma";
    QTest::newRow("range") << "Range=[0 10]"
                           << "Range=[10 0]" << 17 << "Range";
    QTest::newRow("output index") << "2 1, 2 (1) : 1"
                                  << "2 1, 7 (1) : 1" << 37 << "output MF";
    // Issue 17, item 3: counts and lags beyond their ranges, before anything is sized by them.
    QTest::newRow("NumInputs 1e9") << "NumInputs=2"
                                   << "NumInputs=1000000000" << 6 << "from 1 to 1000";
    QTest::newRow("lag 10001") << "Name='command'"
                               << "Name='u(k-10001)'" << 23 << "the lag 10001 is beyond";
    QTest::newRow("lag beyond int") << "Name='command'"
                                    << "Name='u(k-99999999999)'" << 23 << "the lag 99999999999";
  }

  void badFilesNameTheLine() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(int, line);
    QFETCH(QString, says);
    QByteArray text(kHandWritten);
    QVERIFY(text.contains(from.toUtf8()));
    text.replace(from.toUtf8(), to.toUtf8());
    Result<NarxAnfis> m = parseFis(text, "bad.fis");
    QVERIFY(!m.ok());
    QVERIFY2(
        QString::fromStdString(m.message()).startsWith(QStringLiteral("bad.fis:%1:").arg(line)),
        m.message().c_str());
    QVERIFY2(QString::fromStdString(m.message()).contains(says), m.message().c_str());
  }

  void notAFisFile() {
    Result<NarxAnfis> m = parseFis("hello", "x.fis");
    QVERIFY(!m.ok());
    QVERIFY(m.message().find("[System]") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestFis)
#include "test_fis.moc"

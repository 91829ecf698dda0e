// Several records of one experiment set (issue 22, item 2; docs/validation.md section 6). The
// issue's truth: a record cut in two trains to the same model as the single record once the
// single record's regressor rows that straddle the cut are left out (bit-exact for ARX least
// squares and for Levenberg-Marquardt from the same seed), and to a different one, correctly,
// where the naive join would pair the end of one run with the start of the next; free runs,
// k-step runs, Elman contexts and correlation lags start afresh on every record.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/random.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx.h"
#include "model/narx_mlp.h"
#include "signal/records.h"
#include "signal/split.h"
#include "test_models.h"
#include "train/fit.h"
#include "train/levenberg_marquardt.h"
#include "train/stacked_problem.h"
#include "validate/correlation.h"
#include "validate/metrics.h"
#include "validate/prediction.h"
#include "validate/validation.h"

using namespace airmotor;
using airmotor::test::Kind;

Q_DECLARE_METATYPE(airmotor::test::Kind)

namespace {

// A noise-free record of y(k) = a1 y(k-1) + a2 y(k-2) + b1 u(k-1) + b2 u(k-2) + c from y(0) =
// y(1) = y0, on an input of random steps in [lo, hi).
TimeSeries linearRecord(Eigen::Index n, std::uint64_t seed, double y0, double lo, double hi) {
  Random random(seed);
  Eigen::VectorXd u(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k)
    u(k) = k % 4 == 0 || k == 0 ? random.uniform(lo, hi) : u(k - 1);
  y(0) = y(1) = y0;
  for (Eigen::Index k = 2; k < n; ++k)
    y(k) = 1.2 * y(k - 1) - 0.5 * y(k - 2) + 0.7 * u(k - 1) + 0.3 * u(k - 2) + 0.25;
  return TimeSeries::create(0.1, {{"u", "V", u}}, {{"y", "rev/min", y}}).value();
}

// `record` cut at sample `join` into the records A and B.
RecordSet cutAt(const TimeSeries& record, Eigen::Index join) {
  return RecordSet::create({Record{record.slice(0, join), "A", 0},
                            Record{record.slice(join, record.size() - join), "B", join}})
      .value();
}

// The rows of the single record's regressors (or targets) that do not straddle `join`: row r is
// sample maxLag + r, and samples join .. join + maxLag - 1 reach back across it.
Eigen::MatrixXd withoutJoinRows(const Eigen::MatrixXd& x, Eigen::Index join, int maxLag) {
  const Eigen::Index cut = join - maxLag;  // the first straddling row
  Eigen::MatrixXd out(x.rows() - maxLag, x.cols());
  out << x.topRows(cut), x.bottomRows(x.rows() - cut - maxLag);
  return out;
}

double largestDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() ? (a - b).cwiseAbs().maxCoeff()
                              : std::numeric_limits<double>::infinity();
}

Eigen::VectorXd endToEnd(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd out(a.size() + b.size());
  out << a, b;
  return out;
}

}  // namespace

class TestRecords : public QObject {
  Q_OBJECT

 private slots:
  // The records of one set share their columns, units and sample time; a refusal names the
  // record and the column (or both sample times).
  void refusesRecordsThatDoNotMatch_data() {
    QTest::addColumn<QString>("input");
    QTest::addColumn<QString>("unit");
    QTest::addColumn<QString>("output");
    QTest::addColumn<double>("ts");
    QTest::addColumn<QString>("expected");  // "" = accepted; else words the message must hold
    QTest::newRow("same") << "u"
                          << "V"
                          << "y" << 0.1 << "";
    QTest::newRow("ts within 0.1 %") << "u"
                                     << "V"
                                     << "y" << 0.10009 << "";
    QTest::newRow("ts 1 % off") << "u"
                                << "V"
                                << "y" << 0.101 << "run2.csv|0.101|0.1";
    QTest::newRow("input name") << "p"
                                << "V"
                                << "y" << 0.1 << "run2.csv|input|(p)|(u)";
    QTest::newRow("output name") << "u"
                                 << "V"
                                 << "z" << 0.1 << "run2.csv|output|(z)|(y)";
    QTest::newRow("unit") << "u"
                          << "mV"
                          << "y" << 0.1 << "run2.csv|'u'|mV|V";
  }
  void refusesRecordsThatDoNotMatch() {
    QFETCH(QString, input);
    QFETCH(QString, unit);
    QFETCH(QString, output);
    QFETCH(double, ts);
    QFETCH(QString, expected);
    const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
    const TimeSeries first = TimeSeries::create(0.1, {{"u", "V", v}}, {{"y", "", v}}).value();
    const TimeSeries second = TimeSeries::create(ts, {{input.toStdString(), unit.toStdString(), v}},
                                                 {{output.toStdString(), "", v}})
                                  .value();
    Result<RecordSet> set =
        RecordSet::create({Record{first, "run1.csv", 0}, Record{second, "run2.csv", 0}});
    if (expected.isEmpty()) {
      QVERIFY2(set.ok(), set.ok() ? "" : set.message().c_str());
      return;
    }
    QVERIFY(!set.ok());
    for (const QString& word : expected.split('|'))
      QVERIFY2(QString::fromStdString(set.message()).contains(word), set.message().c_str());
  }

  // slice() numbers the samples over the records end to end; each piece keeps its record's name
  // and where it lay in it. The split and the hold-out cut that sequence; on one record they are
  // the TimeSeries functions themselves.
  void splitsCutTheRecordsEndToEnd() {
    const TimeSeries r = linearRecord(150, 3, 0.0, -1.0, 1.0);
    const RecordSet set = cutAt(r, 100);
    const RecordSet middle = set.slice(90, 20);
    QCOMPARE(middle.size(), std::size_t(2));
    QCOMPARE(middle[0].name, std::string("A"));
    QCOMPARE(middle[0].first, Eigen::Index(90));
    QCOMPARE(middle[0].data.size(), Eigen::Index(10));
    QCOMPARE(middle[1].first, Eigen::Index(100));
    QCOMPARE(middle[1].data.size(), Eigen::Index(10));
    QCOMPARE(middle[1].data.y()(0), r.y()(100));

    Result<RecordSplit> half = splitByFraction(set, 0.5);  // 75 of 150: inside A
    QVERIFY(half.ok());
    QCOMPARE(half->estimation.size(), std::size_t(1));
    QCOMPARE(half->estimation.samples(), Eigen::Index(75));
    QCOMPARE(half->test.size(), std::size_t(2));
    QCOMPARE(half->test[0].first, Eigen::Index(75));
    QCOMPARE(half->test[1].name, std::string("B"));

    Result<HoldoutRecords> held = splitHoldout(set, 0.2, 2);  // the last 30: inside B
    QVERIFY(held.ok());
    QCOMPARE(held->train.samples(), Eigen::Index(120));
    QCOMPARE(held->held.size(), std::size_t(1));
    QCOMPARE(held->held[0].first, Eigen::Index(120));
    // Too few rows in a part: the held-out 2 samples of a record leave no regressor row.
    QVERIFY(!splitHoldout(set.slice(0, 103), 0.03, 2).ok());

    // One record: the TimeSeries split, bit for bit.
    const RecordSet one(r, "r.csv");
    Result<RecordSplit> a = splitByFraction(one, 0.29);
    Result<DataSplit> b = splitByFraction(r, 0.29);
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(a->estimation.front().y(), b->estimation.y());
    QCOMPARE(a->test.front().y(), b->test.y());
    QCOMPARE(a->test[0].first, b->estimation.size());
    Result<HoldoutRecords> c = splitHoldout(one, 0.2, 2);
    Result<HoldoutSplit> d = splitHoldout(r, 0.2, 2);
    QVERIFY(c.ok() && d.ok());
    QCOMPARE(c->held.front().y(), d->held.y());
    QCOMPARE(splitHoldout(one, 0.001, 2).message(), splitHoldout(r, 0.001, 2).message());
  }

  // The stacked regressors of a record cut in two are the single record's without the rows
  // that reach back across the cut (the first maxLag samples of B only seed B's rows).
  void stackedRegressorsLeaveOutTheJoin_data() {
    QTest::addColumn<int>("ny");
    QTest::addColumn<int>("nu");
    QTest::addColumn<int>("nk");
    QTest::newRow("ny1 nu1 nk1") << 1 << 1 << 1;
    QTest::newRow("ny2 nu2 nk1") << 2 << 2 << 1;
    QTest::newRow("ny3 nu2 nk2") << 3 << 2 << 2;
    QTest::newRow("static map ny0 nu1 nk0") << 0 << 1 << 0;
  }
  void stackedRegressorsLeaveOutTheJoin() {
    QFETCH(int, ny);
    QFETCH(int, nu);
    QFETCH(int, nk);
    const NarxStructure s{ny, nu, nk, 1};
    const TimeSeries r = linearRecord(60, 5, 0.3, -1.0, 1.0);
    const Eigen::Index join = 25;
    Eigen::MatrixXd x;
    Eigen::VectorXd t;
    stackedNarxRegressors(s, cutAt(r, join), nullptr, x, t);
    const Eigen::MatrixXd full = narxRegressors(s, r.inputMatrix(), r.y());
    const Eigen::VectorXd targets = narxTargets(s, r.y());
    QCOMPARE(x, withoutJoinRows(full, join, s.maxLag()));
    QCOMPARE(t, Eigen::VectorXd(withoutJoinRows(targets, join, s.maxLag())));
  }

  // Truth (a), ARX: the least squares on two records is the single record's on its rows without
  // the straddling ones, bit for bit (the same matrix, the same QR).
  void arxOnTwoRecordsIsTheSingleRecordWithoutTheJoinRows_data() {
    QTest::addColumn<int>("ny");
    QTest::addColumn<int>("nu");
    QTest::newRow("ny2 nu2") << 2 << 2;
    QTest::newRow("ny1 nu3") << 1 << 3;
  }
  void arxOnTwoRecordsIsTheSingleRecordWithoutTheJoinRows() {
    QFETCH(int, ny);
    QFETCH(int, nu);
    const NarxStructure s{ny, nu, 1, 1};
    TimeSeries r = linearRecord(200, 8, 0.0, -1.0, 1.0);
    Random random(2);  // noise, so that no fit is exact and every row counts
    Eigen::VectorXd y = r.y();
    for (Eigen::Index k = 0; k < y.size(); ++k)
      y(k) += 0.05 * random.uniform(-1.0, 1.0);
    r = r.withChannels(r.inputs(), {{"y", "rev/min", y}}).value();
    const Eigen::Index join = 120;
    Result<ArxModel> two = ArxModel::fit(s, cutAt(r, join));
    QVERIFY2(two.ok(), two.ok() ? "" : two.message().c_str());

    const Normalisation n = Normalisation::fit(r);
    const Eigen::VectorXd yn = normalisedOutput(n, r);
    Eigen::MatrixXd x =
        withoutJoinRows(narxRegressors(s, normalisedInputs(n, r), yn), join, s.maxLag());
    x.conservativeResize(Eigen::NoChange, x.cols() + 1);
    x.col(x.cols() - 1).setOnes();
    const Eigen::VectorXd t = withoutJoinRows(narxTargets(s, yn), join, s.maxLag());
    const Eigen::VectorXd expected = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(x).solve(t);
    QCOMPARE(two->coefficients(), expected);
    // With the straddling rows (the single record) the fit is another one.
    QVERIFY(largestDifference(ArxModel::fit(s, r)->coefficients(), expected) > 0.0);
  }

  // Truth (a), Levenberg-Marquardt: from the same seed, fitModel on two records trains exactly as
  // LM on the single record's rows without the straddling ones, for either damping rule.
  void lmOnTwoRecordsIsTheSingleRecordWithoutTheJoinRows_data() {
    QTest::addColumn<int>("strategy");
    QTest::newRow("trainlm") << int(LmStrategy::Trainlm);
    QTest::newRow("trust-region") << int(LmStrategy::TrustRegion);
  }
  void lmOnTwoRecordsIsTheSingleRecordWithoutTheJoinRows() {
    QFETCH(int, strategy);
    Random random(4);
    const TimeSeries r = test::plantRecord(random, 240, 1);
    const Eigen::Index join = 130;
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {4};
    o.epochs = 15;
    o.seed = 9;
    o.threads = 1;
    o.lmStrategy = LmStrategy(strategy);
    Result<FitResult> fit = fitModel(cutAt(r, join), nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());

    MlpOptions network;
    network.hidden = o.hidden;
    NarxMlp model = NarxMlp::create(o.structure, network, Normalisation::fit(r), o.seed).value();
    NarxMlpProblem full = NarxMlpProblem::create(model, r).value();
    const int lag = o.structure.maxLag();
    NarxMlpProblem rows(model.mlp(), withoutJoinRows(full.regressors(), join, lag),
                        withoutJoinRows(full.targets(), join, lag));
    LevenbergMarquardtOptions lm;
    lm.strategy = o.lmStrategy;
    lm.maxEpochs = o.epochs;
    lm.threads = 1;
    const TrainingSummary summary = trainLevenbergMarquardt(rows, nullptr, lm);
    QCOMPARE(fit->summary.epochs, summary.epochs);
    const double d = largestDifference(fit->model->parameters(), rows.parameters());
    QVERIFY2(d <= 1e-12, qPrintable(QString("largest weight difference %1").arg(d)));
  }

  // Truth (b): two runs of a known difference equation from different initial conditions. Fitted
  // as two records, ARX recovers its coefficients exactly; joined into one record, the rows across
  // the join (the end of run 1 as the past of run 2's start) pull it away.
  void arxRecoversTheEquationOnlyFromTheRecords() {
    const TimeSeries a = linearRecord(80, 1, 0.0, -1.0, 1.0);
    const TimeSeries b = linearRecord(80, 2, 9.0, 2.0, 3.0);
    const RecordSet records =
        RecordSet::create({Record{a, "run1", 0}, Record{b, "run2", 0}}).value();
    const NarxStructure s{2, 2, 1, 1};
    const Eigen::VectorXd truth = (Eigen::VectorXd(5) << 1.2, -0.5, 0.7, 0.3, 0.25).finished();
    const Eigen::VectorXd fitted = ArxModel::fit(s, records)->engineeringCoefficients();
    QVERIFY2(largestDifference(fitted, truth) < 1e-9,
             qPrintable(QString("off by %1").arg(largestDifference(fitted, truth))));
    const Eigen::VectorXd joined = ArxModel::fit(s, records.joined())->engineeringCoefficients();
    QVERIFY2(largestDifference(joined, truth) > 1e-3,
             qPrintable(QString("off by %1").arg(largestDifference(joined, truth))));
  }

  // A stacked problem is its parts one after the other: Elman's context starts from zero on each
  // record, so its rows after the join are not those of the joined record; and fitModel trains
  // an Elman network on it.
  void elmanContextStartsAfreshOnEveryRecord() {
    Random random(6);
    const TimeSeries r = test::plantRecord(random, 120, 1);
    const Eigen::Index join = 70;
    const RecordSet records = cutAt(r, join);
    const NarxStructure s{1, 1, 1, 1};
    ElmanModel model = ElmanModel::create(s, 3, Normalisation::fit(r), 5).value();
    std::vector<std::unique_ptr<LeastSquaresProblem>> parts;
    for (const Record& piece : records)
      parts.push_back(
          std::make_unique<ElmanProblem>(ElmanProblem::create(model, piece.data).value()));
    StackedProblem stacked(std::move(parts));
    const ElmanProblem a = ElmanProblem::create(model, records[0].data).value();
    const ElmanProblem b = ElmanProblem::create(model, records[1].data).value();
    Eigen::VectorXd ra, rb, rs;
    Eigen::MatrixXd ja, jb, js;
    a.evaluate(0, a.residualCount(), ra, &ja);
    b.evaluate(0, b.residualCount(), rb, &jb);
    stacked.evaluate(0, stacked.residualCount(), rs, &js);
    QCOMPARE(rs, endToEnd(ra, rb));
    Eigen::MatrixXd both(ja.rows() + jb.rows(), ja.cols());
    both << ja, jb;
    QCOMPARE(js, both);
    // A block inside part B alone is the same rows of B.
    Eigen::VectorXd rm, rbm;
    stacked.evaluate(ra.size() + 3, ra.size() + 9, rm, nullptr);
    b.evaluate(3, 9, rbm, nullptr);
    QCOMPARE(rm, rbm);
    // The joined record's context runs on across the join: other residuals there.
    const ElmanProblem joined = ElmanProblem::create(model, r).value();
    Eigen::VectorXd rj;
    joined.evaluate(0, joined.residualCount(), rj, nullptr);
    // (B's row i is sample join + maxLag + i, the joined record's row join + i.)
    QVERIFY(std::abs(rj(join + 2) - rb(2)) > 1e-9);

    // fitModel on the records: LM on exactly this stacked problem.
    FitOptions o;
    o.model = ModelKind::Elman;
    o.structure = s;
    o.hidden = {3};
    o.epochs = 5;
    o.seed = 5;
    o.threads = 1;
    Result<FitResult> fit = fitModel(records, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    LevenbergMarquardtOptions lm;
    lm.maxEpochs = o.epochs;
    lm.threads = 1;
    trainLevenbergMarquardt(stacked, nullptr, lm);
    QVERIFY(largestDifference(fit->model->parameters(), stacked.parameters()) <= 1e-12);
  }

  // Truth (c): the predictions of a set are every record's own, end to end; the metrics pool
  // their evaluated samples, and each record's are its own.
  void predictionsOfTwoRecordsAreTwoPredictions_data() {
    QTest::addColumn<Kind>("kind");
    for (Kind k : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis})
      QTest::newRow(test::kindName(k)) << k;
  }
  void predictionsOfTwoRecordsAreTwoPredictions() {
    QFETCH(Kind, kind);
    Random random(12);
    const TimeSeries r = test::plantRecord(random, 160, 1);
    const NarxStructure s{2, 2, 1, 1};
    const std::unique_ptr<Model> model = test::makeModel(kind, s, r, 3, 0.6);
    const Eigen::Index join = 90;
    const RecordSet records = cutAt(r, join);
    const TimeSeries& a = records[0].data;
    const TimeSeries& b = records[1].data;
    ValidationOptions options;
    options.correlation.maxLag = 5;
    Result<SetValidation> v = validateSet(*model, records, options);
    QVERIFY2(v.ok(), v.ok() ? "" : v.message().c_str());
    QCOMPARE(v->osa.prediction, endToEnd(model->predictOsa(a), model->predictOsa(b)));
    QCOMPARE(v->mpo.prediction, endToEnd(model->simulate(a), model->simulate(b)));
    // Not the joined record's free run, which runs on across the join.
    QVERIFY(largestDifference(v->mpo.prediction, model->simulate(r)) > 0.0);

    const Eigen::Index from = s.maxLag();
    const ErrorMetrics ma = errorMetrics(a.y(), model->simulate(a), a.ts(), {from, -1}).value();
    const ErrorMetrics mb = errorMetrics(b.y(), model->simulate(b), b.ts(), {from, -1}).value();
    const ErrorMetrics& pooled = v->mpo.metrics;
    QCOMPARE(pooled.n, ma.n + mb.n);
    QVERIFY(std::abs(pooled.sse - (ma.sse + mb.sse)) <= 1e-12 * pooled.sse);
    QVERIFY(std::abs(pooled.itae - (ma.itae + mb.itae)) <= 1e-12 * pooled.itae);
    QCOMPARE(pooled.maxAbsError, std::max(ma.maxAbsError, mb.maxAbsError));
    QCOMPARE(v->mpo.residual.size(), pooled.n);
    QCOMPARE(v->records.size(), std::size_t(2));
    QCOMPARE(v->records[1].offset, join);
    QCOMPARE(v->records[1].first, join);
    QCOMPARE(v->records[0].mpo.metrics.sse, ma.sse);
    QCOMPARE(v->records[1].mpo.metrics.fitPercent, mb.fitPercent);
  }

  // Truth (d): on several records, horizon 1 is the one-step-ahead prediction and a horizon past
  // every record's length (and "mpo") the free run.
  void horizonsOnRecordsSpanOsaToMpo_data() {
    QTest::addColumn<Kind>("kind");
    for (Kind k : {Kind::Mlp, Kind::Elman, Kind::Arx})
      QTest::newRow(test::kindName(k)) << k;
  }
  void horizonsOnRecordsSpanOsaToMpo() {
    QFETCH(Kind, kind);
    Random random(21);
    const TimeSeries r = test::plantRecord(random, 140, 1);
    const NarxStructure s{2, 1, 1, 1};
    const std::unique_ptr<Model> model = test::makeModel(kind, s, r, 4, 0.6);
    const RecordSet records = cutAt(r, 60);
    ValidationOptions options;
    options.correlation.maxLag = 5;
    options.horizons = {1, 5, 1000, kFreeRunHorizon};
    Result<SetValidation> v = validateSet(*model, records, options);
    QVERIFY2(v.ok(), v.ok() ? "" : v.message().c_str());
    const auto close = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
      return largestDifference(x, y) <= 1e-12 * std::max(1.0, y.cwiseAbs().maxCoeff());
    };
    QVERIFY(close(v->horizons[0].prediction.prediction, v->osa.prediction));
    QVERIFY(close(v->horizons[2].prediction.prediction, v->mpo.prediction));
    QVERIFY(close(v->horizons[3].prediction.prediction, v->mpo.prediction));
    QVERIFY(!close(v->horizons[1].prediction.prediction, v->mpo.prediction));
    // Each record's k-step runs are its own: B's part is predictAhead on B alone.
    const Eigen::MatrixXd b = predictAhead(*model, records[1].data, {5}).value();
    QVERIFY(close(v->horizons[1].prediction.prediction.tail(b.rows()), b.col(0)));
  }

  // The pooled correlation: the means and sums of squares of all samples, the numerator over the
  // pairs inside one record (a direct sum); one record listed is the single record's result.
  void correlationsPairSamplesOfOneRecordOnly() {
    Random random(17);
    const Eigen::Index na = 90, nb = 70, n = na + nb;
    Eigen::VectorXd e(n), u(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      u(k) = random.uniform(-1.0, 1.0) + (k >= na ? 2.0 : 0.0);
      e(k) = random.uniform(-1.0, 1.0) + 0.5 * (k > 0 ? u(k - 1) : 0.0);
    }
    CorrelationOptions options;
    options.maxLag = 6;
    const CorrelationSuite pooled = correlationTests(e, u, options, {na, nb}).value();
    const Eigen::VectorXd e1 = e.array() - e.mean(), u1 = u.array() - u.mean();
    const double norm = std::sqrt(e1.squaredNorm() * u1.squaredNorm());
    const CorrelationTest& ue = pooled.test(CorrelationKind::Ue);
    for (int tau = -options.maxLag; tau <= options.maxLag; ++tau) {
      double sum = 0.0;
      for (Eigen::Index t = 0; t < n; ++t) {
        const Eigen::Index w = t + tau;
        const bool sameRecord = (t < na) == (w < na);
        if (w >= 0 && w < n && sameRecord) sum += u1(t) * e1(w);
      }
      const double value = ue.values[std::size_t(tau + options.maxLag)];
      QVERIFY2(std::abs(value - sum / norm) <= 1e-12,
               qPrintable(QString("lag %1: %2 vs %3").arg(tau).arg(value).arg(sum / norm)));
    }
    QCOMPARE(ue.band, options.criticalZ / std::sqrt(double(n)));
    // The joined series pairs across the join: other values.
    const CorrelationSuite joined = correlationTests(e, u, options).value();
    QVERIFY(joined.test(CorrelationKind::Ue).values != ue.values);
    QCOMPARE(correlationTests(e, u, options, {n})->test(CorrelationKind::Ue).values,
             joined.test(CorrelationKind::Ue).values);
    QVERIFY(!correlationTests(e, u, options, {na, nb - 1}).ok());
  }

  // A hold-out over the records: the last share of their samples, scored on its own records'
  // free runs; training stays on the rest (checked and then trained on free runs too).
  void holdoutScoresTheLastRecordsOwnFreeRun() {
    Random random(8);
    const TimeSeries r = test::plantRecord(random, 200, 1);
    const RecordSet records = cutAt(r, 150);
    FitOptions o;
    o.structure = {1, 1, 1, 1};
    o.hidden = {3};
    o.epochs = 10;
    o.holdout = 0.2;
    o.threads = 1;
    o.freeRunChecks = true;  // a free-run problem per record, both checks and epochs
    o.freeRunEpochs = 3;
    Result<FitResult> fit = fitModel(records, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const RecordSet held = records.slice(160, 40);
    QCOMPARE(held[0].name, std::string("B"));
    const double expected = predictionMse(held, simulateRecords(*fit->model, held), 1);
    QVERIFY(std::abs(fit->holdoutMpoMse - expected) <= 1e-12 * expected);
  }
};

QTEST_APPLESS_MAIN(TestRecords)
#include "test_records.moc"

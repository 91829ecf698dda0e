// Tests of the first-order TSK ANFIS (core/engine/model/anfis.h) and its hybrid learning
// (core/engine/train/anfis_training.h) against finite differences, independent solves, hand values
// and Jang's published Mackey-Glass result.
#include <QtTest>
#include <chrono>
#include <cmath>

#include "common/random.h"
#include "io/csv.h"
#include "model/anfis.h"
#include "support/dense_truth.h"
#include "test_support.h"
#include "train/anfis_training.h"

using airmotor::test::leastSquaresByQr;
using namespace airmotor;

namespace {

Membership mf(MembershipKind kind, std::array<double, 4> p) {
  return Membership{kind, p};
}

Eigen::MatrixXd randomRows(Random& random, Eigen::Index rows, int cols, double lo, double hi) {
  Eigen::MatrixXd X(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      X(i, j) = random.uniform(lo, hi);
  return X;
}

// A 2-input model with 3 MFs of `kind` per input on [0, 1], random consequents.
Anfis smallModel(MembershipKind kind, std::uint64_t seed) {
  Anfis a = Anfis::grid({3, 3}, kind, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)).value();
  Random random(seed);
  Eigen::VectorXd c(a.consequentCount());
  for (Eigen::Index i = 0; i < c.size(); ++i)
    c(i) = random.uniform(-1, 1);
  a.setConsequentParameters(c);
  // Move the premises off the symmetric grid a little.
  Eigen::VectorXd p = a.premiseParameters();
  for (Eigen::Index i = 0; i < p.size(); ++i)
    p(i) += 0.03 * random.uniform(-1, 1);
  a.setPremiseParameters(p);
  a.constrain(1e-6);
  return a;
}

// Jang's Mackey-Glass pairs (../shared/data/jang-mackey-glass): x(t-18) .. x(t) -> x(t+6).
Result<TimeSeries> mackeyGlass(const char* file) {
  CsvReadOptions opts;
  opts.inputColumns = {"x_t_minus_18", "x_t_minus_12", "x_t_minus_6", "x_t"};
  opts.outputColumns = {"x_t_plus_6"};
  opts.ts = 1.0;
  return readCsv(QStringLiteral(AIRMOTOR_SHARED_DATA "/jang-mackey-glass/") + QLatin1String(file),
                 opts);
}

}  // namespace

class TestAnfis : public QObject {
  Q_OBJECT

 private slots:
  // Issue 23: the rules as sentences, with the regressors' names, signs and zero terms left out.
  void rulesAsText() {
    Anfis a =
        Anfis::grid({2, 2}, MembershipKind::GBell, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1))
            .value();
    a.setConsequent(0, Eigen::Vector3d(0.92, -0.0031, 1.2));
    a.setConsequent(1, Eigen::Vector3d(0.0, 2.0, -3.5));
    a.setConsequent(2, Eigen::Vector3d(-1.0, 0.0, 0.0));
    // Rule 3 keeps its zero consequent: y = 0.
    const std::vector<std::string> t = a.ruleTexts({"y(k-1)", "u(k-1)"}, "y(k)");
    QCOMPARE(int(t.size()), 4);
    QCOMPARE(a.rules()[0].mf, (std::vector<int>{0, 0}));
    QCOMPARE(t[0], std::string("If y(k-1) is MF1 and u(k-1) is MF1 then y(k) = 0.92 y(k-1) - "
                               "0.0031 u(k-1) + 1.2"));
    const std::string second = "If y(k-1) is MF" + std::to_string(a.rules()[1].mf[0] + 1) +
                               " and u(k-1) is MF" + std::to_string(a.rules()[1].mf[1] + 1) +
                               " then y(k) = 2 u(k-1) - 3.5";
    QCOMPARE(t[1], second);
    const auto endsWith = [](const std::string& text, const std::string& end) {
      return text.size() >= end.size() &&
             text.compare(text.size() - end.size(), end.size(), end) == 0;
    };
    QVERIFY2(endsWith(t[2], " then y(k) = -1 y(k-1)"), t[2].c_str());
    QVERIFY2(endsWith(t[3], " then y(k) = 0"), t[3].c_str());
    // Too few names: x1, x2.
    QVERIFY(a.ruleTexts({}).front().rfind("If x1 is MF1 and x2 is MF1 then y = ", 0) == 0);
  }

  void membershipValuesByHand() {
    // gbell a = 2, b = 3, c = 1 at x = 3: 1 / (1 + 1^6) = 0.5; at x = 5: 1 / (1 + 2^6).
    const Membership bell = mf(MembershipKind::GBell, {2, 3, 1, 0});
    QCOMPARE(bell.value(3.0), 0.5);
    QVERIFY(std::abs(bell.value(5.0) - 1.0 / 65.0) < 1e-15);
    QCOMPARE(bell.value(1.0), 1.0);
    const Membership gauss = mf(MembershipKind::Gauss, {0.5, 2, 0, 0});
    QVERIFY(std::abs(gauss.value(3.0) - std::exp(-2.0)) < 1e-15);
    const Membership tri = mf(MembershipKind::Triangle, {0, 1, 3, 0});
    QCOMPARE(tri.value(0.5), 0.5);
    QCOMPARE(tri.value(1.0), 1.0);
    QCOMPARE(tri.value(2.5), 0.25);
    QCOMPARE(tri.value(3.5), 0.0);
    const Membership trap = mf(MembershipKind::Trapezoid, {0, 1, 2, 4});
    QCOMPARE(trap.value(1.5), 1.0);
    QCOMPARE(trap.value(3.0), 0.5);
    QCOMPARE(trap.value(-1.0), 0.0);
    QCOMPARE(std::string(membershipKindName(MembershipKind::GBell)), std::string("gbellmf"));
    QCOMPARE(parseMembershipKind("trapmf"), std::optional(MembershipKind::Trapezoid));
    QVERIFY(!parseMembershipKind("sigmf"));
  }

  void membershipGradientsMatchFiniteDifferences() {
    const std::vector<Membership> all{mf(MembershipKind::GBell, {0.7, 2.3, 0.2, 0}),
                                      mf(MembershipKind::Gauss, {0.4, -0.1, 0, 0}),
                                      mf(MembershipKind::Triangle, {-1, 0.3, 1.2, 0}),
                                      mf(MembershipKind::Trapezoid, {-1, -0.2, 0.4, 1.5})};
    for (const Membership& m : all) {
      for (double x : {-0.83, -0.41, 0.05, 0.37, 0.91}) {
        double d[4];
        m.gradient(x, d);
        for (int i = 0; i < m.parameterCount(); ++i) {
          Membership plus = m, minus = m;
          const double h = 1e-6;
          plus.p[std::size_t(i)] += h;
          minus.p[std::size_t(i)] -= h;
          const double numeric = (plus.value(x) - minus.value(x)) / (2 * h);
          QVERIFY2(std::abs(d[i] - numeric) < 1e-7 * std::max(1.0, std::abs(numeric)),
                   qPrintable(QString("%1 p%2 at x=%3: %4 vs %5")
                                  .arg(membershipKindName(m.kind))
                                  .arg(i)
                                  .arg(x)
                                  .arg(d[i])
                                  .arg(numeric)));
        }
      }
    }
  }

  void premiseGradientMatchesFiniteDifferences_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("gbell") << int(MembershipKind::GBell);
    QTest::newRow("gauss") << int(MembershipKind::Gauss);
    QTest::newRow("triangle") << int(MembershipKind::Triangle);
    QTest::newRow("trapezoid") << int(MembershipKind::Trapezoid);
  }

  void premiseGradientMatchesFiniteDifferences() {
    QFETCH(int, kind);
    Anfis a = smallModel(MembershipKind(kind), 4);
    Random random(5);
    const Eigen::MatrixXd X = randomRows(random, 60, 2, 0, 1);
    const Eigen::VectorXd t = randomRows(random, 60, 1, -1, 1);
    Eigen::VectorXd g;
    const double sse = a.premiseGradient(X, t, g);
    // The one-row path (free runs) and the batch path agree.
    const Eigen::VectorXd batch = a.evaluate(X);
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const Eigen::RowVectorXd row = X.row(i);
      QVERIFY(std::abs(a.evaluate(row.data()) - batch(i)) < 1e-13);
    }
    QVERIFY(std::abs(sse - (a.evaluate(X) - t).squaredNorm()) < 1e-12 * sse);
    const Eigen::VectorXd p = a.premiseParameters();
    Eigen::VectorXd numeric(p.size());
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      Eigen::VectorXd plus = p, minus = p;
      const double h = 1e-6;
      plus(i) += h;
      minus(i) -= h;
      a.setPremiseParameters(plus);
      const double ep = 0.5 * (a.evaluate(X) - t).squaredNorm();
      a.setPremiseParameters(minus);
      const double em = 0.5 * (a.evaluate(X) - t).squaredNorm();
      numeric(i) = (ep - em) / (2 * h);
    }
    a.setPremiseParameters(p);
    const double error = (g - numeric).norm() / numeric.norm();
    QVERIFY2(error < 1e-6, qPrintable(QString::number(error)));
  }

  void consequentsEqualAnIndependentSolve() {
    // With the premises fixed the output is linear in the consequents: build the design matrix
    // here from the membership formulas and solve it by QR.
    Anfis a = smallModel(MembershipKind::GBell, 6);
    Random random(7);
    const Eigen::MatrixXd X = randomRows(random, 80, 2, 0, 1);
    const Eigen::VectorXd t = randomRows(random, 80, 1, -1, 1);
    Eigen::MatrixXd A(80, a.consequentCount());
    for (Eigen::Index i = 0; i < 80; ++i) {
      std::vector<double> w;
      double sum = 0;
      for (const Anfis::Rule& r : a.rules()) {
        double s = 1;
        for (int j = 0; j < 2; ++j) {
          const Membership& m = a.memberships()[std::size_t(j)][std::size_t(r.mf[std::size_t(j)])];
          s *= 1.0 / (1.0 + std::pow(std::abs((X(i, j) - m.p[2]) / m.p[0]), 2 * m.p[1]));
        }
        w.push_back(s);
        sum += s;
      }
      for (std::size_t r = 0; r < w.size(); ++r) {
        A(i, Eigen::Index(r) * 3 + 0) = w[r] / sum * X(i, 0);
        A(i, Eigen::Index(r) * 3 + 1) = w[r] / sum * X(i, 1);
        A(i, Eigen::Index(r) * 3 + 2) = w[r] / sum;
      }
    }
    const Eigen::VectorXd expected = leastSquaresByQr(A, t);
    QVERIFY(refitConsequents(a, X, t, 0.0).ok());
    // Equal fits (the solution itself may be ill-determined: compare the predictions).
    QVERIFY2((A * expected - a.evaluate(X)).norm() < 1e-8 * t.norm(),
             qPrintable(QString::number((A * expected - a.evaluate(X)).norm())));
  }

  void recoversATskSystemOfTheSameStructure() {
    // Targets made by a teacher TSK; a student with the teacher's premises and zero consequents
    // recovers them by one least-squares solve to rounding.
    const Anfis teacher = smallModel(MembershipKind::Gauss, 8);
    Random random(9);
    const Eigen::MatrixXd X = randomRows(random, 300, 2, 0, 1);
    const Eigen::VectorXd t = teacher.evaluate(X);
    Anfis student = teacher;
    student.setConsequentParameters(Eigen::VectorXd::Zero(teacher.consequentCount()));
    QVERIFY(refitConsequents(student, X, t, 0.0).ok());
    const double mse = (student.evaluate(X) - t).squaredNorm() / 300;
    QVERIFY2(mse < 1e-26, qPrintable(QString::number(mse)));
    QVERIFY((student.consequentParameters() - teacher.consequentParameters()).norm() <
            1e-8 * teacher.consequentParameters().norm());
    // Hybrid training from perturbed premises comes back down to the teacher's error level.
    Anfis moved = teacher;
    Eigen::VectorXd p = moved.premiseParameters();
    p.array() += 0.02;
    moved.setPremiseParameters(p);
    AnfisTrainingOptions o;
    o.maxEpochs = 300;
    const TrainingSummary s = trainAnfis(moved, X, t, nullptr, nullptr, o);
    QVERIFY2(
        s.history.back().trainMse < 1e-3 * s.history[1].trainMse,
        qPrintable(QString("%1 -> %2").arg(s.history[1].trainMse).arg(s.history.back().trainMse)));
  }

  // Hybrid learning is equivariant to the inputs' units (issue 18): training on k x with the
  // step k kappa gives widths and centres k times as large, the same gbell slopes and the same
  // errors epoch by epoch. MATLAB's raw step (rangeScaledSlopes false) is not: on inputs of
  // hundreds of units the dimensionless slopes took nearly the whole step and collapsed to the
  // floor (a flat 0.5 membership), which this test also shows.
  void hybridLearningIsEquivariantToTheInputUnits() {
    const Anfis teacher = smallModel(MembershipKind::GBell, 21);
    Random random(22);
    const Eigen::MatrixXd X = randomRows(random, 200, 2, 0, 1);
    const Eigen::VectorXd t = teacher.evaluate(X);
    const double k = 400.0;
    Anfis unit =
        Anfis::grid({2, 2}, MembershipKind::GBell, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1))
            .value();
    Anfis wide =
        Anfis::grid({2, 2}, MembershipKind::GBell, Eigen::Vector2d(0, 0), Eigen::Vector2d(k, k))
            .value();
    AnfisTrainingOptions o;
    o.maxEpochs = 200;
    o.stepSize = 0.05;
    const TrainingSummary su = trainAnfis(unit, X, t, nullptr, nullptr, o);
    AnfisTrainingOptions ok = o;
    ok.stepSize = k * o.stepSize;
    const Eigen::MatrixXd kX = k * X;
    const TrainingSummary sk = trainAnfis(wide, kX, t, nullptr, nullptr, ok);
    QCOMPARE(sk.history.size(), su.history.size());
    for (std::size_t e = 0; e < su.history.size(); ++e)
      QVERIFY2(std::abs(sk.history[e].trainMse - su.history[e].trainMse) <=
                   1e-9 * su.history[e].trainMse,
               qPrintable(QString("epoch %1: %2 against %3")
                              .arg(e)
                              .arg(sk.history[e].trainMse)
                              .arg(su.history[e].trainMse)));
    const Eigen::VectorXd pu = unit.premiseParameters();
    const Eigen::VectorXd pk = wide.premiseParameters();
    for (Eigen::Index i = 0; i < pu.size(); ++i) {
      const double expected = i % 3 == 1 ? pu(i) : k * pu(i);  // (a, b, c): b is a slope
      QVERIFY2(std::abs(pk(i) - expected) <= 1e-8 * std::max(1.0, std::abs(expected)),
               qPrintable(QString("premise %1: %2 against %3").arg(i).arg(pk(i)).arg(expected)));
    }
    // MATLAB's raw steps on the wide inputs, from the same start and the same step: the slopes
    // take the step and end far from the equivariant ones.
    Anfis raw =
        Anfis::grid({2, 2}, MembershipKind::GBell, Eigen::Vector2d(0, 0), Eigen::Vector2d(k, k))
            .value();
    AnfisTrainingOptions matlab = ok;
    matlab.rangeScaledSlopes = false;
    trainAnfis(raw, kX, t, nullptr, nullptr, matlab);
    const Eigen::VectorXd pr = raw.premiseParameters();
    double slopeGap = 0.0;
    for (Eigen::Index i = 1; i < pr.size(); i += 3)
      slopeGap = std::max(slopeGap, std::abs(pr(i) - pu(i)));
    QVERIFY2(slopeGap > 0.1, qPrintable(QString::number(slopeGap)));
  }

  void gridPartitionAndItsSize() {
    Anfis a =
        Anfis::grid({2, 3}, MembershipKind::GBell, Eigen::Vector2d(0, -1), Eigen::Vector2d(1, 1))
            .value();
    QCOMPARE(a.ruleCount(), 6);
    QCOMPARE(a.premiseCount(), Eigen::Index(5 * 3));
    QCOMPARE(a.consequentCount(), Eigen::Index(6 * 3));
    // Neighbours cross at 0.5, the outer centres on the range's ends.
    const auto& second = a.memberships()[1];
    QCOMPARE(second[0].p[2], -1.0);
    QCOMPARE(second[2].p[2], 1.0);
    QVERIFY(std::abs(second[0].value(-0.5) - 0.5) < 1e-15);
    QVERIFY(std::abs(second[1].value(-0.5) - 0.5) < 1e-15);
    const Anfis g =
        Anfis::grid({3}, MembershipKind::Gauss, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1))
            .value();
    QVERIFY(std::abs(g.memberships()[0][0].value(0.25) - 0.5) < 1e-14);
    // The last input's MF varies fastest.
    QCOMPARE(a.rules()[1].mf, (std::vector<int>{0, 1}));
    QCOMPARE(a.rules()[3].mf, (std::vector<int>{1, 0}));
    Result<Anfis::Size> big = Anfis::gridSize(std::vector<int>(10, 5), MembershipKind::GBell, 10);
    QVERIFY(!big.ok());
    QVERIFY(test::isSentence(big.message()));
    QVERIFY(big.message().find("rules") != std::string::npos);
    Result<Anfis::Size> jang = Anfis::gridSize({2, 2, 2, 2}, MembershipKind::GBell, 4);
    QCOMPARE(jang->rules, 16LL);
    QCOMPARE(jang->premise, 24LL);
    QCOMPARE(jang->consequent, 80LL);
    QVERIFY(
        !Anfis::grid({2}, MembershipKind::GBell, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1))
             .ok());
  }

  void subtractiveClusteringFindsTheBlobs() {
    // Three tight blobs in 2-D far apart (in units of each axis' range): three centres, each
    // within the blob's spread of its mean, whatever the order.
    Random random(11);
    const Eigen::Vector2d means[3] = {{0, 0}, {10, 100}, {0, 100}};
    Eigen::MatrixXd X(300, 2);
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector2d& m = means[i % 3];
      X(i, 0) = m(0) + 0.2 * random.uniform(-1, 1);
      X(i, 1) = m(1) + 2.0 * random.uniform(-1, 1);
    }
    Result<Eigen::MatrixXd> c = Anfis::subtractiveClusters(X, 0.5);
    QVERIFY(c.ok());
    QCOMPARE(c->rows(), Eigen::Index(3));
    for (const Eigen::Vector2d& m : means) {
      double nearest = 1e300;
      for (Eigen::Index r = 0; r < 3; ++r)
        nearest = std::min(nearest,
                           std::hypot((c->row(r)(0) - m(0)) / 10.0, (c->row(r)(1) - m(1)) / 100.0));
      QVERIFY2(nearest < 0.03, qPrintable(QString::number(nearest)));
    }
    // One rule per cluster, Gaussian MFs centred on it, sigma = radius * range / sqrt(8).
    Anfis a = Anfis::clustered(X, 0.5).value();
    QCOMPARE(a.ruleCount(), 3);
    QCOMPARE(int(a.memberships()[1].size()), 3);
    const double range = X.col(1).maxCoeff() - X.col(1).minCoeff();
    QVERIFY(std::abs(a.memberships()[1][0].p[0] - 0.5 * range / std::sqrt(8.0)) < 1e-12);
    QVERIFY(!Anfis::subtractiveClusters(X, 0.0).ok());
    QVERIFY(!Anfis::subtractiveClusters(X, 1.5).ok());
  }

  void clusteredAnfisOnMackeyGlass() {
    // The clustered start trains too: fewer rules than the grid, a useful checking error.
    const Result<TimeSeries> train = mackeyGlass("train.csv");
    const Result<TimeSeries> check = mackeyGlass("check.csv");
    QVERIFY2(train.ok(), train.ok() ? "" : train.message().c_str());
    QVERIFY2(check.ok(), check.ok() ? "" : check.message().c_str());
    const Eigen::MatrixXd X = train->inputMatrix(), Xc = check->inputMatrix();
    const Eigen::VectorXd t = train->y(), tc = check->y();
    Anfis a = Anfis::clustered(X, 0.5).value();
    AnfisTrainingOptions o;
    o.maxEpochs = 200;
    trainAnfis(a, X, t, &Xc, &tc, o);
    const double ndei = std::sqrt((a.evaluate(Xc) - tc).squaredNorm() / 500.0) /
                        std::sqrt((tc.array() - tc.mean()).square().mean());
    qInfo("Mackey-Glass, subtractive clustering (radius 0.5): %d rules, checking NDEI %.4f",
          a.ruleCount(), ndei);
    QVERIFY(a.ruleCount() < 16);
    QVERIFY2(ndei < 0.05, qPrintable(QString::number(ndei)));
  }

  void constraintsKeepMembershipsValid() {
    Anfis a = smallModel(MembershipKind::GBell, 10);
    Eigen::VectorXd p = a.premiseParameters();
    p.setConstant(-1.0);  // negative widths and slopes
    a.setPremiseParameters(p);
    QVERIFY(!a.validate().empty());
    a.constrain(1e-6);
    QVERIFY2(a.validate().empty(), a.validate().c_str());
    Membership tri = mf(MembershipKind::Triangle, {2, 0, 1, 0});
    tri.constrain(1e-6);
    QVERIFY(tri.validate().empty());
  }

  // Jang (1993), example 4: x(t+6) from x(t-18), x(t-12), x(t-6), x(t); 2 gbell MFs per input,
  // 16 rules, 104 parameters, 500 training and 500 checking pairs; the paper's checking NDEI is
  // about 0.007 after 500 epochs.
  void mackeyGlassReachesJangsAccuracy() {
    const Result<TimeSeries> train = mackeyGlass("train.csv");
    const Result<TimeSeries> check = mackeyGlass("check.csv");
    QVERIFY2(train.ok(), train.ok() ? "" : train.message().c_str());
    QVERIFY2(check.ok(), check.ok() ? "" : check.message().c_str());
    const Eigen::MatrixXd X = train->inputMatrix();
    const Eigen::VectorXd t = train->y();
    const Eigen::MatrixXd Xc = check->inputMatrix();
    const Eigen::VectorXd tc = check->y();
    Anfis a = Anfis::grid({2, 2, 2, 2}, MembershipKind::GBell, X.colwise().minCoeff().transpose(),
                          X.colwise().maxCoeff().transpose())
                  .value();
    AnfisTrainingOptions o;
    o.maxEpochs = 500;
    const auto start = std::chrono::steady_clock::now();
    const TrainingSummary s = trainAnfis(a, X, t, &Xc, &tc, o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double std = std::sqrt((tc.array() - tc.mean()).square().mean());
    const double ndei = std::sqrt((a.evaluate(Xc) - tc).squaredNorm() / 500.0) / std;
    const double trainNdei = std::sqrt((a.evaluate(X) - t).squaredNorm() / 500.0) /
                             std::sqrt((t.array() - t.mean()).square().mean());
    qInfo("Mackey-Glass: checking NDEI %.5f (best epoch %d of %d), training NDEI %.5f, %.3f s",
          ndei, s.bestEpoch, s.epochs, trainNdei, seconds);
    QVERIFY2(ndei <= 0.007, qPrintable(QString::number(ndei)));
  }
};

QTEST_APPLESS_MAIN(TestAnfis)
#include "test_anfis.moc"

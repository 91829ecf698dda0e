// Models as C headers (io/c_header.h; issue 9): for every model kind and several shapes, the
// header is compiled by the system C compiler (C99, -Wall -Wextra -Werror -pedantic) into a
// small driver that reads a record and prints its one-step-ahead prediction, its free run from
// the record and a free run from rest; each must match the workbench's Model::predictOsa,
// Model::simulate and ModelStepper to 1e-9 relative. All headers are also compiled as C++17.
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "common/random.h"
#include "io/c_header.h"
#include "model/anfis.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx_anfis.h"
#include "model/narx_mlp.h"
#include "test_skip.h"
#include "train/fit.h"
#include "train/mimo_fit.h"

using namespace airmotor;

namespace {

constexpr double kTolerance = 1e-9;
constexpr int kRestSteps = 40;

// A nonlinear plant with `inputs` inputs (the second one weaker), N samples; `constantLast`
// makes the last input constant (a channel the normalisation passes through).
TimeSeries record(Eigen::Index n, int inputs, std::uint64_t seed, bool constantLast = false) {
  Random random(seed);
  std::vector<Eigen::VectorXd> u(static_cast<std::size_t>(inputs), Eigen::VectorXd(n));
  Eigen::VectorXd y(n);
  double state = 0.0, held = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int j = 0; j < inputs; ++j) {
      // Steps held for a few samples, as an APRBS.
      if (k % 7 == 0 || j > 0) held = random.uniform(-850, -650);
      u[std::size_t(j)](k) = constantLast && j == inputs - 1 && j > 0 ? 3.0 : held;
    }
    const double drive = std::tanh((-u[0](k) - 740) / 60.0) * 380;
    const double extra = inputs > 1 ? 0.05 * (u[std::size_t(inputs - 1)](k) + 750) : 0.0;
    state = 0.8 * state + 0.2 * (drive + extra) + 2.0 * std::sin(0.3 * double(k));
    y(k) = 1200 + state;
  }
  std::vector<Channel> in;
  for (int j = 0; j < inputs; ++j)
    in.push_back({"u" + std::to_string(j + 1), "counts", u[std::size_t(j)]});
  return TimeSeries::create(0.055, std::move(in), {{"y", "rev/min", y}}).value();
}

NarxStructure lags(int ny, int nu, int nk, int inputs) {
  NarxStructure s;
  s.ny = ny;
  s.nu = nu;
  s.nk = nk;
  s.inputs = inputs;
  return s;
}

std::unique_ptr<Model> fitted(const TimeSeries& data, FitOptions o) {
  o.epochs = std::min(o.epochs, 8);
  Result<FitResult> fit = fitModel(data, nullptr, o);
  if (!fit) qFatal("fit failed: %s", fit.message().c_str());
  return std::move(fit->model);
}

FitOptions options(ModelKind kind, const NarxStructure& s) {
  FitOptions o;
  o.model = kind;
  o.structure = s;
  o.seed = 5;
  o.force = true;  // short records on purpose: past the ANFIS size rule (issue 18)
  return o;
}

// A hand-made ANFIS on 2 regressors with every MF kind and narrow ranges (the clipping runs).
std::unique_ptr<Model> mixedAnfis() {
  const NarxStructure s = lags(1, 1, 1, 1);
  std::vector<std::vector<Membership>> mfs{{{MembershipKind::Triangle, {900, 1150, 1400, 0}},
                                            {MembershipKind::Trapezoid, {1100, 1300, 1450, 1700}},
                                            {MembershipKind::GBell, {150, 1.7, 1250, 0}}},
                                           {{MembershipKind::Gauss, {60, -760, 0, 0}},
                                            {MembershipKind::Triangle, {-800, -720, -640, 0}}}};
  std::vector<Anfis::Rule> rules;
  Random random(11);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 2; ++b) {
      Eigen::VectorXd c(3);
      c << random.uniform(0.2, 0.9), random.uniform(-0.5, 0.5), random.uniform(-300, 300);
      rules.push_back({{a, b}, c});
    }
  }
  Result<Anfis> anfis = Anfis::fromParts(std::move(mfs), std::move(rules));
  if (!anfis) qFatal("%s", anfis.message().c_str());
  Eigen::VectorXd lo(2), hi(2);
  lo << 1050, -std::numeric_limits<double>::infinity();  // one end unbounded
  hi << 1500, -680;
  if (!anfis->setRanges(lo, hi)) qFatal("ranges");
  return std::make_unique<NarxAnfis>(NarxAnfis::create(s, std::move(anfis).value()).value());
}

struct Case {
  std::function<std::unique_ptr<Model>(const TimeSeries&)> make;
  int inputs = 1;
  bool constantLast = false;
};

std::map<std::string, Case> cases() {
  std::map<std::string, Case> c;
  c["mlp_one_layer"] = {[](const TimeSeries& d) {
                          FitOptions o = options(ModelKind::Mlp, lags(2, 2, 1, 1));
                          o.hidden = {5};
                          return fitted(d, o);
                        },
                        1};
  c["mlp_linear_bypass_two_inputs"] = {[](const TimeSeries& d) {  // issue 18's --linear
                                         FitOptions o = options(ModelKind::Mlp, lags(2, 2, 1, 2));
                                         o.hidden = {4};
                                         o.linear = true;
                                         return fitted(d, o);
                                       },
                                       2};
  c["mlp_two_layers_satlin_nk2"] = {[](const TimeSeries& d) {
                                      FitOptions o = options(ModelKind::Mlp, lags(1, 2, 2, 2));
                                      o.hidden = {4, 3};
                                      o.saturatedOutput = true;
                                      return fitted(d, o);
                                    },
                                    2};
  c["mlp_static_map"] = {[](const TimeSeries& d) {
                           FitOptions o = options(ModelKind::Mlp, lags(0, 1, 0, 2));
                           o.hidden = {6};
                           return fitted(d, o);
                         },
                         2};
  c["mlp_nk0"] = {[](const TimeSeries& d) {
                    FitOptions o = options(ModelKind::Mlp, lags(2, 3, 0, 1));
                    o.hidden = {3, 3, 2};
                    return fitted(d, o);
                  },
                  1};
  c["mlp_no_hidden_constant_input"] = {
      [](const TimeSeries& d) {
        MlpOptions mo;
        mo.hidden = {};
        Result<NarxMlp> m = NarxMlp::create(lags(3, 1, 1, 2), mo, Normalisation::fit(d), 9);
        return std::unique_ptr<Model>(std::make_unique<NarxMlp>(std::move(m).value()));
      },
      2, true};
  c["mlp_satlin_clipping"] = {
      [](const TimeSeries& d) {
        MlpOptions mo;
        mo.hidden = {4};
        mo.output = OutputActivation::SatLin;
        NarxMlp m = NarxMlp::create(lags(2, 1, 1, 1), mo, Normalisation::fit(d), 3).value();
        // A large output bias: part of the outputs clip at +1.
        Eigen::VectorXd p = m.parameters();
        p(p.size() - 1) = 0.9;
        m.setParameters(p);
        return std::unique_ptr<Model>(std::make_unique<NarxMlp>(m));
      },
      1};
  c["elman"] = {[](const TimeSeries& d) {
                  FitOptions o = options(ModelKind::Elman, lags(1, 2, 1, 1));
                  o.hidden = {4};
                  return fitted(d, o);
                },
                1};
  c["elman_static_two_inputs"] = {[](const TimeSeries& d) {
                                    FitOptions o = options(ModelKind::Elman, lags(0, 1, 0, 2));
                                    o.hidden = {3};
                                    return fitted(d, o);
                                  },
                                  2};
  c["anfis_gbell"] = {[](const TimeSeries& d) {
                        FitOptions o = options(ModelKind::Anfis, lags(1, 1, 1, 1));
                        o.algorithm = Algorithm::Hybrid;
                        o.mf = MembershipKind::GBell;
                        o.mfs = 3;
                        return fitted(d, o);
                      },
                      1};
  c["anfis_gauss_nk0"] = {[](const TimeSeries& d) {
                            FitOptions o = options(ModelKind::Anfis, lags(2, 1, 0, 2));
                            o.algorithm = Algorithm::Hybrid;
                            o.mf = MembershipKind::Gauss;
                            return fitted(d, o);
                          },
                          2};
  c["anfis_all_mf_kinds_clipped"] = {[](const TimeSeries&) { return mixedAnfis(); }, 1};
  c["arx"] = {
      [](const TimeSeries& d) { return fitted(d, options(ModelKind::Arx, lags(2, 2, 1, 2))); }, 2};
  c["arx_nk3"] = {
      [](const TimeSeries& d) { return fitted(d, options(ModelKind::Arx, lags(3, 2, 3, 1))); }, 1};
  return c;
}

// The driver: reads "N M", then N rows "u_1 .. u_M y", then "y_rest u_rest_1 .. u_rest_M";
// prints "osa k v", "mpo k v" and "rest i v" lines.
const char* kDriver = R"(#include <stdio.h>
#include <stdlib.h>

#include "@p.h"

int main(void) {
  int n = 0, m = 0;
  if (scanf("%d %d", &n, &m) != 2 || m != @P_INPUTS || n < 2) return 2;
  double* u = (double*)malloc(sizeof(double) * (size_t)(n * m));
  double* y = (double*)malloc(sizeof(double) * (size_t)n);
  if (!u || !y) return 3;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < m; ++j)
      if (scanf("%lf", &u[k * m + j]) != 1) return 4;
    if (scanf("%lf", &y[k]) != 1) return 4;
  }
  double y_rest = 0.0, u_rest[@P_INPUTS];
  if (scanf("%lf", &y_rest) != 1) return 4;
  for (int j = 0; j < m; ++j)
    if (scanf("%lf", &u_rest[j]) != 1) return 4;

  /* One step ahead over the record. */
#ifdef @P_HIDDEN
  double context[@P_HIDDEN] = {0.0};
#endif
  for (int k = @P_MAX_LAG; k < n; ++k) {
    double y_past[@P_NY + 1] = {0.0}, u_history[@P_INPUTS * @P_U_HISTORY] = {0.0};
    for (int i = 0; i < @P_NY; ++i) y_past[i] = y[k - 1 - i];
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < @P_U_HISTORY; ++i) u_history[j * @P_U_HISTORY + i] = u[(k - i) * m + j];
#ifdef @P_HIDDEN
    printf("osa %d %.17g\n", k, @p_osa(y_past, u_history, context));
#else
    printf("osa %d %.17g\n", k, @p_osa(y_past, u_history));
#endif
  }

  /* Free run from the record's first maxLag samples, as Model::simulate. */
  @p_state s;
  const int k0 = @P_MAX_LAG - 1;
  {
    double y_past[@P_NY + 1] = {0.0}, u_past[@P_INPUTS * @P_U_PAST + 1] = {0.0};
    for (int i = 0; i < @P_NY; ++i) y_past[i] = y[k0 - i];
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < @P_U_PAST; ++i) u_past[j * @P_U_PAST + i] = u[(k0 - 1 - i) * m + j];
    @p_start(&s, @P_NY > 0 ? y_past : NULL, u_past);
  }
  for (int k = k0; k + 1 < n; ++k) {
    const double* now = &u[(k < 0 ? 0 : k) * m];
    printf("mpo %d %.17g\n", k + 1, @p_step(&s, now, &u[(k + 1) * m]));
  }

  /* Free run from rest, the inputs held (zero-order hold). */
  @p_init(&s, y_rest, u_rest);
  for (int i = 0; i < @REST_STEPS && i < n; ++i)
    printf("rest %d %.17g\n", i, @p_step(&s, &u[i * m], NULL));
  free(u);
  free(y);
  return 0;
}
)";

QString substitute(QString text, const QString& prefix) {
  text.replace(QLatin1String("@REST_STEPS"), QString::number(kRestSteps));
  text.replace(QLatin1String("@P"), prefix.toUpper());
  text.replace(QLatin1String("@p"), prefix);
  return text;
}

bool writeText(const QString& path, const QByteArray& text) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(text) == text.size();
}

// Runs a program, returns its stdout; fails the test on a non-zero exit.
QByteArray run(const QString& program, const QStringList& args, const QByteArray& input = {}) {
  QProcess p;
  p.setProcessChannelMode(QProcess::SeparateChannels);
  p.start(program, args);
  if (!p.waitForStarted(10000)) return "not started";
  p.write(input);
  p.closeWriteChannel();
  p.waitForFinished(60000);
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    qWarning("%s %s failed (%d): %s", qPrintable(program), qPrintable(args.join(' ')), p.exitCode(),
             p.readAllStandardError().constData());
    return {};
  }
  return p.readAllStandardOutput();
}

struct Differences {
  double relative = 0.0;  // max |c - workbench| / |workbench|
  int compared = 0;
};

}  // namespace

class TestCHeader : public QObject {
  Q_OBJECT

 private:
  QString cc_, cxx_;
  QTemporaryDir dir_;
  QStringList headers_;  // for the C++ compile
  std::map<std::string, std::map<std::string, double>> measured_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    cc_ = QStandardPaths::findExecutable(QStringLiteral("cc"));
    cxx_ = QStandardPaths::findExecutable(QStringLiteral("c++"));
  }

  void matchesTheWorkbench_data() {
    QTest::addColumn<QString>("name");
    for (const auto& [name, c] : cases())
      QTest::newRow(name.c_str()) << QString::fromStdString(name);
  }

  void matchesTheWorkbench() {
    if (cc_.isEmpty()) AIRMOTOR_SKIP("no C compiler (cc) on PATH");
    QFETCH(QString, name);
    const Case c = cases().at(name.toStdString());
    const TimeSeries data = record(160, c.inputs, 3 + std::uint64_t(c.inputs), c.constantLast);
    const std::unique_ptr<Model> model = c.make(data);
    QVERIFY(model);
    const NarxStructure& s = model->structure();
    const Eigen::Index n = data.size();

    // The header, under a prefix of its own.
    const QString prefix = QStringLiteral("m_") + name;
    CHeaderOptions o;
    o.prefix = prefix.toStdString();
    o.source = "test.json";
    const ModelData info = modelDataOf(data);
    o.data = &info;
    const QString header = dir_.filePath(prefix + ".h");
    const Status written = writeCHeader(header, *model, o);
    QVERIFY2(written.ok(), written.message().c_str());
    headers_ << prefix + ".h";

    const QString driver = dir_.filePath(prefix + "_driver.c");
    QVERIFY(writeText(driver, substitute(QString::fromLatin1(kDriver), prefix).toUtf8()));
    const QString exe = dir_.filePath(prefix + "_driver");
    const QByteArray built = run(
        cc_, {"-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wshadow",
              "-Wstrict-prototypes", "-Wcast-qual", "-I", dir_.path(), driver, "-o", exe, "-lm"});
    QVERIFY2(QFileInfo::exists(exe), "the driver did not compile");

    // The record and the rest point on stdin.
    std::ostringstream in;
    in.precision(17);
    in << n << ' ' << s.inputs << '\n';
    for (Eigen::Index k = 0; k < n; ++k) {
      for (int j = 0; j < s.inputs; ++j)
        in << data.u(std::size_t(j))(k) << ' ';
      in << data.y(0)(k) << '\n';
    }
    std::vector<double> uRest;
    for (int j = 0; j < s.inputs; ++j)
      uRest.push_back(data.u(std::size_t(j))(5));
    const double yRest = data.y(0)(5);
    in << yRest;
    for (double v : uRest)
      in << ' ' << v;
    in << '\n';
    const QByteArray output = run(exe, {}, QByteArray::fromStdString(in.str()));
    QVERIFY(!output.isEmpty());

    // The workbench's own predictions.
    const Eigen::VectorXd osa = model->predictOsa(data);
    const Eigen::VectorXd mpo = model->simulate(data);
    std::unique_ptr<ModelStepper> stepper = model->stepper();
    stepper->reset(yRest, uRest.data());
    std::vector<double> rest;
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(kRestSteps, n); ++k) {
      std::vector<double> u;
      for (int j = 0; j < s.inputs; ++j)
        u.push_back(data.u(std::size_t(j))(k));
      rest.push_back(stepper->step(u.data()));
    }

    std::map<std::string, Differences> diff;
    std::istringstream lines(output.toStdString());
    std::string kind;
    Eigen::Index k = 0;
    double value = 0;
    while (lines >> kind >> k >> value) {
      double expected = 0;
      if (kind == "osa") {
        expected = osa(k);
      } else if (kind == "mpo") {
        expected = mpo(k);
      } else {
        QCOMPARE(kind, std::string("rest"));
        expected = rest[std::size_t(k)];
      }
      const double relative = std::abs(value - expected) / std::max(std::abs(expected), 1e-300);
      if (!(relative <= kTolerance))
        QFAIL(qPrintable(QStringLiteral("%1(%2): C %3, workbench %4")
                             .arg(QString::fromStdString(kind))
                             .arg(k)
                             .arg(value, 0, 'g', 17)
                             .arg(expected, 0, 'g', 17)));
      Differences& d = diff[kind];
      d.relative = std::max(d.relative, relative);
      ++d.compared;
    }
    // Every sample that has a prediction was compared.
    QCOMPARE(diff["osa"].compared, int(n - s.maxLag()));
    QCOMPARE(diff["mpo"].compared, int(n - s.maxLag()));  // from k = -1 when maxLag = 0
    QCOMPARE(diff["rest"].compared, std::min(kRestSteps, int(n)));
    for (const auto& [what, d] : diff) {
      measured_[name.toStdString()][what] = d.relative;
      qInfo("%s %s: max relative difference %.3g over %d samples", qPrintable(name), what.c_str(),
            d.relative, d.compared);
    }
  }

  // Issue 22, item 3: the header of a model of two outputs (an MLP and an ARX member) runs from
  // rest as MimoModel::simulate runs a record whose first maxLag samples are that rest: every
  // output of every sample, to kTolerance.
  void aModelOfSeveralOutputsMatchesTheWorkbench() {
    if (cc_.isEmpty()) AIRMOTOR_SKIP("no C compiler (cc) on PATH");
    const TimeSeries base = record(160, 1, 9, false);
    const NarxStructure s = lags(2, 2, 1, 1);
    Eigen::VectorXd u = base.u(0), y1 = base.y(0);
    Eigen::VectorXd y2 = (y1.array() * 0.01).sin().matrix() + u;
    for (Eigen::Index k = 0; k < s.maxLag(); ++k) {  // at rest where the free run starts
      u(k) = u(s.maxLag());
      y1(k) = y1(s.maxLag());
      y2(k) = y2(s.maxLag());
    }
    const TimeSeries data =
        TimeSeries::create(base.ts(), {{"u", "V", u}}, {{"y1", "", y1}, {"y2", "", y2}}).value();
    FitOptions o = options(ModelKind::Mlp, s);
    o.hidden = {3};
    o.epochs = 5;
    Result<MimoFitResult> fit = fitMimo(RecordSet(data), nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    std::vector<std::unique_ptr<Model>> members;
    members.push_back(fit->model->member(0).clone());
    const TimeSeries second = fit->model->memberData(data, 1).value();
    NarxStructure member = s;
    member.inputs = 2;  // u and the other output
    members.push_back(std::make_unique<ArxModel>(ArxModel::fit(member, second).value()));
    const MimoModel model = MimoModel::create(std::move(members), 1).value();
    CHeaderOptions h;
    h.prefix = "two";
    const QString header = dir_.filePath("two.h");
    const Status written = writeCHeader(header, model, h);
    QVERIFY2(written.ok(), written.message().c_str());
    headers_ << "two.h";  // compiled as C++ with the others
    const QString driver = dir_.filePath("two_driver.c");
    QVERIFY(writeText(driver, R"(#include <stdio.h>
#include "two.h"
static double u[1000], y[1000][2];
int main(void) {
  int n = 0;
  if (scanf("%d", &n) != 1 || n < TWO_MAX_LAG + 1 || n > 1000) return 2;
  for (int k = 0; k < n; ++k)
    if (scanf("%lf %lf %lf", &u[k], &y[k][0], &y[k][1]) != 3) return 4;
  two_state s;
  double next[2];
  two_init(&s, y[TWO_MAX_LAG - 1], &u[TWO_MAX_LAG - 1]);
  for (int k = TWO_MAX_LAG - 1; k + 1 < n; ++k) {
    two_step(&s, &u[k], next);
    printf("%d %.17g %.17g\n", k + 1, next[0], next[1]);
  }
  return 0;
}
)"));
    const QString exe = dir_.filePath("two_driver");
    run(cc_, {"-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wshadow", "-I",
              dir_.path(), driver, "-o", exe, "-lm"});
    QVERIFY2(QFileInfo::exists(exe), "the driver did not compile");
    std::ostringstream in;
    in.precision(17);
    in << data.size() << '\n';
    for (Eigen::Index k = 0; k < data.size(); ++k)
      in << u(k) << ' ' << y1(k) << ' ' << y2(k) << '\n';
    const QByteArray output = run(exe, {}, QByteArray::fromStdString(in.str()));
    const Eigen::MatrixXd free = model.simulate(data);
    std::istringstream lines(output.toStdString());
    Eigen::Index k = 0;
    double a = 0, b = 0;
    int compared = 0;
    while (lines >> k >> a >> b) {
      for (const auto& [c, value] : {std::pair{0, a}, std::pair{1, b}}) {
        const double expected = free(k, c);
        QVERIFY2(
            std::abs(value - expected) <= kTolerance * std::max(std::abs(expected), 1e-300),
            qPrintable(
                QString("y%1(%2): C %3, workbench %4").arg(c + 1).arg(k).arg(value).arg(expected)));
      }
      ++compared;
    }
    QCOMPARE(compared, int(data.size() - s.maxLag()));
  }

  // Every header also compiles as C++17 (extern "C", no C-only constructs), all in one
  // translation unit: different prefixes do not collide.
  void compilesAsCxx() {
    if (cxx_.isEmpty()) AIRMOTOR_SKIP("no C++ compiler (c++) on PATH");
    QVERIFY(!headers_.isEmpty());
    QByteArray source;
    for (const QString& h : headers_)
      source += "#include \"" + h.toUtf8() + "\"\n";
    source += "int main() { return 0; }\n";
    const QString file = dir_.filePath("all.cpp");
    QVERIFY(writeText(file, source));
    const QString object = dir_.filePath("all.o");
    run(cxx_, {"-std=c++17", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I", dir_.path(), "-c",
               file, "-o", object});
    QVERIFY2(QFileInfo::exists(object), "the headers did not compile as C++");
  }

  // The header states what it is, and its parameters read back exactly.
  void headerContents() {
    const TimeSeries data = record(120, 1, 4);
    const std::unique_ptr<Model> model = cases().at("arx").make(record(120, 2, 5));
    CHeaderOptions o;
    const ModelData info = modelDataOf(data);
    o.data = &info;
    Result<std::string> text = cHeaderText(*model, o);
    QVERIFY(text.ok());
    const QString t = QString::fromStdString(*text);
    QVERIFY(t.contains("#ifndef AIRMOTOR_MODEL_H"));
    QVERIFY(t.contains("airmotor_model_step("));
    QVERIFY(t.contains("linear ARX model"));
    QVERIFY(t.contains("sample time 0.055 s"));
    // The record's columns in the order of u[] and y, with their units (issue 22); a model
    // file without them still gives the units.
    const QString unwrapped = QString(t).replace(QRegularExpression("\\n \\*\\s+"), " ");
    QVERIFY2(unwrapped.contains(QString::fromStdString(
                 "input u = " + info.inputColumns[0] + " (" + info.inputUnits[0] +
                 "); output y = " + info.outputColumns[0] + " (rev/min)")),
             qPrintable(t.left(1200)));
    ModelData unitsOnly = info;
    unitsOnly.inputColumns.clear();
    unitsOnly.outputColumns.clear();
    o.data = &unitsOnly;
    QVERIFY(QString::fromStdString(*cHeaderText(*model, o)).contains("output unit rev/min"));
    o.data = &info;
    QVERIFY(!t.contains("#include <stdlib.h>"));
    // Every coefficient printed with 17 digits reads back as the same double.
    const auto* arx = dynamic_cast<const ArxModel*>(model.get());
    QVERIFY(arx);
    const qsizetype at =
        t.indexOf("airmotor_model_coefficients[AIRMOTOR_MODEL_REGRESSORS + 1] = {");
    QVERIFY(at > 0);
    const QString list = t.mid(at).section('{', 1, 1).section('}', 0, 0);
    const QStringList items = list.split(',', Qt::SkipEmptyParts);
    QCOMPARE(items.size(), qsizetype(arx->coefficients().size()));
    for (qsizetype i = 0; i < items.size(); ++i)
      QCOMPARE(std::strtod(items[i].trimmed().toLatin1().constData(), nullptr),
               arx->coefficients()(i));
  }

  void refusesWhatItCannotWrite() {
    const std::unique_ptr<Model> model = cases().at("arx").make(record(120, 2, 5));
    CHeaderOptions o;
    for (const char* bad : {"", "9lives", "has-dash", "sp ace"}) {
      o.prefix = bad;
      Result<std::string> text = cHeaderText(*model, o);
      QVERIFY(!text.ok());
      QVERIFY(text.message().find("C identifier") != std::string::npos);
    }
    o.prefix = "ok";
    Eigen::VectorXd p = model->parameters();
    p(0) = std::numeric_limits<double>::quiet_NaN();
    model->setParameters(p);
    Result<std::string> text = cHeaderText(*model, o);
    QVERIFY(!text.ok());
    QVERIFY(text.message().find("not finite") != std::string::npos);
    // (A model kind without a C form cannot be made: cHeaderText visits Model::concrete(), and
    // a kind it lacks does not compile.)
    // A write failure names the file.
    model->setParameters(Eigen::VectorXd::Zero(p.size()));
    const Status st = writeCHeader(dir_.filePath("no/such/dir/m.h"), *model, o);
    QVERIFY(!st.ok());
    QVERIFY(st.message().find("no/such/dir/m.h") != std::string::npos);
  }

  void cleanupTestCase() {
    for (const auto& [name, kinds] : measured_) {
      std::string line = name;
      for (const auto& [kind, v] : kinds) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, " %s %.2g", kind.c_str(), v);
        line.append(buffer);
      }
      qInfo("%s", line.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestCHeader)
#include "test_c_header.moc"

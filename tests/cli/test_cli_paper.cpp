// `airmotor paper` (DESIGN.md section 6; issue 9): every promised file is written, the PDF
// renders page by page, the HTML's figures exist, the numbers in paper.json agree with what the
// written files give when recomputed independently (the residuals, `airmotor validate` and
// `airmotor control` on the saved models, the control CSVs), anti-windup cuts the overshoot as
// in the study, and two runs with the same seed agree to the last digit apart from timings.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <cmath>
#include <map>
#include <vector>

#include "cli/cli_runner.h"

using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

// paper takes a few seconds here; a loaded CI machine gets five minutes.
Run runPaper(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(AIRMOTOR_CLI), QStringList{"paper"} + args);
  if (!p.waitForFinished(300000)) return {};
  return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

// The rows of a CSV file (comment lines skipped) by column name.
std::map<QString, QStringList> readColumns(const QString& path) {
  std::map<QString, QStringList> columns;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return columns;
  QTextStream in(&f);
  QStringList header;
  while (!in.atEnd()) {
    const QString line = in.readLine();
    if (line.startsWith('#') || line.isEmpty()) continue;
    const QStringList cells = line.split(',');
    if (header.isEmpty()) {
      header = cells;
      continue;
    }
    for (int i = 0; i < header.size() && i < cells.size(); ++i)
      columns[header[i]].append(cells[i]);
  }
  return columns;
}

std::vector<double> numbers(const QStringList& cells) {
  std::vector<double> v;
  for (const QString& c : cells)
    v.push_back(c.toDouble());
  return v;
}

bool close(double a, double b, double rel = 1e-9) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

// The object without timings: every key ending in "_seconds", at any depth.
QJsonValue withoutTimings(const QJsonValue& v) {
  if (v.isObject()) {
    QJsonObject o;
    const QJsonObject in = v.toObject();
    for (auto it = in.begin(); it != in.end(); ++it)
      if (!it.key().endsWith("_seconds")) o.insert(it.key(), withoutTimings(it.value()));
    return o;
  }
  if (v.isArray()) {
    QJsonArray a;
    for (const QJsonValue& x : v.toArray())
      a.append(withoutTimings(x));
    return a;
  }
  return v;
}

// The value at a path of keys, e.g. at(paper, {"report", "pages"}); undefined where missing.
QJsonValue at(const QJsonObject& o, std::initializer_list<QString> keys) {
  QJsonValue v = o;
  for (const QString& k : keys)
    v = v.toObject().value(k);
  return v;
}

QJsonObject readJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

const char* const kModels[] = {"mlp", "elman", "anfis"};

}  // namespace

class TestCliPaper : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(a_.isValid() && b_.isValid());
    // The second run, for deterministicForASeed, goes beside the first (under the sanitizers a
    // run takes 15 s, and this test is the longest in the suite).
    // It runs as `--seeds 2..2` (issue 19's summary over seeds), which writes seed 2's study in
    // seed-2/ and the summary beside it.
    second_.start(QStringLiteral(AIRMOTOR_CLI), {"paper", "--out", b_.path(), "--seeds", "2..2"});
    // And the study as written, beside them too.
    study_.start(QStringLiteral(AIRMOTOR_CLI),
                 {"paper", "--out", c_.path(), "--scenario", "study", "--seed", "2", "--json"});
    QElapsedTimer timer;
    timer.start();
    const Run r = runPaper({"--out", a_.path(), "--seed", "2", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    qInfo("airmotor paper took %.1f s", timer.elapsed() / 1000.0);
    QVERIFY(r.err.contains("airmotor paper:"));  // progress lines
    stdout_ = QJsonDocument::fromJson(r.out).object();
    QVERIFY2(!stdout_.isEmpty(), r.out.constData());
    paper_ = readJson(QDir(a_.path()).filePath("paper.json"));
    QVERIFY(!paper_.isEmpty());
  }

  void stdoutIsPaperJson() {
    QCOMPARE(stdout_, paper_);
    QCOMPARE(paper_["format"].toString(), QString("airmotor-paper"));
    QCOMPARE(paper_["seed"].toDouble(), 2.0);
  }

  void everyPromisedFileExists() {
    const QDir dir(a_.path());
    QStringList promised{"data.csv",   "table2.csv",  "pi_none.csv", "pi_clamp.csv",
                         "report.pdf", "report.html", "paper.json"};
    for (const char* m : kModels)
      promised << QString("%1.json").arg(m) << QString("%1_validation.json").arg(m)
               << QString("%1_residuals.csv").arg(m);
    // The counterparts of the study's Fig. 4-10, 12, 15, 17 and 18, each as PNG and PDF.
    const QStringList figures{"fig04", "fig05", "fig06", "fig07", "fig08", "fig09",
                              "fig10", "fig12", "fig15", "fig17", "fig18"};
    const QStringList all = dir.entryList(QDir::Files);
    for (const QString& fig : figures) {
      for (const char* suffix : {".png", ".pdf"}) {
        const QStringList match =
            all.filter(QRegularExpression("^" + fig + "_\\w+\\" + suffix + "$"));
        QVERIFY2(match.size() == 1, qPrintable(fig + suffix));
        promised << match.front();
      }
    }
    for (const QJsonValue& f : paper_["files"].toArray())
      QVERIFY2(promised.contains(f.toString()) || f.toString().startsWith("fig"),
               qPrintable(f.toString()));
    const QJsonArray listed = paper_["files"].toArray();
    for (const QString& f : promised) {
      QVERIFY2(dir.exists(f), qPrintable(f));
      QVERIFY2(QFileInfo(dir.filePath(f)).size() > 0, qPrintable(f));
      QVERIFY2(listed.contains(f), qPrintable(f + " is not in paper.json's files"));
      QFile file(dir.filePath(f));
      QVERIFY(file.open(QIODevice::ReadOnly));
      const QByteArray head = file.read(8);
      if (f.endsWith(".png")) QVERIFY2(head.startsWith("\x89PNG"), qPrintable(f));
      if (f.endsWith(".pdf")) QVERIFY2(head.startsWith("%PDF-"), qPrintable(f));
    }
    int number = 0;
    for (const QJsonValue& fig : paper_["figures"].toArray()) {
      const QString caption = fig["caption"].toString();
      QVERIFY2(caption.contains("the study's") || fig["name"].toString() == "fig00_record",
               qPrintable(caption));
      QCOMPARE(fig["number"].toInt(), ++number);  // numbered by the report, in order
      QVERIFY2(!caption.startsWith("Figure"), qPrintable(caption));
    }
  }

  // pdftoppm renders every page the report says it has.
  void pdfRenders() {
    const QDir dir(a_.path());
    const int pages = at(paper_, {"report", "pages"}).toInt();
    QVERIFY(pages >= 5);
    QTemporaryDir out;
    const int code = QProcess::execute(
        "pdftoppm", {"-r", "40", "-png", dir.filePath("report.pdf"), out.filePath("page")});
    // scripts/setup.sh installs poppler-utils: without it the test fails, not skips (issue 20).
    QVERIFY2(code != -2, "pdftoppm (poppler-utils) is not installed");
    QCOMPARE(code, 0);
    QCOMPARE(int(QDir(out.path()).entryList({"page*.png"}).size()), pages);
    // Figures as vector drawing: the report embeds no raster image.
    QProcess images;
    images.start("pdfimages", {"-list", dir.filePath("report.pdf")});
    QVERIFY(images.waitForFinished(60000));
    QCOMPARE(QString(images.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts).size(), 2);
  }

  void htmlReferencesExistingFigures() {
    const QDir dir(a_.path());
    QFile f(dir.filePath("report.html"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString html = QString::fromUtf8(f.readAll());
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    QVERIFY(html.contains("</html>"));
    QCOMPARE(html.count("<table>"), html.count("</table>"));
    QVERIFY(html.count("<table>") >= 5);
    int refs = 0;
    const QRegularExpression src("src=\"([^\"]+)\"");
    for (auto it = src.globalMatch(html); it.hasNext(); ++refs) {
      const QString file = it.next().captured(1);
      QVERIFY2(!file.startsWith('/'), qPrintable(file));  // relative: the folder moves whole
      QVERIFY2(QFileInfo(dir.filePath(file)).size() > 0, qPrintable(file));
    }
    QCOMPARE(refs, int(paper_["figures"].toArray().size()));
  }

  // Table 2 recomputed from the MLP's residuals file, and every model re-validated from its saved
  // JSON with `airmotor validate`.
  void table2AgreesWithTheFiles() {
    const QDir dir(a_.path());
    const QJsonObject table2 = paper_["table2"].toObject();
    auto columns = readColumns(dir.filePath("mlp_residuals.csv"));
    QVERIFY(!columns["set"].isEmpty());
    const std::vector<double> e = numbers(columns["e_osa"]);
    const double ts = at(paper_, {"data", "ts"}).toDouble();
    double sse = 0, iae = 0, itae = 0;
    int n = 0, skipped = 0;
    for (std::size_t k = 0; k < e.size(); ++k) {
      if (columns["set"][int(k)] != "test") continue;
      if (skipped < 2) {  // the initial conditions: ny = nu = 2 lags
        ++skipped;
        continue;
      }
      sse += e[k] * e[k];
      iae += std::abs(e[k]) * ts;
      itae += n * ts * std::abs(e[k]) * ts;
      ++n;
    }
    const QJsonObject osa = at(table2, {"mlp", "test", "osa"}).toObject();
    QCOMPARE(osa["n"].toDouble(), double(n));
    QVERIFY2(close(osa["sse"].toDouble(), sse, 1e-9), qPrintable(QString::number(sse)));
    QVERIFY(close(osa["mse"].toDouble(), sse / n, 1e-9));
    QVERIFY(close(osa["ise"].toDouble(), sse * ts, 1e-9));
    QVERIFY(close(osa["iae"].toDouble(), iae, 1e-9));
    QVERIFY(close(osa["itae"].toDouble(), itae, 1e-9));

    for (const char* m : kModels) {
      const Run r = runCli({"validate", "--model", dir.filePath(QString("%1.json").arg(m)),
                            "--data", dir.filePath("data.csv"), "--split", "0.5", "--json"});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject sets = QJsonDocument::fromJson(r.out).object()["sets"].toObject();
      for (const char* set : {"estimation", "test"})
        for (const char* kind : {"osa", "mpo"})
          for (const char* key : {"itae", "iae", "ise", "sse", "mse"}) {
            const double mine = at(table2, {m, set, kind, key}).toDouble();
            const double theirs = at(sets, {set, kind, key}).toDouble();
            QVERIFY2(close(mine, theirs, 1e-9),
                     qPrintable(QString("%1 %2 %3 %4: paper %5, validate %6")
                                    .arg(m, set, kind, key)
                                    .arg(mine)
                                    .arg(theirs)));
          }
      // The model block holds the same validation as the model's own file.
      QCOMPARE(at(paper_, {"models", m, "validation"}).toObject(),
               readJson(dir.filePath(QString("%1_validation.json").arg(m))));
    }
    // The CSV copy of Table 2 holds the same numbers.
    columns = readColumns(dir.filePath("table2.csv"));
    QCOMPARE(columns["model"].size(), 12);
    for (int i = 0; i < 12; ++i) {
      const QString m = columns["model"][i], kind = columns["prediction"][i],
                    set = columns["set"][i];
      for (const char* key : {"itae", "iae", "ise", "sse", "mse"})
        QVERIFY(
            close(columns[key][i].toDouble(), at(table2, {m, set, kind, key}).toDouble(), 1e-15));
    }
  }

  // The overshoots recomputed from the control CSVs, and `airmotor control` on the saved ANFIS
  // model with the settings paper.json states gives the same run; with anti-windup the overshoot
  // is well below (the study's figures are checked against its text in
  // studyOvershootsAreThoseOfItsText). The settings themselves (kp, ki, setpoint, limit) are not
  // compared with literals: the study's text gives none of them, and a literal here would only
  // repeat the code's constant (issue 20, item 6); what is checked is that they are the ones the
  // written runs were made with.
  void controlAgreesWithTheFiles() {
    const QDir dir(a_.path());
    const QJsonObject control = paper_["control"].toObject();
    const double setpoint = control["setpoint"].toDouble();
    std::map<QString, double> overshoot;
    for (const char* mode : {"none", "clamp"}) {
      const QJsonObject run = at(control, {"runs", mode}).toObject();
      QVERIFY(run["setpoint_reached"].toBool());  // the default seed's model reaches it
      auto columns = readColumns(dir.filePath(run["file"].toString()));
      QCOMPARE(int(columns.size()), 5);
      for (const char* column : {"t", "r", "y", "u", "u_unsat"})
        QVERIFY2(columns.count(column) == 1, column);
      const std::vector<double> r = numbers(columns["r"]), y = numbers(columns["y"]),
                                u = numbers(columns["u"]);
      const double ts = at(paper_, {"data", "ts"}).toDouble();
      QCOMPARE(double(y.size()), std::round(control["duration"].toDouble() / ts));
      double peak = y[0];
      for (std::size_t k = 0; k < y.size(); ++k) {
        QCOMPARE(r[k], setpoint);  // the CSV's reference is the setpoint paper.json states
        peak = std::max(peak, y[k]);
        QVERIFY(u[k] >= control["u_min"].toDouble() - 1e-9);
        QVERIFY(u[k] <= control["u_max"].toDouble() + 1e-9);
      }
      const double recomputed = std::max(0.0, (peak - setpoint) / (setpoint - y[0])) * 100.0;
      overshoot[mode] = run["overshoot_percent"].toDouble();
      QVERIFY2(close(overshoot[mode], recomputed, 1e-9), qPrintable(QString::number(recomputed)));

      const auto number = [&control](const char* key) {
        return QString::number(control[key].toDouble(), 'g', 17);
      };
      const Run cliRun = runCli({"control", "--plant", dir.filePath(control["plant"].toString()),
                                 "--kp", number("kp"), "--ki", number("ki"), "--setpoint",
                                 number("setpoint"), "--limit", control["limit"].toString(),
                                 "--anti-windup", mode, "--duration", number("duration"), "--json",
                                 "--out", dir.filePath(QString("check_%1.csv").arg(mode))});
      QVERIFY2(cliRun.exitCode == 0, cliRun.err.constData());
      const QJsonObject cli = QJsonDocument::fromJson(cliRun.out).object();
      for (const char* key : {"overshoot_percent", "iae", "itae", "max_abs_u", "u_min", "u_max"})
        QVERIFY2(close(cli[key].toDouble(), run[key].toDouble(), 1e-12), key);
    }
    // Issue 19's criteria for the study's qualitative result: a windup overshoot of at least
    // 20 %, at least halved with anti-windup.
    QVERIFY2(overshoot["none"] >= 20.0, qPrintable(QString::number(overshoot["none"])));
    QVERIFY2(overshoot["clamp"] <= 0.5 * overshoot["none"],
             qPrintable(QString::number(overshoot["clamp"])));
  }

  // The default scenario is feasible on the plant itself (issue 19): the same PI, with the same
  // limit in counts, on the simulated motor reaches the setpoint, and anti-windup at least halves
  // a windup overshoot of at least 20 % there too.
  void theScenarioHoldsOnTheMotorItself() {
    const QJsonObject control = paper_["control"].toObject();
    QCOMPARE(paper_["scenario"].toString(), QStringLiteral("feasible"));
    const auto number = [&control](const char* key) {
      return QString::number(control[key].toDouble(), 'g', 17);
    };
    std::map<QString, QJsonObject> runs;
    for (const char* mode : {"none", "clamp"}) {
      const Run r =
          runCli({"control", "--plant", "sim:low", "--kp", number("kp"), "--ki", number("ki"),
                  "--setpoint", number("setpoint"), "--limit", control["limit"].toString(),
                  "--anti-windup", mode, "--duration", number("duration"), "--json", "--out",
                  QDir(a_.path()).filePath(QString("motor_%1.csv").arg(mode))});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      runs[mode] = QJsonDocument::fromJson(r.out).object();
      // The same counts on the motor as on its model (the record's actuator).
      QCOMPARE(runs[mode]["u_min"].toDouble(), control["u_min"].toDouble());
      QCOMPARE(runs[mode]["u_max"].toDouble(), control["u_max"].toDouble());
      QVERIFY2(std::abs(runs[mode]["steady_state_error"].toDouble()) <
                   0.05 * control["setpoint"].toDouble(),
               mode);
    }
    const double none = runs["none"]["overshoot_percent"].toDouble();
    QVERIFY2(none >= 20.0, qPrintable(QString::number(none)));
    QVERIFY2(runs["clamp"]["overshoot_percent"].toDouble() <= 0.5 * none,
             qPrintable(QString::number(runs["clamp"]["overshoot_percent"].toDouble())));
  }

  // `--scenario study` is the study as written: its PRBS and its limit of the trained travel
  // in counts; on seed 2 its ANFIS test bed gives the study's windup overshoot (44 % in its text)
  // within 1 point, and at least halved with anti-windup.
  void theStudyScenarioIsTheStudysText() {
    if (study_.state() != QProcess::NotRunning) QVERIFY(study_.waitForFinished(300000));
    QCOMPARE(study_.exitCode(), 0);
    const QJsonObject paper = QJsonDocument::fromJson(study_.readAllStandardOutput()).object();
    QCOMPARE(paper["scenario"].toString(), QStringLiteral("study"));
    QCOMPARE(at(paper, {"data", "signal"}).toString(), QStringLiteral("prbs"));
    QCOMPARE(at(paper, {"data", "levels"}).toInt(), 2);
    const QJsonObject runs = at(paper, {"control", "runs"}).toObject();
    const double none = runs["none"].toObject()["overshoot_percent"].toDouble();
    const double clamp = runs["clamp"].toObject()["overshoot_percent"].toDouble();
    const double studyNone = at(paper, {"control", "study_overshoot_percent", "none"}).toDouble();
    QVERIFY2(std::abs(none - studyNone) < 1.0, qPrintable(QString::number(none)));
    QVERIFY2(clamp <= 0.5 * none, qPrintable(QString::number(clamp)));
    QCOMPARE(at(paper, {"control", "u_min"}).toDouble(), -716.0);
    QCOMPARE(at(paper, {"control", "u_max"}).toDouble(), -650.0);
  }

  // The study's overshoots (its section IV: "the overshoot magnitude for the without anti-windup
  // is 44%, ... 'with anti-wind up' is 11%"), read from the study's own text, are the ones
  // paper.json and the report quote (issue 20, item 6: not a literal copied from the code). The
  // text lives beside the repository (docs/paper.md: ../shared/study/); without it the test fails
  // rather than skips, so that a run without the study cannot pass for one with it.
  void studyOvershootsAreThoseOfItsText() {
    QFile study(QStringLiteral(AIRMOTOR_SOURCE_DIR "/../shared/study/000_5a67fe83bff65233.txt"));
    QVERIFY2(study.open(QIODevice::ReadOnly),
             qPrintable(study.fileName() + ": the study's text is not there"));
    const QString text = QString::fromUtf8(study.readAll());
    const QRegularExpressionMatch none =
        QRegularExpression("overshoot magnitude for the without anti-windup is (\\d+(?:\\.\\d+)?)%")
            .match(text);
    const QRegularExpressionMatch with =
        QRegularExpression("overshoot magnitude for 'with anti-wind up' is (\\d+(?:\\.\\d+)?)%")
            .match(text);
    QVERIFY2(none.hasMatch() && with.hasMatch(), "the study's text no longer says its overshoots");
    const QString noneText = none.captured(1), withText = with.captured(1);
    const double studyNone = noneText.toDouble(), studyWith = withText.toDouble();

    const QJsonObject control = paper_["control"].toObject();
    QCOMPARE(at(control, {"study_overshoot_percent", "none"}).toDouble(), studyNone);
    QCOMPARE(at(control, {"study_overshoot_percent", "with"}).toDouble(), studyWith);
    QCOMPARE(at(control, {"runs", "none", "study_overshoot_percent"}).toDouble(), studyNone);
    QCOMPARE(at(control, {"runs", "clamp", "study_overshoot_percent"}).toDouble(), studyWith);

    // The report: Table 5's caption, its "Study (%)" column and the paragraph after it.
    QFile f(QDir(a_.path()).filePath("report.html"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString html = QString::fromUtf8(f.readAll());
    const QString caption = QString(
                                "Table 5: the step responses (the study: %1 % overshoot without "
                                "anti-windup, %2 % with it).")
                                .arg(noneText, withText);
    QVERIFY2(html.contains(caption), qPrintable(caption));
    const QRegularExpression row(
        "<tr><td>(with(?:out)? anti-windup[^<]*)</td><td "
        "class=\"num\">[^<]*</td><td class=\"num\">([^<]*)</td>");
    int rows = 0;
    for (auto it = row.globalMatch(html); it.hasNext(); ++rows) {
      const QRegularExpressionMatch m = it.next();
      const double expected = m.captured(1).startsWith("without") ? studyNone : studyWith;
      QVERIFY2(m.captured(2).toDouble() == expected,
               qPrintable(m.captured(1) + ": " + m.captured(2)));
    }
    QCOMPARE(rows, 2);
    QVERIFY(html.contains(QString("The study reports %1 % and %2 %.").arg(noneText, withText)));
  }

  // The same seed, the same study: paper.json agrees to the last digit apart from timings, and
  // the record is the same file.
  void deterministicForASeed() {
    QVERIFY(second_.waitForFinished(300000));
    QVERIFY2(second_.exitCode() == 0, second_.readAllStandardError().constData());
    const QJsonObject second = readJson(QDir(b_.path()).filePath("seed-2/paper.json"));
    QVERIFY(!second.isEmpty());
    QCOMPARE(withoutTimings(second), withoutTimings(paper_));
    QFile d1(QDir(a_.path()).filePath("data.csv")), d2(QDir(b_.path()).filePath("seed-2/data.csv"));
    QVERIFY(d1.open(QIODevice::ReadOnly) && d2.open(QIODevice::ReadOnly));
    QCOMPARE(d1.readAll(), d2.readAll());
  }

  // Issue 19: `--seeds A..B` sums up whether the study's result holds on each seed, by the
  // issue's criteria, recomputed here from the seed's paper.json.
  void theSeedSummaryAppliesTheCriteria() {
    if (second_.state() != QProcess::NotRunning) QVERIFY(second_.waitForFinished(300000));
    QCOMPARE(second_.exitCode(), 0);
    const QJsonObject summary = readJson(QDir(b_.path()).filePath("seeds.json"));
    QCOMPARE(summary["of"].toInt(), 1);
    const QJsonObject row = summary["seeds"].toArray().first().toObject();
    QCOMPARE(row["seed"].toInt(), 2);
    const QJsonObject runs = paper_["control"].toObject()["runs"].toObject();
    const double without = runs["none"].toObject()["overshoot_percent"].toDouble();
    const double with = runs["clamp"].toObject()["overshoot_percent"].toDouble();
    QCOMPARE(row["overshoot_without_percent"].toDouble(), without);
    QCOMPARE(row["overshoot_with_percent"].toDouble(), with);
    double worstFit = 1e300;
    for (const QString m : {"mlp", "elman", "anfis"})
      worstFit = std::min(
          worstFit,
          paper_["models"][m]["validation"]["sets"]["test"]["mpo"]["fit_percent"].toDouble());
    const bool holds = runs["none"].toObject()["setpoint_reached"].toBool() &&
                       runs["clamp"].toObject()["setpoint_reached"].toBool() && without >= 20.0 &&
                       with <= 0.5 * without && worstFit >= 70.0;
    QCOMPARE(row["holds"].toBool(), holds);
    QCOMPARE(summary["holding"].toInt(), int(holds));
    QVERIFY(holds);  // seed 2 is one of the two seeds where it does today (issue 19)
    QFile csv(QDir(b_.path()).filePath("seeds.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(csv.readAll()).trimmed().split('\n');
    QCOMPARE(lines.size(), 2);
    QVERIFY(lines[1].startsWith("2,1,1,"));
  }

  void usageErrors() {
    QCOMPARE(runPaper({}).exitCode, 2);
    QCOMPARE(runPaper({"--out", b_.filePath("x"), "--seed", "abc"}).exitCode, 2);
    QCOMPARE(runPaper({"--out", b_.filePath("x"), "--epochs", "3"}).exitCode, 2);
    QCOMPARE(runPaper({"--out", b_.filePath("x"), "--seeds", "3..1"}).exitCode, 2);
    QCOMPARE(runPaper({"--out", b_.filePath("x"), "--seeds", "1..2", "--seed", "1"}).exitCode, 2);
    const Run scenario = runPaper({"--out", b_.filePath("x"), "--scenario", "paperless"});
    QCOMPARE(scenario.exitCode, 2);
    QVERIFY(scenario.err.contains("--scenario"));
    QVERIFY(!QDir(b_.filePath("x")).exists());  // nothing written on a usage error
    const Run help = runPaper({"--help"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY(help.out.contains("usage: airmotor paper"));
  }

 private:
  QTemporaryDir a_, b_;
  QProcess second_, study_;
  QTemporaryDir c_;
  QJsonObject stdout_, paper_;
};

QTEST_GUILESS_MAIN(TestCliPaper)
#include "test_cli_paper.moc"

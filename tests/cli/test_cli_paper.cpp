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
    for (const QJsonValue& fig : paper_["figures"].toArray()) {
      const QString caption = fig["caption"].toString();
      QVERIFY2(caption.contains("the study's") || fig["name"].toString() == "fig00_record",
               qPrintable(caption));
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
    if (code == -2) QSKIP("pdftoppm (poppler-utils) is not installed");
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
  // model gives the same run; with anti-windup the overshoot is well below (the study: 44 % and
  // 11 %).
  void controlAgreesWithTheFilesAndTheStudy() {
    const QDir dir(a_.path());
    const QJsonObject control = paper_["control"].toObject();
    QCOMPARE(control["kp"].toDouble(), -0.5);
    QCOMPARE(control["ki"].toDouble(), -3.0);
    QCOMPARE(control["setpoint"].toDouble(), 200.0);
    QCOMPARE(at(control, {"study_overshoot_percent", "none"}).toDouble(), 44.0);
    QCOMPARE(at(control, {"study_overshoot_percent", "with"}).toDouble(), 11.0);
    std::map<QString, double> overshoot;
    for (const char* mode : {"none", "clamp"}) {
      const QJsonObject run = at(control, {"runs", mode}).toObject();
      QVERIFY(run["setpoint_reached"].toBool());  // the default seed's model reaches 200
      auto columns = readColumns(dir.filePath(run["file"].toString()));
      QCOMPARE(int(columns.size()), 5);
      for (const char* column : {"t", "r", "y", "u", "u_unsat"})
        QVERIFY2(columns.count(column) == 1, column);
      const std::vector<double> y = numbers(columns["y"]), u = numbers(columns["u"]);
      QCOMPARE(int(y.size()), 364);  // round(20 / 0.055)
      double peak = y[0];
      for (std::size_t k = 0; k < y.size(); ++k) {
        peak = std::max(peak, y[k]);
        QVERIFY(u[k] >= control["u_min"].toDouble() - 1e-9);
        QVERIFY(u[k] <= control["u_max"].toDouble() + 1e-9);
      }
      const double recomputed = std::max(0.0, (peak - 200.0) / (200.0 - y[0])) * 100.0;
      overshoot[mode] = run["overshoot_percent"].toDouble();
      QVERIFY2(close(overshoot[mode], recomputed, 1e-9), qPrintable(QString::number(recomputed)));

      const Run r =
          runCli({"control", "--plant", dir.filePath("anfis.json"), "--kp", "-0.5", "--ki", "-3",
                  "--setpoint", "200", "--limit", "-716:-650", "--anti-windup", mode, "--duration",
                  "20", "--json", "--out", dir.filePath(QString("check_%1.csv").arg(mode))});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject cli = QJsonDocument::fromJson(r.out).object();
      for (const char* key : {"overshoot_percent", "iae", "itae", "max_abs_u", "u_min", "u_max"})
        QVERIFY2(close(cli[key].toDouble(), run[key].toDouble(), 1e-12), key);
    }
    QVERIFY2(overshoot["none"] > 30.0, qPrintable(QString::number(overshoot["none"])));
    QVERIFY2(overshoot["clamp"] < 0.5 * overshoot["none"],
             qPrintable(QString::number(overshoot["clamp"])));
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
    QVERIFY(!QDir(b_.filePath("x")).exists());  // nothing written on a usage error
    const Run help = runPaper({"--help"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY(help.out.contains("usage: airmotor paper"));
  }

 private:
  QTemporaryDir a_, b_;
  QProcess second_;
  QJsonObject stdout_, paper_;
};

QTEST_GUILESS_MAIN(TestCliPaper)
#include "test_cli_paper.moc"

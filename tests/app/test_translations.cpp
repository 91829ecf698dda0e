// Issue 9: the German and Simplified Chinese translations are embedded (":/i18n/*.qm"), complete,
// keep every placeholder of their source, and translate the workbench's window when installed.
#include <QCoreApplication>
#include <QDockWidget>
#include <QFile>
#include <QLibraryInfo>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "test_skip.h"
#include "workbench/language.h"
#include "workbench/main_window.h"

using namespace airmotor;

namespace {

const QString kTranslations = QStringLiteral(AIRMOTOR_SOURCE_DIR "/translations");

struct Entry {
  QString context;
  QString source;
  bool numerus = false;
  bool finished = false;
  QStringList forms;  // one, or the numerus forms
};

// Reads every message of a Qt Linguist .ts file.
QList<Entry> readTs(const QString& path) {
  QList<Entry> entries;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return entries;
  QXmlStreamReader xml(&file);
  QString context;
  Entry entry;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    const auto name = xml.name();
    if (name == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (name == QLatin1String("message")) {
      entry = Entry();
      entry.context = context;
      entry.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
    } else if (name == QLatin1String("source")) {
      entry.source = xml.readElementText();
    } else if (name == QLatin1String("translation")) {
      const auto type = xml.attributes().value(QLatin1String("type"));
      if (type == QLatin1String("vanished") || type == QLatin1String("obsolete")) continue;
      entry.finished = type != QLatin1String("unfinished");
      if (entry.numerus) {
        while (xml.readNextStartElement())
          entry.forms << xml.readElementText();
      } else {
        entry.forms << xml.readElementText();
      }
      entries << entry;
    }
  }
  return entries;
}

// The %1..%99 and %n placeholders of a text, sorted ("%1 of %2 %" gives %1, %2).
QStringList placeholders(const QString& text) {
  static const QRegularExpression re(QStringLiteral("%(?:[1-9][0-9]?|n)"));
  QStringList list;
  for (const QRegularExpressionMatch& m : re.globalMatch(text))
    list << m.captured();
  list.sort();
  return list;
}

void removeTranslators() {
  for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace

class TestTranslations : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_translations");
    QSettings().clear();
  }
  void cleanup() { removeTranslators(); }

  void languages_data() {
    QTest::addColumn<QString>("code");
    QTest::newRow("German") << QStringLiteral("de");
    QTest::newRow("Simplified Chinese") << QStringLiteral("zh_CN");
  }

  void qmResourceLoads_data() { languages_data(); }
  void qmResourceLoads() {
    QFETCH(QString, code);
    const QString path = QStringLiteral(":/i18n/airmotor_%1.qm").arg(code);
    QVERIFY2(QFile::exists(path), qPrintable(path));
    QTranslator translator;
    QVERIFY(translator.load(path));
    QVERIFY(!translator.isEmpty());
    QCOMPARE(installTranslators(code).isEmpty(), false);
  }

  void englishInstallsNothing() {
    QVERIFY(installTranslators(QStringLiteral("en")).isEmpty());
    QVERIFY(QCoreApplication::instance()->findChildren<QTranslator*>().isEmpty());
    QCOMPARE(MainWindow::tr("&File"), QStringLiteral("&File"));
  }

  void samplesTranslate_data() {
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("context");
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("expected");
    const auto both = [](const char* tag, const char* context, const char* source,
                         const QString& de, const QString& zh) {
      QTest::addRow("de: %s", tag) << QStringLiteral("de") << QString::fromLatin1(context)
                                   << QString::fromUtf8(source) << de;
      QTest::addRow("zh_CN: %s", tag) << QStringLiteral("zh_CN") << QString::fromLatin1(context)
                                      << QString::fromUtf8(source) << zh;
    };
    both("File menu", "airmotor::MainWindow", "&File", QStringLiteral("&Datei"),
         QStringLiteral("文件(&F)"));
    both("Help menu", "airmotor::MainWindow", "&Help", QStringLiteral("&Hilfe"),
         QStringLiteral("帮助(&H)"));
    both("Validation dock", "airmotor::MainWindow", "Validation", QStringLiteral("Validierung"),
         QStringLiteral("验证"));
    both("Control dock", "airmotor::MainWindow", "Control", QStringLiteral("Regelung"),
         QStringLiteral("控制"));
    both("a tooltip", "airmotor::TrainingDock", "Maximum number of training epochs",
         QStringLiteral("Höchstzahl der Trainingsepochen"), QStringLiteral("最大训练轮数"));
    both("a placeholder", "airmotor::MainWindow", "Reading %1...", QStringLiteral("Lese %1..."),
         QStringLiteral("正在读取 %1..."));
    both("the library's strings", "airmotor::StepMetricsTable", "Overshoot (%)",
         QStringLiteral("Überschwingen (%)"), QStringLiteral("超调量 (%)"));
    both("the library's setpoint", "airmotor::StepMetricsTable", "Setpoint (%1)",
         QStringLiteral("Sollwert (%1)"), QStringLiteral("设定值 (%1)"));
    both("Settings dialog", "airmotor::SettingsDialog",
         "The language applies the next time the workbench starts.",
         QStringLiteral("Die Sprache wird beim nächsten Start der Workbench übernommen."),
         QStringLiteral("语言将在工作台下次启动时生效。"));
  }
  void samplesTranslate() {
    QFETCH(QString, code);
    QFETCH(QString, context);
    QFETCH(QString, source);
    QFETCH(QString, expected);
    QVERIFY(!installTranslators(code).isEmpty());
    const QString got = QCoreApplication::translate(qPrintable(context), qPrintable(source));
    QCOMPARE(got, expected);
    if (source.contains(QLatin1String("%1")))
      QCOMPARE(got.arg(QStringLiteral("x")), QString(expected).replace("%1", "x"));
  }

  void numerusFormsTranslate() {
    QVERIFY(!installTranslators(QStringLiteral("de")).isEmpty());
    QCOMPARE(QCoreApplication::translate("airmotor::ValidationDock", "Validating %n model(s)...",
                                         nullptr, 1),
             QStringLiteral("Validiere 1 Modell..."));
    QCOMPARE(QCoreApplication::translate("airmotor::ValidationDock", "Validating %n model(s)...",
                                         nullptr, 3),
             QStringLiteral("Validiere 3 Modelle..."));
    removeTranslators();
    QVERIFY(!installTranslators(QStringLiteral("zh_CN")).isEmpty());
    QCOMPARE(QCoreApplication::translate("airmotor::ValidationDock", "Validating %n model(s)...",
                                         nullptr, 3),
             QStringLiteral("正在验证 3 个模型..."));
  }

  // Every entry is finished, keeps its source's placeholders, and is in the embedded .qm.
  void everyEntryCompleteWithItsPlaceholders_data() { languages_data(); }
  void everyEntryCompleteWithItsPlaceholders() {
    QFETCH(QString, code);
    const QList<Entry> entries =
        readTs(kTranslations + QStringLiteral("/airmotor_%1.ts").arg(code));
    QVERIFY(entries.size() > 500);
    QTranslator qm;
    QVERIFY(qm.load(QStringLiteral(":/i18n/airmotor_%1.qm").arg(code)));
    for (const Entry& e : entries) {
      const QByteArray where = (e.context + QStringLiteral(": ") + e.source).toUtf8();
      QVERIFY2(e.finished, where.constData());
      QVERIFY2(!e.forms.isEmpty(), where.constData());
      for (const QString& form : e.forms) {
        QVERIFY2(!form.isEmpty(), where.constData());
        QVERIFY2(placeholders(form) == placeholders(e.source),
                 (where + " -> " + form.toUtf8()).constData());
      }
      const QString compiled =
          qm.translate(e.context.toUtf8().constData(), e.source.toUtf8().constData(), nullptr,
                       e.numerus ? 2 : -1);
      QVERIFY2(!compiled.isEmpty(), ("not in the .qm: " + where).constData());
    }
  }

  // The Done-when of issue 9: the window built with the translator installed is in German.
  void mainWindowInGerman() {
    QVERIFY(!installTranslators(QStringLiteral("de")).isEmpty());
    MainWindow window;
    const QList<QAction*> menus = window.menuBar()->actions();
    QVERIFY(menus.size() >= 5);
    QCOMPARE(menus.first()->text(), QStringLiteral("&Datei"));
    QCOMPARE(menus.last()->text(), QStringLiteral("&Hilfe"));
    QCOMPARE(window.dock(QStringLiteral("AcquisitionDock"))->windowTitle(),
             QStringLiteral("Messung"));
    QCOMPARE(window.dock(QStringLiteral("ControlDock"))->windowTitle(), QStringLiteral("Regelung"));
  }

  void mainWindowInChinese() {
    QVERIFY(!installTranslators(QStringLiteral("zh_CN")).isEmpty());
    MainWindow window;
    QCOMPARE(window.menuBar()->actions().first()->text(), QStringLiteral("文件(&F)"));
    QCOMPARE(window.dock(QStringLiteral("ValidationDock"))->windowTitle(), QStringLiteral("验证"));
  }

  // Translations run longer than English: the window must still fit the 1600 x 1000 screen the
  // screenshots use (docs/user-guide.md), with every dock's controls at their minimum size.
  void windowFitsTheScreen_data() {
    languages_data();
    QTest::newRow("English") << QStringLiteral("en");
  }
  void windowFitsTheScreen() {
    QFETCH(QString, code);
    installTranslators(code);
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (const char* name :
         {"AcquisitionDock", "TrainingDock", "ValidationDock", "AnfisDock", "ControlDock"}) {
      const QDockWidget* d = window.dock(QString::fromLatin1(name));
      qInfo("%s: %s minimum width %d", qPrintable(code), name, d->minimumSizeHint().width());
    }
    const QSize minimum = window.minimumSizeHint();
    qInfo("%s: window minimum %d x %d", qPrintable(code), minimum.width(), minimum.height());
    QVERIFY2(minimum.width() <= 1600, qPrintable(QString::number(minimum.width())));
    QVERIFY2(minimum.height() <= 1000, qPrintable(QString::number(minimum.height())));
  }

  // Qt's own strings (standard buttons) follow when Debian's qt6-translations-l10n is there.
  void qtBaseTranslationWhenInstalled() {
    const QString dir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
    if (!QFile::exists(dir + QStringLiteral("/qtbase_de.qm")))
      AIRMOTOR_SKIP("qt6-translations-l10n is not installed");
    QVERIFY(!installTranslators(QStringLiteral("de")).isEmpty());
    QCOMPARE(QCoreApplication::instance()->findChildren<QTranslator*>().size(), 2);
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Abbrechen"));
  }
};

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"

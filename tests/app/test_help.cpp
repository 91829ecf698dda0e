// Issue 9 (polish): the user guide ships inside the executable, the Run menu gives the docks' main
// actions keyboard shortcuts, and Tools > Settings stores the language for the next start.
#include <QComboBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTextBrowser>
#include <QtTest>

#include "dialogs/user_guide_dialog.h"
#include "workbench/language.h"
#include "workbench/main_window.h"
#include "workbench/settings_dialog.h"

using namespace airmotor;

namespace {

QAction* findAction(const QWidget* menuOrBar, const QString& text) {
  for (QAction* a : menuOrBar->actions()) {
    if (a->text() == text) return a;
    if (a->menu())
      if (QAction* found = findAction(a->menu(), text)) return found;
  }
  return nullptr;
}

}  // namespace

class TestHelp : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_help");
    QSettings().clear();
  }

  void userGuideIsAResource() {
    QVERIFY(QFile::exists(QStringLiteral(":/docs/user-guide.md")));
    QVERIFY(QFile::exists(QStringLiteral(":/docs/control.md")));
    UserGuideDialog dialog;
    const QString text = dialog.browser()->toPlainText();
    QVERIFY2(text.startsWith(QStringLiteral("User guide")), qPrintable(text.left(80)));
    QVERIFY(text.contains(QStringLiteral("Keyboard shortcuts")));
    dialog.showDocument(QUrl(QStringLiteral("qrc:/docs/control.md")));
    QVERIFY(!dialog.browser()->toPlainText().isEmpty());
    QVERIFY(dialog.browser()->toPlainText() != text);
  }

  void mainActionsHaveShortcuts_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QKeySequence>("keys");
    QTest::newRow("user guide") << "&User guide" << QKeySequence(QKeySequence::HelpContents);
    QTest::newRow("acquire") << "Start &acquisition" << QKeySequence(QStringLiteral("Ctrl+R"));
    QTest::newRow("stop acquiring")
        << "Stop a&cquisition" << QKeySequence(QStringLiteral("Ctrl+Shift+R"));
    QTest::newRow("train") << "&Train model" << QKeySequence(QStringLiteral("Ctrl+T"));
    QTest::newRow("validate") << "&Validate models" << QKeySequence(QStringLiteral("Ctrl+Shift+V"));
    QTest::newRow("control run") << "Start &control run" << QKeySequence(QStringLiteral("F5"));
    QTest::newRow("stop control run")
        << "St&op control run" << QKeySequence(QStringLiteral("Shift+F5"));
    QTest::newRow("open data") << "Open &data (CSV, MAT)..."
                               << QKeySequence(QStringLiteral("Ctrl+Shift+O"));
  }
  void mainActionsHaveShortcuts() {
    QFETCH(QString, text);
    QFETCH(QKeySequence, keys);
    MainWindow window;
    QAction* action = findAction(window.menuBar(), text);
    QVERIFY2(action, qPrintable(text));
    QCOMPARE(action->shortcut(), keys);
  }

  void settingsStoreTheLanguage() {
    SettingsDialog dialog;
    QCOMPARE(dialog.language(), QString());  // System by default
    auto* combo = dialog.findChild<QComboBox*>();
    QVERIFY(combo);
    QCOMPARE(combo->count(), 4);
    combo->setCurrentIndex(combo->findData(QStringLiteral("zh_CN")));
    QCOMPARE(combo->currentText(), QStringLiteral("简体中文"));
    dialog.accept();
    QCOMPARE(kLanguagePreference.get(), QStringLiteral("zh_CN"));
    SettingsDialog again;
    QCOMPARE(again.language(), QStringLiteral("zh_CN"));
  }
};

QTEST_MAIN(TestHelp)
#include "test_help.moc"

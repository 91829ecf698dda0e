// The rig profile editor (issue 8: rig profiles "editable in the GUI"): every built-in profile
// goes through the dialog unchanged, edits made in the widgets come out in the profile and its
// JSON, an invalid edit shows the validation's sentence and disables OK, Save as... / Load...
// round-trip through a file, and the Hardware panel uses the edited profile.
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "dialogs/rig_profile_dialog.h"
#include "dialogs/rig_scaling_editor.h"
#include "docks/hardware_panel.h"
#include "io/rig_profile.h"

using namespace airmotor;

namespace {

RigProfile builtin(const std::string& name) {
  Result<RigProfile> p = builtinRigProfile(name);
  if (!p) qFatal("%s", p.message().c_str());
  return *p;
}

}  // namespace

class TestRigProfileDialog : public QObject {
  Q_OBJECT

 private:
  template <class W>
  W* field(RigProfileDialog& d, const char* name) {
    W* w = d.findChild<W*>(QLatin1String(name));
    if (w == nullptr) qFatal("no field %s", name);
    return w;
  }
  // Types into a line edit as a user does: select all, then the keys.
  void type(QLineEdit* e, const QString& text) {
    e->selectAll();
    QTest::keyClicks(e, text);
    QCOMPARE(e->text(), text);
  }
  QPushButton* ok(RigProfileDialog& d) {
    return d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
  }
  QString message(RigProfileDialog& d) { return field<QLabel>(d, "message")->toolTip(); }

 private slots:
  void builtinsComeBackUnchanged_data() {
    QTest::addColumn<QString>("name");
    for (const std::string& n : builtinRigProfileNames())
      QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void builtinsComeBackUnchanged() {
    QFETCH(QString, name);
    const RigProfile p = builtin(name.toStdString());
    RigProfileDialog d;
    d.setProfile(p);
    QCOMPARE(QString::fromUtf8(rigProfileToJson(d.profile())),
             QString::fromUtf8(rigProfileToJson(p)));
    QVERIFY(d.message().isEmpty());
    QVERIFY(ok(d)->isEnabled());
    QVERIFY(d.source().isEmpty());  // a built-in is a template, not a file to write over
  }

  void editsThroughTheWidgets() {
    RigProfileDialog d;
    d.setProfile(builtin("arduino-uno"));
    // The preview of the speed's scaling, in volts and rev/min.
    const QString preview = field<QLabel>(d, "scaling.output.preview")->text();
    QVERIFY2(preview.startsWith("raw 0..1023 -> 0..5 V -> 0..750 rev/min"), qPrintable(preview));
    type(field<QLineEdit>(d, "name"), "lab-3");
    type(field<QLineEdit>(d, "ts"), "0.04");
    type(field<QLineEdit>(d, "scaling.output.volts1"), "4.5");
    type(field<QLineEdit>(d, "input.safe"), "-10");
    field<QSpinBox>(d, "firmata.pcv_pin")->setValue(10);
    field<QSpinBox>(d, "firmata.valve_pins3")->setValue(7);
    field<QSpinBox>(d, "firmata.pwm_max")->setValue(1023);
    field<QCheckBox>(d, "bridge.stop1")->setChecked(true);
    QVERIFY2(d.message().isEmpty(), qPrintable(d.message()));
    QVERIFY(ok(d)->isEnabled());
    QVERIFY(field<QLabel>(d, "scaling.output.preview")
                ->text()
                .startsWith("raw 0..1023 -> 0..4.5 V -> 0..750 rev/min"));
    QVERIFY(field<QLabel>(d, "bridgePreview")->text().contains("u = 0 and the safe value"));

    RigProfile expected = builtin("arduino-uno");
    expected.name = "lab-3";
    expected.ts = 0.04;
    expected.outputScaling.volts[1] = 4.5;
    expected.safeInput = -10;
    expected.firmata.pcvPin = 10;
    expected.firmata.valvePins[3] = 7;
    expected.firmata.pwmMax = 1023;
    expected.bridge.stop = {0, 1, 0, 0};
    const QByteArray json = rigProfileToJson(d.profile());
    QCOMPARE(QString::fromUtf8(json), QString::fromUtf8(rigProfileToJson(expected)));
    // The JSON reads back as a valid profile with those values.
    Result<RigProfile> back = rigProfileFromJson(json, "edited");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->firmata.pcvPin, 10);
    QCOMPARE(back->ts, 0.04);

    // Modbus: the kind switches the device page; registers through their widgets.
    RigProfileDialog m;
    m.setProfile(builtin("modbus-io"));
    field<QSpinBox>(m, "modbus.unit")->setValue(7);
    field<QComboBox>(m, "modbus.speed.table")->setCurrentIndex(1);  // holding
    field<QSpinBox>(m, "modbus.speed.address")->setValue(100);
    field<QCheckBox>(m, "modbus.command.signed")->setChecked(true);
    field<QSpinBox>(m, "modbus.timeout_ms")->setValue(350);
    const RigProfile mp = m.profile();
    QVERIFY2(m.message().isEmpty(), qPrintable(m.message()));
    QCOMPARE(mp.modbus.unit, 7);
    QCOMPARE(mp.modbus.speed.table, ModbusRegister::Table::Holding);
    QCOMPARE(mp.modbus.speed.address, 100);
    QVERIFY(mp.modbus.command.isSigned);
    QCOMPARE(mp.modbus.timeoutMs, 350);
    QVERIFY(rigProfileToJson(mp).contains("\"timeout_ms\": 350"));
  }

  // Each invalid edit shows the validation's own sentence, naming the field, and disables OK;
  // OK is refused; undoing the edit enables it again.
  void invalidEditsAreNamedAndRefused_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("safe outside the limits") << "input.safe"
                                             << "3000"
                                             << "input.safe must lie within input.min .. input.max";
    QTest::newRow("not a number") << "ts"
                                  << "0.05.5"
                                  << "ts must be 0.001 to 60 (seconds)";
    QTest::newRow("scaling points equal") << "scaling.input.raw1"
                                          << "0"
                                          << "scaling.input.raw: the two points must differ";
    QTest::newRow("empty name") << "name"
                                << ""
                                << "name must not be empty";
  }
  void invalidEditsAreNamedAndRefused() {
    QFETCH(QString, field);
    QFETCH(QString, text);
    QFETCH(QString, expected);
    RigProfileDialog d;
    d.setProfile(builtin("arduino-uno"));
    auto* e = d.findChild<QLineEdit*>(field);
    QVERIFY(e != nullptr);
    const QString before = e->text();
    e->selectAll();
    if (text.isEmpty())
      QTest::keyClick(e, Qt::Key_Delete);
    else
      QTest::keyClicks(e, text);
    QCOMPARE(message(d), expected);
    QCOMPARE(d.message(), expected);
    QVERIFY(!ok(d)->isEnabled());
    d.accept();
    QCOMPARE(d.result(), int(QDialog::Rejected));
    QVERIFY(!d.saveAs(QDir::temp().filePath("never-written.json")).ok());
    e->setText(before);
    QVERIFY(d.message().isEmpty());
    QVERIFY(ok(d)->isEnabled());
  }

  // The valves cannot take a value other than 0 or 1 (check boxes), and a pattern that would
  // drive the motor wrong is refused: forward = reverse, or stop energising a direction.
  void valvePatternsThatDriveWrongAreRefused() {
    RigProfileDialog d;
    d.setProfile(builtin("virtual-firmata"));
    field<QCheckBox>(d, "bridge.stop0")->setChecked(true);
    field<QCheckBox>(d, "bridge.stop3")->setChecked(true);  // stop = forward (V1 + V4)
    QCOMPARE(d.message(),
             QString("bridge.stop must differ from bridge.forward and bridge.reverse"));
    QVERIFY(!ok(d)->isEnabled());
    field<QCheckBox>(d, "bridge.stop0")->setChecked(false);
    field<QCheckBox>(d, "bridge.stop3")->setChecked(false);
    for (int v = 0; v < 4; ++v)  // reverse = forward
      field<QCheckBox>(d, qPrintable(QStringLiteral("bridge.reverse%1").arg(v)))
          ->setChecked(v == 0 || v == 3);
    QCOMPARE(d.message(), QString("bridge.forward and bridge.reverse must differ"));
    // A valve pin typed twice, or the PCV's.
    d.setProfile(builtin("arduino-uno"));
    field<QSpinBox>(d, "firmata.valve_pins1")->setValue(2);
    QCOMPARE(d.message(), QString("firmata.valve_pins must be 4 distinct pins 0..127"));
    field<QSpinBox>(d, "firmata.valve_pins1")->setValue(9);
    QCOMPARE(d.message(), QString("firmata.pcv_pin must not be one of firmata.valve_pins"));
  }

  void saveAndLoadRoundTrip() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("my-rig.json");
    RigProfileDialog d;
    d.setProfile(builtin("modbus-io"));
    type(d.findChild<QLineEdit*>("name"), "my-rig");
    type(d.findChild<QLineEdit*>("scaling.output.units1"), "1500.25");
    // A built-in is never written over.
    QVERIFY(!d.saveAs(":/rigs/modbus-io.json").ok());
    Status st = d.saveAs(path);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    QCOMPARE(d.source(), path);
    Result<RigProfile> onDisk = readRigProfile(path);
    QVERIFY2(onDisk.ok(), onDisk.ok() ? "" : onDisk.message().c_str());
    QCOMPARE(onDisk->outputScaling.units[1], 1500.25);
    QCOMPARE(rigProfileToJson(*onDisk), rigProfileToJson(d.profile()));

    RigProfileDialog e;
    st = e.load(path);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    QCOMPARE(e.source(), path);
    QCOMPARE(rigProfileToJson(e.profile()), rigProfileToJson(*onDisk));
    // A broken file: the error names it, the fields stay.
    QFile broken(dir.filePath("broken.json"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write(QByteArray(rigProfileToJson(*onDisk)).replace("\"retries\"", "\"retrys\""));
    broken.close();
    st = e.load(broken.fileName());
    QVERIFY(!st.ok());
    QVERIFY2(QString::fromStdString(st.message()).contains("'modbus.retrys' is not a field"),
             st.message().c_str());
    QCOMPARE(rigProfileToJson(e.profile()), rigProfileToJson(*onDisk));
  }

  // The panel uses an edited profile for the next connection and run, until another file is
  // chosen.
  void thePanelUsesTheEditedProfile() {
    HardwarePanel panel;
    panel.setUri("modbus-tcp://127.0.0.1:1502");
    RigProfile p = builtin("virtual-modbus");
    p.name = "edited";
    p.input.max = 1000;
    panel.setEditedProfile(p, {});
    Result<RigProfile> used = panel.profile();
    QVERIFY(used.ok());
    QCOMPARE(rigProfileToJson(*used), rigProfileToJson(p));
    Result<std::unique_ptr<Plant>> plant = panel.makePlant();
    QVERIFY2(plant.ok(), plant.ok() ? "" : plant.message().c_str());
    QCOMPARE((*plant)->input().max, 1000.0);
    panel.setProfileFile("/nonexistent/other.json");
    QVERIFY(!panel.profile().ok());
  }
};

QTEST_MAIN(TestRigProfileDialog)
#include "test_rig_profile_dialog.moc"

<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ProjectReport</name>
    <message>
        <location filename="../app/workbench/project_report.cpp" line="+70"/>
        <source>%1 (continued)</source>
        <translation>%1 (Fortsetzung)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Data sets</source>
        <translation>Datensätze</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no data sets.</source>
        <translation>Das Projekt enthält keine Datensätze.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Table 1: the data sets.</source>
        <translation>Tabelle 1: die Datensätze.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data set</source>
        <translation>Datensatz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ts (s)</source>
        <translation>Ts (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length (s)</source>
        <translation>Länge (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inputs</source>
        <translation>Eingänge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Outputs</source>
        <translation>Ausgänge</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Data set %1: its inputs (below) and outputs (above).</source>
        <translation>Datensatz %1: seine Eingänge (unten) und Ausgänge (oben).</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Models</source>
        <translation>Modelle</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no trained models.</source>
        <translation>Das Projekt enthält keine trainierten Modelle.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Table 2: the models and their training (test MSE: one step ahead, on the test part, in the output&apos;s unit squared).</source>
        <translation>Tabelle 2: die Modelle und ihr Training (Test-MSE: Einschrittprädiktion auf dem Testteil, im Quadrat der Ausgangseinheit).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ny</source>
        <translation>ny</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu</source>
        <translation>nu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nk</source>
        <translation>nk</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs</source>
        <translation>Epochen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test MSE</source>
        <translation>Test-MSE</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>output %1</source>
        <translation>Ausgang %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Training of %1: mean square error per epoch (normalised units) above, the step size (mu or the learning rate) and the gradient norm below.</source>
        <translation>Training von %1: mittlerer quadratischer Fehler je Epoche (normierte Einheiten) oben, die Schrittweite (mu oder die Lernrate) und die Gradientennorm unten.</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>input %1</source>
        <translation>Eingang %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Membership functions of %1, one plot per regressor over the range it was trained on.</source>
        <translation>Zugehörigkeitsfunktionen von %1, ein Diagramm je Regressor über den Bereich, auf dem trainiert wurde.</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Validation</source>
        <translation>Validierung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No model was validated in this session (Validation dock &gt; Validate).</source>
        <translation>In dieser Sitzung wurde kein Modell validiert (Validierung-Dock &gt; Validieren).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>One step ahead (OSA: measured outputs in the regressors) and free run (MPO: the model&apos;s own outputs fed back) on the estimation and test parts of %1. Errors are e = y - prediction on the output&apos;s own scale.</source>
        <translation>Einschrittprädiktion (OSA: gemessene Ausgänge in den Regressoren) und freie Simulation (MPO: die eigenen Ausgänge des Modells zurückgeführt) auf dem Schätz- und Testteil von %1. Die Fehler sind e = y - Prädiktion im Maßstab des Ausgangs.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Table 3: validation metrics</source>
        <translation>Tabelle 3: Validierungsmaße</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Table 4: step metrics of each run</source>
        <translation>Tabelle 4: Sprungkennwerte jedes Laufs</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>One-step-ahead predictions against the measured output.</source>
        <translation>Einschrittprädiktionen gegenüber dem gemessenen Ausgang.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Free-run (MPO) predictions against the measured output.</source>
        <translation>Prädiktionen der freien Simulation (MPO) gegenüber dem gemessenen Ausgang.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The five correlation tests of %1&apos;s OSA residuals on the test part, with the 95 % band (ee, ue, u2e, u2e2, eeu: %2).</source>
        <translation>Die fünf Korrelationstests der Einschritt-Residuen von %1 auf dem Testteil, mit dem 95-%-Band (ee, ue, u2e, u2e2, eeu: %2).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>PI control</source>
        <translation>PI-Regelung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no control runs.</source>
        <translation>Das Projekt enthält keine Regelungsläufe.</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n closed-loop run(s) of the PI controller with its limit stage; the speed and the setpoint above, the control signal with its limits below.</source>
        <translation>
            <numerusform>%n Lauf des geschlossenen Regelkreises mit PI-Regler und Begrenzungsstufe; Drehzahl und Sollwert oben, die Stellgröße mit ihren Grenzen unten.</numerusform>
            <numerusform>%n Läufe des geschlossenen Regelkreises mit PI-Regler und Begrenzungsstufe; Drehzahl und Sollwert oben, die Stellgröße mit ihren Grenzen unten.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The step responses (above) and control signals (below) of every run.</source>
        <translation>Die Sprungantworten (oben) und Stellgrößen (unten) aller Läufe.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 on %2: %3 %</source>
        <translation>%1 auf %2: %3 %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Share of each run on a model spent outside the model&apos;s training data (its input or output outside the range it was trained on, or in a part of it that held under 1 % of the training samples), where the model&apos;s response is no evidence of the plant&apos;s: %1.</source>
        <translation>Anteil jedes Laufs auf einem Modell außerhalb der Trainingsdaten des Modells (sein Eingang oder Ausgang außerhalb des Bereichs, auf dem es trainiert wurde, oder in einem Teil davon mit weniger als 1 % der Trainingsdaten), wo die Antwort des Modells nichts über die Strecke aussagt: %1.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Air Motor Workbench report</source>
        <translation>Bericht der Air Motor Workbench</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 data set(s), %2 model(s), %3 control run(s)</source>
        <translation>%1 Datensatz/-sätze, %2 Modell(e), %3 Regelungslauf/-läufe</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="+38"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../widgets/plot/plot_export.cpp" line="+216"/>
        <source>Export size</source>
        <translation>Exportgröße</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Width of the plot in logical pixels (1/96 inch)</source>
        <translation>Breite des Diagramms in logischen Pixeln (1/96 Zoll)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height of the plot in logical pixels (1/96 inch)</source>
        <translation>Höhe des Diagramms in logischen Pixeln (1/96 Zoll)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height:</source>
        <translation>Höhe:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution of the image: the PNG has width x dpi / 96 pixels across</source>
        <translation>Auflösung des Bildes: das PNG ist Breite x dpi / 96 Pixel breit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution:</source>
        <translation>Auflösung:</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 files (*.%2)</source>
        <translation>%1-Dateien (*.%2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Copy figure</source>
        <translation>Abbildung kopieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Copy the figure as an image and as SVG, at the size and resolution of the last export</source>
        <translation>Die Abbildung als Bild und als SVG kopieren, in Größe und Auflösung des letzten Exports</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export figure...</source>
        <translation>Abbildung exportieren...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export as %1...</source>
        <translation>Als %1 exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/plot/table_export.cpp" line="+59"/>
        <source>Save table</source>
        <translation>Tabelle speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../app/workbench/project_session.cpp" line="+206"/>
        <source>Not every data set of the estimation group could be used again: %1</source>
        <translation>Nicht jeder Datensatz der Schätzgruppe konnte wieder verwendet werden: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The test data set %1 could not be used again.</source>
        <translation>Der Testdatensatz %1 konnte nicht wieder verwendet werden.</translation>
    </message>
</context>
<context>
    <name>ReportDocument</name>
    <message>
        <location filename="../widgets/report/report_document.cpp" line="+83"/>
        <source>Figure %1</source>
        <extracomment>a figure&apos;s caption in a report, e.g. &quot;Figure 3: the step responses&quot;</extracomment>
        <translation>Abbildung %1</translation>
    </message>
</context>
<context>
    <name>airmotor::AcquisitionDock</name>
    <message>
        <location filename="../app/docks/acquisition_dock.cpp" line="+34"/>
        <source>Design...</source>
        <translation>Entwerfen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parameters...</source>
        <translation>Parameter...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Real time (paced like the rig)</source>
        <translation>Echtzeit (getaktet wie der Prüfstand)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Hardware…</source>
        <translation>Hardware…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plant to excite: the simulated air motor at a preset, or Hardware… for a rig behind a Modbus or Firmata backend</source>
        <translation>Die anzuregende Strecke: der simulierte Druckluftmotor mit einer Voreinstellung oder Hardware… für einen Prüfstand hinter einem Modbus- oder Firmata-Backend</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+3"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Seeds the simulator&apos;s noise and supply fluctuation</source>
        <translation>Initialisiert das Rauschen und die Versorgungsschwankungen des Simulators</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time of the record, in seconds</source>
        <translation>Abtastzeit der Aufzeichnung in Sekunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the record, in seconds</source>
        <translation>Länge der Aufzeichnung in Sekunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pace the simulation in real time, one sample per sample time, as a rig would run</source>
        <translation>Die Simulation in Echtzeit takten, ein Abtastwert pro Abtastzeit, wie ein Prüfstand laufen würde</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the excitation designer to choose the input signal u</source>
        <translation>Den Anregungsdesigner öffnen, um das Eingangssignal u zu wählen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start the acquisition and record u and y (Ctrl+R)</source>
        <translation>Die Messung starten und u und y aufzeichnen (Ctrl+R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the acquisition; the samples so far are kept (Ctrl+Shift+R)</source>
        <translation>Die Messung stoppen; die bisherigen Abtastwerte bleiben erhalten (Ctrl+Shift+R)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Edit every parameter of the simulated rig and save it as a preset</source>
        <translation>Alle Parameter des simulierten Prüfstands bearbeiten und als Voreinstellung speichern</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plant</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Excitation</source>
        <translation>Anregung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time</source>
        <translation>Abtastzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Excitation for the acquisition</source>
        <translation>Anregung für die Messung</translation>
    </message>
    <message>
        <location line="+192"/>
        <source>%1 from %2 to %3</source>
        <translation>%1 von %2 bis %3</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Excitation: %1</source>
        <translation>Anregung: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connect to the rig first (%1).</source>
        <translation>Zuerst mit dem Prüfstand verbinden (%1).</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>acquisition %1</source>
        <translation>Messung %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Recording to %1</source>
        <translation>Aufzeichnung nach %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recording to %1 in %2</source>
        <translation>Aufzeichnung nach %1 in %2</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Recorded %1 samples to %2</source>
        <translation>%1 Abtastwerte nach %2 aufgezeichnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (%1 samples overran their deadline)</source>
        <translation> (%1 Abtastwerte haben ihre Frist überschritten)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stopped after %1 samples; they are in %2</source>
        <translation>Nach %1 Abtastwerten gestoppt; sie liegen in %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Failed: %1. The %2 samples before it are in %3</source>
        <translation>Fehlgeschlagen: %1. Die %2 Abtastwerte davor liegen in %3</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisDock</name>
    <message>
        <location filename="../app/docks/anfis_dock.cpp" line="+50"/>
        <source>Load model...</source>
        <translation>Modell laden...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+406"/>
        <source>Refit consequents</source>
        <translation>Neu anpassen</translation>
    </message>
    <message>
        <location line="-405"/>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as .fis...</source>
        <translation>Als .fis speichern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+322"/>
        <source>Train an ANFIS model (Training dock) or load one.</source>
        <translation>Ein ANFIS-Modell trainieren (Training-Dock) oder eines laden.</translation>
    </message>
    <message>
        <location line="-316"/>
        <source>Continue hybrid training</source>
        <translation>Weitertrainieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> epochs</source>
        <translation> Epochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>More epochs of Jang&apos;s hybrid learning from the model as edited; the test part is the checking data</source>
        <translation>Weitere Epochen von Jangs hybridem Lernen ab dem bearbeiteten Modell; der Testteil dient als Prüfdaten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the training; the best parameters so far are kept</source>
        <translation>Das Training stoppen; die bisher besten Parameter bleiben erhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The ANFIS model to edit (a copy: the trained one stays as it was)</source>
        <translation>Das zu bearbeitende ANFIS-Modell (eine Kopie: das trainierte bleibt unverändert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open an ANFIS model saved as .fis or JSON</source>
        <translation>Ein als .fis oder JSON gespeichertes ANFIS-Modell öffnen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Least-squares consequents for the membership functions as they are now, on the estimation part</source>
        <translation>Konklusionen nach der Methode der kleinsten Quadrate für die aktuellen Zugehörigkeitsfunktionen, auf dem Schätzteil</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the edited model as a MATLAB/Octave .fis file</source>
        <translation>Das bearbeitete Modell als MATLAB/Octave-.fis-Datei speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo the last edit of the membership functions or consequents</source>
        <translation>Die letzte Änderung der Zugehörigkeitsfunktionen oder Konklusionen rückgängig machen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo the edit just undone</source>
        <translation>Die eben rückgängig gemachte Änderung wiederholen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs of hybrid training (least squares and gradient) to run</source>
        <translation>Zu laufende Epochen des hybriden Trainings (kleinste Quadrate und Gradient)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Membership functions</source>
        <translation>Zugehörigkeitsfunktionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Surface</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Training...</source>
        <translation>Training...</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Training: epoch %1...</source>
        <translation>Training: Epoche %1...</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>Hybrid training, %n epoch(s)</source>
        <translation>
            <numerusform>Hybrides Training, %n Epoche</numerusform>
            <numerusform>Hybrides Training, %n Epochen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Training: %1 (best checking epoch %2).</source>
        <translation>Training: %1 (beste Prüfepoche %2).</translation>
    </message>
    <message>
        <location line="+139"/>
        <source>input %1</source>
        <translation>Eingang %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 rules. Open or record a data set to see the fit.</source>
        <translation>%1 Regeln. Einen Datensatz öffnen oder aufzeichnen, um die Anpassung zu sehen.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>diverges</source>
        <translation>divergiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 rules. Fit on the test part: one step ahead %2, free run %3.</source>
        <translation>%1 Regeln. Anpassung auf dem Testteil: Einschrittprädiktion %2, freie Simulation %3.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Drag MF %1 of input %2</source>
        <translation>ZF %1 von Eingang %2 ziehen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Not a valid value: %1</source>
        <translation>Kein gültiger Wert: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>type a number</source>
        <translation>eine Zahl eingeben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Edit MF %1 of input %2</source>
        <translation>ZF %1 von Eingang %2 bearbeiten</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Save ANFIS</source>
        <translation>ANFIS speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fuzzy inference system (*.fis)</source>
        <translation>Fuzzy-Inferenzsystem (*.fis)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load ANFIS</source>
        <translation>ANFIS laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ANFIS models (*.fis *.json)</source>
        <translation>ANFIS-Modelle (*.fis *.json)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 is not an ANFIS model.</source>
        <translation>%1 ist kein ANFIS-Modell.</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisSurface</name>
    <message>
        <location filename="../widgets/anfis/anfis_surface.cpp" line="+23"/>
        <source>The input along the horizontal axis</source>
        <translation>Der Eingang entlang der waagerechten Achse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The input along the vertical axis</source>
        <translation>Der Eingang entlang der senkrechten Achse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Across</source>
        <translation>Waagerecht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Up</source>
        <translation>Senkrecht</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The model&apos;s output over two inputs, the others at the middle of their ranges</source>
        <translation>Die Ausgabe des Modells über zwei Eingängen, die übrigen in der Mitte ihrer Bereiche</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>input %1</source>
        <translation>Eingang %1</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>one input: its membership functions tell it all</source>
        <translation>ein Eingang: seine Zugehörigkeitsfunktionen sagen alles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>choose two different inputs</source>
        <translation>zwei verschiedene Eingänge wählen</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Other inputs held at the middle of their ranges: %1</source>
        <translation>Übrige Eingänge in der Mitte ihrer Bereiche gehalten: %1</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisTables</name>
    <message>
        <location filename="../widgets/anfis/anfis_tables.cpp" line="+20"/>
        <source>a (half width)</source>
        <translation>a (halbe Breite)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>b (slope)</source>
        <translation>b (Steigung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source>c (centre)</source>
        <translation>c (Mitte)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sigma (width)</source>
        <translation>sigma (Breite)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+4"/>
        <source>a (left foot)</source>
        <translation>a (linker Fuß)</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>b (peak)</source>
        <translation>b (Spitze)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c (right foot)</source>
        <translation>c (rechter Fuß)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>b (left shoulder)</source>
        <translation>b (linke Schulter)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c (right shoulder)</source>
        <translation>c (rechte Schulter)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>d (right foot)</source>
        <translation>d (rechter Fuß)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Input</source>
        <translation>Eingang</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MF</source>
        <translation>ZF</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p1</source>
        <translation>p1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p2</source>
        <translation>p2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p3</source>
        <translation>p3</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p4</source>
        <translation>p4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gbellmf: a (width), b (slope), c (centre); gaussmf: sigma, c; trimf: a, b, c; trapmf: a, b, c, d. Type to edit.</source>
        <translation>gbellmf: a (Breite), b (Steilheit), c (Mitte); gaussmf: sigma, c; trimf: a, b, c; trapmf: a, b, c, d. Zum Bearbeiten tippen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>If input 1 is MF i1 and ... then y = p . [x, 1]</source>
        <translation>Wenn Eingang 1 ZF i1 ist und ... dann y = p . [x, 1]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save table as CSV...</source>
        <translation>Tabelle als CSV speichern...</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The rules as sentences: each rule&apos;s premise and its linear consequent</source>
        <translation>Die Regeln als Sätze: Prämisse und lineare Konklusion jeder Regel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Membership functions</source>
        <translation>Zugehörigkeitsfunktionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rules</source>
        <translation>Regeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rules as text</source>
        <translation>Regeln als Text</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 MF</source>
        <translation>%1 ZF</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>× %1</source>
        <translation>× %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>r (constant)</source>
        <translation>r (Konstante)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Rule %1: %2</source>
        <translation>Regel %1: %2</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlDock</name>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="+55"/>
        <source>Load model...</source>
        <translation>Modell laden...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Paced (real time)</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Clear runs</source>
        <translation>Läufe löschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare with</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Add a model saved as JSON or .fis as a plant</source>
        <translation>Ein als JSON oder .fis gespeichertes Modell als Strecke hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Proportional gain, input units per output unit. The air motor&apos;s speed falls as its input count rises in the low region, so its gains are negative.</source>
        <translation>Proportionalverstärkung, Eingangseinheiten pro Ausgangseinheit. Die Drehzahl des Druckluftmotors sinkt im unteren Bereich mit steigendem Eingangswert, daher sind seine Verstärkungen negativ.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Integral gain, input units per output unit and second (same sign as Kp)</source>
        <translation>Integralverstärkung, Eingangseinheiten pro Ausgangseinheit und Sekunde (gleiches Vorzeichen wie Kp)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The speed to reach: a step from rest at t = 0</source>
        <translation>Die zu erreichende Drehzahl: ein Sprung aus dem Stillstand bei t = 0</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Actuator limit: L for |u| &lt;= L, a share of the travel from rest such as 33% (the study&apos;s), or a range LO:HI, in the plant&apos;s input units</source>
        <translation>Stellgrößenbegrenzung: L für |u| &lt;= L, ein Anteil des Stellwegs ab Ruhelage wie 33% (der Studie) oder ein Bereich LO:HI, in den Eingangseinheiten der Strecke</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The integral runs on while the actuator is limited</source>
        <translation>Der Integrator läuft weiter, solange das Stellglied begrenzt ist</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Conditional integration: held while it would push further into the limit</source>
        <translation>Bedingte Integration: angehalten, solange er weiter in die Begrenzung drücken würde</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back-calculation: the integral is pulled back by (u - v) / Tt</source>
        <translation>Rückrechnung (Back-Calculation): der Integrator wird um (u - v) / Tt zurückgeführt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the integral is kept from winding up while u is limited</source>
        <translation>Wie das Aufintegrieren verhindert wird, solange u begrenzt ist (Anti-Windup)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Ti / 2</source>
        <translation>Ti / 2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back-calculation tracking time constant; 0 takes Ti / 2</source>
        <translation>Nachführzeitkonstante der Rückrechnung; 0 nimmt Ti / 2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length of the run</source>
        <translation>Länge des Laufs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pace the loop to the plant&apos;s sample time, as on the rig; off runs as fast as the plant computes</source>
        <translation>Den Regelkreis im Takt der Abtastzeit der Strecke laufen lassen, wie am Prüfstand; aus: so schnell, wie die Strecke rechnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none: a step to the setpoint</source>
        <translation>keines: ein Sprung auf den Sollwert</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The setpoint over time instead of one step: steps:0=100,5=300 (held from each time, s), ramp:0=0,4=200 (linear between the points), staircase:190,450,610/8 (each level for 8 s; the duration becomes at least its length). Empty: a step to the setpoint</source>
        <translation>Der Sollwert über der Zeit statt eines einzelnen Sprungs: steps:0=100,5=300 (ab jedem Zeitpunkt gehalten, s), ramp:0=0,4=200 (linear zwischen den Punkten), staircase:190,450,610/8 (jede Stufe 8 s lang; die Dauer wird mindestens so lang wie die Treppe). Leer: ein Sprung auf den Sollwert</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Seeds the simulator&apos;s noise and supply fluctuation</source>
        <translation>Initialisiert das Rauschen und die Versorgungsschwankungen des Simulators</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run a step response from rest with these settings (F5)</source>
        <translation>Eine Sprungantwort aus dem Stillstand mit diesen Einstellungen fahren (F5)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop after the current sample; the plant is left safe (Shift+F5)</source>
        <translation>Nach dem aktuellen Abtastwert stoppen; die Strecke bleibt in sicherem Zustand (Shift+F5)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Remove every kept run from the plot and the table</source>
        <translation>Alle behaltenen Läufe aus Diagramm und Tabelle entfernen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Copy table</source>
        <translation>Tabelle kopieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tab-separated, for a spreadsheet or a report</source>
        <translation>Tabulatorgetrennt, für eine Tabellenkalkulation oder einen Bericht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Limit</source>
        <translation>Begrenzung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Profile</source>
        <translation>Sollwertprofil</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant and step</source>
        <translation>Strecke und Sprung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Anti-windup</source>
        <translation>Anti-Windup</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tt</source>
        <translation>Tt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Closed-loop validation: run the last run&apos;s controller (gains, anti-windup, setpoint and its limits in counts) on this plant too, overlay it, and give how closely the last run&apos;s response follows it (closed-loop fit %). Is the test bed to be trusted?</source>
        <translation>Validierung im geschlossenen Regelkreis: den Regler des letzten Laufs (Verstärkungen, Anti-Windup, Sollwert und seine Grenzen in Counts) auch an dieser Strecke laufen lassen, überlagern und angeben, wie genau die Antwort des letzten Laufs ihr folgt (Closed-Loop-Fit %). Ist der Prüfstand vertrauenswürdig?</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The plant to compare the last run with</source>
        <translation>Die Strecke, mit der der letzte Lauf verglichen wird</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PI controller</source>
        <translation>PI-Regler</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Save table as CSV...</source>
        <translation>Tabelle als CSV speichern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the step metrics of every run to a CSV file</source>
        <translation>Die Sprungkennwerte aller Läufe in eine CSV-Datei schreiben</translation>
    </message>
    <message numerus="yes">
        <location line="+35"/>
        <source>Copied the table (%n run(s)).</source>
        <translation>
            <numerusform>Tabelle kopiert (%n Lauf).</numerusform>
            <numerusform>Tabelle kopiert (%n Läufe).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+201"/>
        <source>The relay test runs the plant as fast as it computes: choose the simulator or an identified model of the rig, not the rig itself.</source>
        <translation>Der Relaisversuch lässt die Strecke so schnell laufen, wie sie rechnet: den Simulator oder ein identifiziertes Modell des Prüfstands wählen, nicht den Prüfstand selbst.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A schedule is tuned on a simulated plant or a model, not on the rig; choose the simulator or an identified model of it.</source>
        <translation>Ein Gain-Scheduling wird an einer simulierten Strecke oder einem Modell eingestellt, nicht am Prüfstand; den Simulator oder ein identifiziertes Modell davon wählen.</translation>
    </message>
    <message>
        <location filename="../app/docks/control_plant_catalogue.cpp" line="+107"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Its input is clipped to the range it was trained on, %1 .. %2, before it enters the model.</source>
        <translation>Sein Eingang wird auf den Bereich begrenzt, auf dem es trainiert wurde, %1 .. %2, bevor er in das Modell geht.</translation>
    </message>
    <message>
        <location line="-71"/>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Identified %1 model at Ts %2 s, with the actuator range and rest value of the plant its data came from.</source>
        <translation>Identifiziertes %1-Modell bei Ts %2 s, mit Stellbereich und Ruhewert der Strecke, von der seine Daten stammen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Identified %1 model at Ts %2 s; its data records no actuator, so its actuator range is the input range it was trained on.</source>
        <translation>Identifiziertes %1-Modell bei Ts %2 s; seine Daten verzeichnen kein Stellglied, daher ist sein Stellbereich der Eingangsbereich, auf dem es trainiert wurde.</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="-91"/>
        <source>Load model</source>
        <translation>Modell laden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Models (*.json *.fis)</source>
        <translation>Modelle (*.json *.fis)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sample time of the model</source>
        <translation>Abtastzeit des Modells</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 does not record the sample time the model was identified at.
Sample time (s):</source>
        <translation>%1 enthält nicht die Abtastzeit, bei der das Modell identifiziert wurde.
Abtastzeit (s):</translation>
    </message>
    <message>
        <location filename="../app/docks/control_plant_catalogue.cpp" line="+13"/>
        <source>Hardware…</source>
        <translation>Hardware…</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Ts %1 s; u in %2 .. %3 %4 (at rest %5); y in %6 .. %7 %8. %9</source>
        <translation>Ts %1 s; u in %2 .. %3 %4 (in Ruhe %5); y in %6 .. %7 %8. %9</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="+52"/>
        <source>The plant in the loop: the simulated air motor at a preset, or an identified model (trained in the Training dock or loaded from a file) run as a plant.
%1</source>
        <translation>Die Strecke im Regelkreis: der simulierte Druckluftmotor mit einer Voreinstellung oder ein identifiziertes Modell (im Training-Dock trainiert oder aus einer Datei geladen), das als Strecke läuft.
%1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+36"/>
        <location filename="../app/docks/control_dock_settings.cpp" line="+20"/>
        <source>Choose a plant first.</source>
        <translation>Zuerst eine Strecke wählen.</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_settings.cpp" line="+9"/>
        <source>%1 .. %2 %3</source>
        <translation>%1 .. %2 %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The range of the limit stage</source>
        <translation>Der Bereich der Begrenzungsstufe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>invalid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Setpoint profile %1</source>
        <translation>Sollwertprofil %1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_run_history.cpp" line="+127"/>
        <source>Run %1: Kp %2, Ki %3, %4</source>
        <translation>Lauf %1: Kp %2, Ki %3, %4</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="-3"/>
        <location line="+226"/>
        <source>A run is going; stop it first.</source>
        <translation>Ein Lauf ist im Gange; zuerst stoppen.</translation>
    </message>
    <message>
        <location line="-225"/>
        <source>A relay test is going; cancel it first.</source>
        <translation>Ein Relaisversuch läuft; zuerst abbrechen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connect to the rig first (%1).</source>
        <translation>Zuerst mit dem Prüfstand verbinden (%1).</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Warning: the schedule&apos;s operating points are in %1, the plant measures %2. </source>
        <translation>Warnung: die Arbeitspunkte des Gain-Schedulings sind in %1 angegeben, die Strecke misst in %2. </translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 (control run &apos;%2&apos;)</source>
        <translation>%1 (Regellauf &apos;%2&apos;)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1 on %2; recording to %3</source>
        <translation>%1 auf %2; Aufzeichnung nach %3</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Relay test (running)</source>
        <translation>Relaisversuch (läuft)</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The run recorded nothing: %1</source>
        <translation>Der Lauf hat nichts aufgezeichnet: %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>at %1 s to %2: overshoot %3 %, ITAE %4</source>
        <translation>bei %1 s auf %2: Überschwingen %3 %, ITAE %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Steps of %1: %2.</source>
        <translation>Sprünge von %1: %2.</translation>
    </message>
    <message>
        <location filename="../app/docks/control_run_history.cpp" line="+14"/>
        <source>%1 completed: overshoot %2 %, ITAE %3; %4 samples in %5</source>
        <translation>%1 abgeschlossen: Überschwingen %2 %, ITAE %3; %4 Abtastwerte in %5</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 stopped after %2 s; the plant was left safe. %3 samples in %4</source>
        <translation>%1 nach %2 s gestoppt; die Strecke blieb in sicherem Zustand. %3 Abtastwerte in %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 failed: %2. The plant was left safe; the %3 samples before it are in %4</source>
        <translation>%1 fehlgeschlagen: %2. Die Strecke blieb in sicherem Zustand; die %3 Abtastwerte davor liegen in %4</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Warning: %1 % of the run drove the model where its training data was not (outside its range, or where the data hardly went): its response there is a guess. %2</source>
        <translation>Warnung: %1 % des Laufs trieben das Modell dorthin, wo seine Trainingsdaten nicht waren (außerhalb ihres Bereichs oder wo die Daten kaum hinkamen): seine Antwort dort ist eine Vermutung. %2</translation>
    </message>
    <message>
        <location line="-86"/>
        <source>Run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>
Setpoint profile %1</source>
        <translation>
Sollwertprofil %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
Gain schedule on the %1: %2</source>
        <translation>
Gain-Scheduling über den %1: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measurement</source>
        <translation>Messwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>%1
Recorded in %2</source>
        <translation>%1
Aufgezeichnet in %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Run %1: schedule %2, %3</source>
        <translation>Lauf %1: Gain-Scheduling %2, %3</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+15"/>
        <source>Cleared the runs; their records stay in %1</source>
        <translation>Läufe gelöscht; ihre Aufzeichnungen bleiben in %1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_settings.cpp" line="+105"/>
        <source>Gains are suggested for a simulated plant or a model, not for the rig; choose the simulator or an identified model of it.</source>
        <translation>Verstärkungen werden für eine simulierte Strecke oder ein Modell vorgeschlagen, nicht für den Prüfstand; den Simulator oder ein identifiziertes Modell davon wählen.</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+10"/>
        <source>Run the loop once first: the comparison repeats it.</source>
        <translation>Zuerst den Regelkreis einmal laufen lassen: der Vergleich wiederholt ihn.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>No plant %1 to compare with.</source>
        <translation>Keine Strecke %1 zum Vergleichen.</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Closed-loop fit of %1 (%2) against %3 (%4): %5 %</source>
        <translation>Closed-Loop-Fit von %1 (%2) gegen %3 (%4): %5 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The comparison run could not be compared with %1.</source>
        <translation>Der Vergleichslauf ließ sich nicht mit %1 vergleichen.</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlRelayPanel</name>
    <message>
        <location filename="../app/docks/control_relay_panel.cpp" line="+18"/>
        <source>Relay test</source>
        <translation>Relaisversuch</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+116"/>
        <source>Run relay test</source>
        <translation>Relaisversuch starten</translation>
    </message>
    <message>
        <location line="-115"/>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tyreus-Luyben</source>
        <translation>nach Tyreus-Luyben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ziegler-Nichols</source>
        <translation>nach Ziegler-Nichols</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The PI rule applied to Ku and Pu. Tyreus-Luyben: Kp = Ku / 3.2, Ti = 2.2 Pu (calm). Ziegler-Nichols: Kp = 0.45 Ku, Ti = Pu / 1.2 (fast, oscillatory). SIMC: Skogestad&apos;s rule on the first-order-plus-dead-time model the test implies</source>
        <translation>Die PI-Einstellregel, angewandt auf Ku und Pu. Tyreus-Luyben: Kp = Ku / 3.2, Ti = 2.2 Pu (ruhig). Ziegler-Nichols: Kp = 0.45 Ku, Ti = Pu / 1.2 (schnell, schwingend). SIMC: Skogestads Regel, angewandt auf das PT1-Totzeit-Modell, das aus dem Versuch folgt</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+9"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>The relay&apos;s step d about the input that holds the setpoint, input units; auto: 10 % of the limit&apos;s span</source>
        <translation>Die Relaisamplitude d um den Eingangswert, der den Sollwert hält, in Eingangseinheiten; auto: 10 % der Spanne der Begrenzung</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The relay switches only when the error passes ± this, output units, so that noise cannot chatter it; auto: 3 standard deviations of the noise</source>
        <translation>Das Relais schaltet erst, wenn die Regelabweichung ± diesen Wert überschreitet, in Ausgangseinheiten, damit Rauschen es nicht flattern lässt; auto: 3 Standardabweichungen des Rauschens</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Steady periods of the oscillation to average for Ku and Pu; the test stops by itself once that many agree (or after 60 s of relay)</source>
        <translation>Eingeschwungene Perioden der Schwingung, über die Ku und Pu gemittelt werden; der Versuch endet von selbst, sobald so viele übereinstimmen (oder nach 60 s Relaisbetrieb)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Copy the relay test&apos;s gains into Kp and Ki</source>
        <translation>Die Verstärkungen des Relaisversuchs in Kp und Ki übernehmen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No relay test yet.</source>
        <translation>Noch kein Relaisversuch.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rule</source>
        <translation>Regel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Amplitude</source>
        <translation>Relaisamplitude</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hysteresis</source>
        <translation>Hysterese</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cycles</source>
        <translation>Perioden</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the relay test; the plant is left safe</source>
        <translation>Den Relaisversuch stoppen; die Strecke bleibt in sicherem Zustand</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Put a relay in the loop at this setpoint and limit: the plant oscillates at its ultimate period, which gives Ku, Pu and PI gains without a model</source>
        <translation>Ein Relais bei diesem Sollwert und dieser Begrenzung in den Regelkreis schalten: die Strecke schwingt mit ihrer kritischen Periodendauer, was Ku, Pu und PI-Verstärkungen ohne Modell liefert</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A relay test is going.</source>
        <translation>Ein Relaisversuch läuft.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run is going; stop it first.</source>
        <translation>Ein Lauf ist im Gange; zuerst stoppen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a plant first.</source>
        <translation>Zuerst eine Strecke wählen.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Relay test on %1 at %2 %3...</source>
        <translation>Relaisversuch auf %1 bei %2 %3...</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>No relay result: %1</source>
        <translation>Kein Ergebnis des Relaisversuchs: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Relay test: %1</source>
        <translation>Relaisversuch: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Relay test: Ku %1 %2 per %3, Pu %4 s</source>
        <translation>Relaisversuch: Ku %1 %2 pro %3, Pu %4 s</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Ku = %1 %2 per %3, Pu = %4 s: %5 cycles of ±%6 %3.
Relay ±%7 %2 about u = %8 %2; K = %9 %3 per %2.
FOPDT τ = %10 s, θ = %11 s. %12: Kp %13, Ki %14.</source>
        <translation>Ku = %1 %2 pro %3, Pu = %4 s: %5 Perioden von ±%6 %3.
Relais ±%7 %2 um u = %8 %2; K = %9 %3 pro %2.
PT1-Totzeit-Modell τ = %10 s, θ = %11 s. %12: Kp %13, Ki %14.</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlSchedulePanel</name>
    <message>
        <location filename="../app/docks/control_schedule_panel.cpp" line="+45"/>
        <source>Gain schedule</source>
        <translation>Gain-Scheduling</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add point</source>
        <translation>Punkt hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove point</source>
        <translation>Punkt entfernen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load...</source>
        <translation>Laden...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+358"/>
        <source>Tune schedule</source>
        <translation>Gain-Scheduling einstellen</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>On: a run takes its gains (and actuator range) from this table, region by region, changed bumplessly as it goes. Off: the fixed Kp and Ki of the PI controller</source>
        <translation>Ein: ein Lauf nimmt seine Verstärkungen (und seinen Stellbereich) Bereich für Bereich aus dieser Tabelle und wechselt sie unterwegs stoßfrei. Aus: die festen Kp und Ki des PI-Reglers</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>One operating point a row, in increasing &apos;At&apos;. Empty u min, u max: the run&apos;s limit; empty &apos;Up to&apos;: halfway to the next point</source>
        <translation>Ein Arbeitspunkt je Zeile, aufsteigend nach &apos;Bei&apos;. Leere u min., u max.: die Begrenzung des Laufs; leeres &apos;Bis&apos;: auf halbem Weg zum nächsten Punkt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Add an operating point after the selected one</source>
        <translation>Einen Arbeitspunkt nach dem ausgewählten hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove the selected operating point</source>
        <translation>Den ausgewählten Arbeitspunkt entfernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measurement</source>
        <translation>Messwert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What picks the region: the setpoint (regions change with the steps) or the measured output (they follow the speed)</source>
        <translation>Was den Bereich wählt: der Sollwert (die Bereiche wechseln mit den Sprüngen) oder der gemessene Ausgang (sie folgen der Drehzahl)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switched</source>
        <translation>Umgeschaltet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interpolated</source>
        <translation>Interpoliert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switched: the gains of the region the variable is in. Interpolated: linear between neighbouring points, held beyond the first and the last</source>
        <translation>Umgeschaltet: die Verstärkungen des Bereichs, in dem die Variable liegt. Interpoliert: linear zwischen benachbarten Punkten, jenseits des ersten und des letzten gehalten</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Switched: how far beyond a boundary the variable must go to leave a region, so that a noisy measurement at a boundary does not chatter between gains</source>
        <translation>Umgeschaltet: wie weit die Variable über eine Grenze hinausgehen muss, um einen Bereich zu verlassen, damit ein verrauschter Messwert an einer Grenze nicht zwischen Verstärkungen hin- und herschaltet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Read a gain schedule file (JSON, as airmotor tune-schedule writes)</source>
        <translation>Eine Gain-Scheduling-Datei lesen (JSON, wie airmotor tune-schedule sie schreibt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write this schedule to a file airmotor control --schedule reads</source>
        <translation>Dieses Gain-Scheduling in eine Datei schreiben, die airmotor control --schedule liest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How each region&apos;s PI is tuned: SIMC from a step test&apos;s FOPDT, or SIMC refined for the least ITAE of the step into the region from the one below (overshoot at most 10 %)</source>
        <translation>Wie der PI-Regler jedes Bereichs eingestellt wird: SIMC aus dem PT1-Totzeit-Modell eines Sprungversuchs oder SIMC, verfeinert auf das kleinste ITAE des Sprungs aus dem darunterliegenden Bereich in diesen (Überschwingen höchstens 10 %)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No schedule: load one, tune one or add points.</source>
        <translation>Kein Gain-Scheduling: eines laden, eines einstellen oder Punkte hinzufügen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>On</source>
        <translation>Variable</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Hysteresis</source>
        <translation>Hysterese</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tune</source>
        <translation>Einstellung</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Name</source>
        <translation>Bezeichnung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>At</source>
        <translation>Bei</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u min</source>
        <translation>u min.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>u max</source>
        <translation>u max.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Up to</source>
        <translation>Bis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The region&apos;s name, shown on the plot and in the run&apos;s region column</source>
        <translation>Die Bezeichnung des Bereichs, angezeigt im Diagramm und in der Bereichsspalte des Laufs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The scheduling variable&apos;s value at the operating point, output units</source>
        <translation>Der Wert der Scheduling-Variablen im Arbeitspunkt, in Ausgangseinheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The proportional gain there, input units per output unit</source>
        <translation>Die Proportionalverstärkung dort, Eingangseinheiten pro Ausgangseinheit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The integral gain there, input units per output unit and second</source>
        <translation>Die Integralverstärkung dort, Eingangseinheiten pro Ausgangseinheit und Sekunde</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The region&apos;s lowest actuator command; empty: the run&apos;s limit</source>
        <translation>Die kleinste Stellgröße des Bereichs; leer: die Begrenzung des Laufs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The region&apos;s highest actuator command; empty: the run&apos;s limit</source>
        <translation>Die größte Stellgröße des Bereichs; leer: die Begrenzung des Laufs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switched: the top of the region, where the next begins; empty: halfway to the next point</source>
        <translation>Umgeschaltet: die obere Grenze des Bereichs, an der der nächste beginnt; leer: auf halbem Weg zum nächsten Punkt</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Tune a PI at the simulator&apos;s low, medium and high operating points with this limit and anti-windup, as airmotor tune-schedule does, and fill the table</source>
        <translation>Einen PI-Regler am unteren, mittleren und oberen Arbeitspunkt des Simulators mit dieser Begrenzung und diesem Anti-Windup einstellen, wie airmotor tune-schedule es tut, und die Tabelle füllen</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Gain schedule: the table has no operating point; load, tune or add one.</source>
        <translation>Gain-Scheduling: die Tabelle hat keinen Arbeitspunkt; eines laden, einstellen oder einen Punkt hinzufügen.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Gain schedule, row %1, %2: &apos;%3&apos; is not a number.</source>
        <translation>Gain-Scheduling, Zeile %1, %2: &apos;%3&apos; ist keine Zahl.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Gain schedule, row %1, %2: a number is needed.</source>
        <translation>Gain-Scheduling, Zeile %1, %2: eine Zahl wird benötigt.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Gain schedule: %1 (points[0] is the table&apos;s first row).</source>
        <translation>Gain-Scheduling: %1 (points[0] ist die erste Zeile der Tabelle).</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>Read %n operating point(s) from %1.</source>
        <translation>
            <numerusform>%n Arbeitspunkt aus %1 gelesen.</numerusform>
            <numerusform>%n Arbeitspunkte aus %1 gelesen.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warning: its operating points are in %1, the plant measures %2.</source>
        <translation>Warnung: seine Arbeitspunkte sind in %1 angegeben, die Strecke misst in %2.</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Wrote %n operating point(s) to %1.</source>
        <translation>
            <numerusform>%n Arbeitspunkt in %1 geschrieben.</numerusform>
            <numerusform>%n Arbeitspunkte in %1 geschrieben.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Load gain schedule</source>
        <translation>Gain-Scheduling laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Gain schedules (*.json)</source>
        <translation>Gain-Scheduling-Dateien (*.json)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Save gain schedule</source>
        <translation>Gain-Scheduling speichern</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>A schedule is being tuned.</source>
        <translation>Ein Gain-Scheduling wird gerade eingestellt.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a plant first.</source>
        <translation>Zuerst eine Strecke wählen.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Tuning %1 (%2 of %3) on %4...</source>
        <translation>Einstellung von %1 (%2 von %3) auf %4...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>region %1: %2</source>
        <translation>Bereich %1: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the tuning; the table stays as it was</source>
        <translation>Die Einstellung stoppen; die Tabelle bleibt, wie sie war</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tuning the low, medium and high regions by %1 on %2...</source>
        <translation>Einstellung des unteren, mittleren und oberen Bereichs mit %1 auf %2...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No schedule tuned: %1</source>
        <translation>Kein Gain-Scheduling eingestellt: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The tuned gains make no schedule: %1</source>
        <translation>Die eingestellten Verstärkungen ergeben kein Gain-Scheduling: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 Kp %2, Ki %3</source>
        <translation>%1 Kp %2, Ki %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tuned by %1 on %2: %3.</source>
        <translation>Mit %1 auf %2 eingestellt: %3.</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlTuningPanel</name>
    <message>
        <location filename="../app/docks/control_tuning_panel.cpp" line="+18"/>
        <source>Tuning</source>
        <translation>Einstellung</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+140"/>
        <source>Suggest gains</source>
        <translation>Vorschlagen</translation>
    </message>
    <message>
        <location line="-138"/>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMC: Skogestad&apos;s rule from a first-order-plus-dead-time fit of a step test. ITAE: SIMC refined in closed-loop simulations with this limit and anti-windup for the least ITAE, overshoot at most 10 %</source>
        <translation>SIMC: Skogestads Regel aus einer PT1-Totzeit-Anpassung eines Sprungversuchs. ITAE: SIMC, verfeinert in Simulationen des geschlossenen Regelkreises mit dieser Begrenzung und diesem Anti-Windup für das kleinste ITAE, Überschwingen höchstens 10 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+126"/>
        <source>Suggest Kp and Ki for this plant, setpoint and limit</source>
        <translation>Kp und Ki für diese Strecke, diesen Sollwert und diese Begrenzung vorschlagen</translation>
    </message>
    <message>
        <location line="-123"/>
        <source>No suggestion yet.</source>
        <translation>Noch kein Vorschlag.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Copy the previewed gains into Kp and Ki</source>
        <translation>Die in der Vorschau gezeigten Verstärkungen in Kp und Ki übernehmen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Robust (left) to fast (right): SIMC&apos;s closed-loop time constant τc from 8 θ to θ / 4. The middle is the suggestion itself. The preview follows; Apply applies what it shows</source>
        <translation>Robust (links) bis schnell (rechts): die Zeitkonstante τc des geschlossenen Kreises nach SIMC von 8 θ bis θ / 4. Die Mitte ist der Vorschlag selbst. Die Vorschau folgt; Übernehmen übernimmt, was sie zeigt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Response: robust to fast</source>
        <translation>Antwort: robust bis schnell</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Robust</source>
        <translation>Robust</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location line="+131"/>
        <location line="+63"/>
        <source>No preview: %1</source>
        <translation>Keine Vorschau: %1</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Previewing Kp %1, Ki %2...</source>
        <translation>Vorschau für Kp %1, Ki %2 ...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The suggestion: Kp %1, Ki %2.</source>
        <translation>Der Vorschlag: Kp %1, Ki %2.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMC with τc = %1 s (θ = %2 s): Kp %3, Ki %4.</source>
        <translation>SIMC mit τc = %1 s (θ = %2 s): Kp %3, Ki %4.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Preview on %1: overshoot %2 %, settling %3.</source>
        <translation>Vorschau auf %1: Überschwingen %2 %, Ausregelzeit %3.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none within the run</source>
        <translation>keine innerhalb des Laufs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gain margin %1, phase margin %2° (on the FOPDT).</source>
        <translation>Amplitudenreserve %1, Phasenreserve %2° (am PT1-Totzeit-Modell).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>infinite</source>
        <translation>unendlich</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No margins: %1</source>
        <translation>Keine Reserven: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the actuator sits at its limit and the output hardly moves: the limit lies below the plant&apos;s breakaway or inside its dead band</source>
        <translation>das Stellglied sitzt an seiner Grenze und der Ausgang bewegt sich kaum: die Begrenzung liegt unter dem Losbrechpunkt der Strecke oder in ihrer Totzone</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>small stability margins: the loop is close to oscillating</source>
        <translation>kleine Stabilitätsreserven: der Regelkreis ist nahe am Schwingen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>it does not settle within the run</source>
        <translation>er schwingt innerhalb des Laufs nicht ein</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warning: %1.</source>
        <translation>Warnung: %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Preview (not applied): Kp %1, Ki %2</source>
        <translation>Vorschau (nicht übernommen): Kp %1, Ki %2</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>A suggestion is being worked out.</source>
        <translation>Ein Vorschlag wird berechnet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a plant first.</source>
        <translation>Zuerst eine Strecke wählen.</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the tuning</source>
        <translation>Die Einstellung stoppen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Working out %1 gains for %2 at %3 %4...</source>
        <translation>%1-Verstärkungen für %2 bei %3 %4 werden berechnet...</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>No suggestion: %1</source>
        <translation>Kein Vorschlag: %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>FOPDT around u = %1 %2: K = %3 %4 per %2, τ = %5 s, θ = %6 s.
Suggested Kp %7, Ki %8 (ITAE %9, overshoot %10 %).</source>
        <translation>PT1-Totzeit-Modell um u = %1 %2: K = %3 %4 pro %2, τ = %5 s, θ = %6 s.
Vorgeschlagen Kp %7, Ki %8 (ITAE %9, Überschwingen %10 %).</translation>
    </message>
</context>
<context>
    <name>airmotor::CorrelationPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="+166"/>
        <source>Lag τ (samples)</source>
        <translation>Verschiebung τ (Abtastschritte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation (–)</source>
        <translation>Korrelation (–)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>95 % band ±%1</source>
        <translation>95-%-Band ±%1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>limit ±%1</source>
        <translation>Grenze ±%1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>correlation</source>
        <translation>Korrelation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>outside the band</source>
        <translation>außerhalb des Bands</translation>
    </message>
    <message numerus="yes">
        <location line="+24"/>
        <source>: %n lag(s) out</source>
        <translation>
            <numerusform>: %n Verschiebung außerhalb</numerusform>
            <numerusform>: %n Verschiebungen außerhalb</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>airmotor::DataBoard</name>
    <message>
        <location filename="../app/docks/data_board.cpp" line="+39"/>
        <source>Data set</source>
        <translation>Datensatz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ts (s)</source>
        <translation>Ts (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length (s)</source>
        <translation>Länge (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inputs</source>
        <translation>Eingänge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Outputs</source>
        <translation>Ausgänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit a name to rename the data set</source>
        <translation>Einen Namen bearbeiten, um den Datensatz umzubenennen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Estimation: the data set on display, which training and validation use (its first share estimates). Estimation, too: more runs the Training dock estimates on with it, each from its own initial conditions. Test: tested on instead of the rest of the estimation records</source>
        <translation>Schätzung: der angezeigte Datensatz, den Training und Validierung verwenden (sein erster Anteil schätzt). Auch Schätzung: weitere Läufe, auf denen das Training-Dock mit ihm schätzt, jeder aus seinen eigenen Anfangsbedingungen. Test: getestet statt auf dem Rest der Schätzaufzeichnungen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No data set yet: open one (File &gt; Open data) or record one (Acquisition).</source>
        <translation>Noch kein Datensatz: einen öffnen (Datei &gt; Daten öffnen) oder einen aufzeichnen (Erfassung).</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Double-click a row to show it; edit the name to rename it</source>
        <translation>Doppelklick auf eine Zeile zeigt sie an; den Namen bearbeiten, um umzubenennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An interrupted record: its samples up to the interruption</source>
        <translation>Eine unterbrochene Aufzeichnung: ihre Abtastwerte bis zur Unterbrechung</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation, too</source>
        <translation>Auch Schätzung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test</source>
        <translation>Test</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Role of %1</source>
        <translation>Rolle von %1</translation>
    </message>
</context>
<context>
    <name>airmotor::DisplayNames</name>
    <message>
        <location filename="../app/docks/display_names.cpp" line="+11"/>
        <source>Low-speed region of the study, 0-380 rev/min in reverse: PRBS between -850 and -650 counts, just above breakaway, where stick-slip and hysteresis make the plant most nonlinear.</source>
        <translation>Unterer Drehzahlbereich der Studie, 0-380 rev/min rückwärts: PRBS zwischen -850 und -650 Counts, knapp über dem Losbrechpunkt, wo Haftgleiten (Stick-Slip) und Hysterese die Strecke am stärksten nichtlinear machen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Medium-speed region, about 380-520 rev/min in reverse: -1100..-850 counts; the motor runs clear of static friction and the speed starts to saturate.</source>
        <translation>Mittlerer Drehzahlbereich, etwa 380-520 rev/min rückwärts: -1100..-850 Counts; der Motor läuft frei von Haftreibung, und die Drehzahl beginnt zu sättigen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>High-speed region, about 520 rev/min up to the free speed (about 670 rev/min) in reverse: -2047..-1100 counts; the flow through the exhaust limits the speed.</source>
        <translation>Oberer Drehzahlbereich, etwa 520 rev/min bis zur Leerlaufdrehzahl (etwa 670 rev/min) rückwärts: -2047..-1100 Counts; der Durchfluss durch den Auslass begrenzt die Drehzahl.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>clamp</source>
        <translation>Klemmung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>back-calculation</source>
        <translation>Rückrechnung</translation>
    </message>
</context>
<context>
    <name>airmotor::ExcitationDesigner</name>
    <message>
        <location filename="../widgets/excitation/excitation_designer.cpp" line="+63"/>
        <source>Custom</source>
        <translation>Benutzerdefiniert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Study: PRBS -850 to -650 counts, Ts 55 ms</source>
        <translation>Studie: PRBS -850 bis -650 Counts, Ts 55 ms</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Study: random steps -5 to 5, hold 1-5 s</source>
        <translation>Studie: Zufallssprünge -5 bis 5, Haltezeit 1-5 s</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+3"/>
        <location line="+1"/>
        <location line="+1"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save as CSV...</source>
        <translation>Als CSV speichern...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PRBS (maximum-length LFSR)</source>
        <translation>PRBS (LFSR maximaler Länge)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multi-level PRBS (maximum-length, GF(q))</source>
        <translation>Mehrstufiges PRBS (maximale Länge, GF(q))</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps (APRBS)</source>
        <translation>Zufallssprünge (APRBS)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multisine, random phases</source>
        <translation>Multisinus, zufällige Phasen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time of the step after the first sample</source>
        <translation>Zeitpunkt des Sprungs nach dem ersten Abtastwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start from one of the study&apos;s excitations, or a custom signal</source>
        <translation>Von einer der Anregungen der Studie oder einem eigenen Signal ausgehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The kind of excitation signal</source>
        <translation>Die Art des Anregungssignals</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the signal, in samples</source>
        <translation>Länge des Signals in Abtastwerten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time, in seconds</source>
        <translation>Abtastzeit in Sekunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest level of the signal, in its unit</source>
        <translation>Niedrigster Pegel des Signals, in seiner Einheit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Highest level of the signal, in its unit</source>
        <translation>Höchster Pegel des Signals, in seiner Einheit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps: shortest time a level is held, in seconds</source>
        <translation>Zufallssprünge: kürzeste Haltezeit eines Pegels in Sekunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps: longest time a level is held, in seconds</source>
        <translation>Zufallssprünge: längste Haltezeit eines Pegels in Sekunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PRBS: length of the shift register in bits (period 2^n - 1); auto fits the samples</source>
        <translation>PRBS: Länge des Schieberegisters in Bit (Periode 2^n - 1); auto passt sie an die Abtastwerte an</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PRBS: samples each bit (multi-level: each level) is held</source>
        <translation>PRBS: Abtastwerte, die jedes Bit (mehrstufig: jede Stufe) gehalten wird</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multi-level PRBS: equally spaced levels from low to high, each visited equally often, so that a nonlinear model sees the amplitudes between the two of a PRBS</source>
        <translation>Mehrstufiges PRBS: gleichabständige Pegel von unten bis oben, jeder gleich oft besucht, damit ein nichtlineares Modell die Amplituden zwischen den beiden eines PRBS sieht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multisine: lowest frequency, in Hz</source>
        <translation>Multisinus: niedrigste Frequenz in Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multisine: highest frequency, in Hz</source>
        <translation>Multisinus: höchste Frequenz in Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seeds the random levels, holds or phases</source>
        <translation>Initialisiert die zufälligen Pegel, Haltezeiten oder Phasen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unit of the signal (e.g. V or counts), written to the CSV header</source>
        <translation>Einheit des Signals (z. B. V oder counts), wird in den CSV-Kopf geschrieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the signal as a CSV file (time and u)</source>
        <translation>Das Signal als CSV-Datei speichern (Zeit und u)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time</source>
        <translation>Abtastzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Low / minimum</source>
        <translation>Unten / Minimum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>High / maximum</source>
        <translation>Oben / Maximum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortest hold</source>
        <translation>Kürzeste Haltezeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longest hold</source>
        <translation>Längste Haltezeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step time</source>
        <translation>Sprungzeitpunkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Register length</source>
        <translation>Registerlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples per bit</source>
        <translation>Abtastwerte pro Bit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levels</source>
        <translation>Pegel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest frequency</source>
        <translation>Niedrigste Frequenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Highest frequency</source>
        <translation>Höchste Frequenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>Cannot generate: %1</source>
        <translation>Kann nicht erzeugt werden: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 samples, %2 s</source>
        <translation>%1 Abtastwerte, %2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; %1 levels, register of %2, period %3 samples (%4 s)</source>
        <translation>; %1 Pegel, Register der Länge %2, Periode %3 Abtastwerte (%4 s)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>; %1-bit register, period %2 samples (%3 s)</source>
        <translation>; %1-Bit-Register, Periode %2 Abtastwerte (%3 s)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>There is no valid signal to save.</source>
        <translation>Es gibt kein gültiges Signal zum Speichern.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save excitation</source>
        <translation>Anregung speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>airmotor::ExerciseDock</name>
    <message>
        <location filename="../app/docks/exercise_dock.cpp" line="+18"/>
        <location line="+105"/>
        <source>No exercise: File &gt; Open exercise...</source>
        <translation>Keine Übung: Datei &gt; Übung öffnen...</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Student %1; your plant: %2</source>
        <translation>Studierende(r) %1; Ihre Anlage: %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Check</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Answer...</source>
        <translation>Antworten...</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>last checked %1: %2</source>
        <translation>zuletzt geprüft %1: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>passed</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not passed</source>
        <translation>nicht bestanden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not checked yet</source>
        <translation>noch nicht geprüft</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Press Check beside a task to see how you are doing.</source>
        <translation>Drücken Sie Prüfen neben einer Aufgabe, um Ihren Stand zu sehen.</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Open an exercise first (File &gt; Open exercise...).</source>
        <translation>Öffnen Sie zuerst eine Übung (Datei &gt; Übung öffnen...).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A check is running.</source>
        <translation>Eine Prüfung läuft.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Checking &quot;%1&quot;...</source>
        <translation>Prüfe „%1“...</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The check could not run: %1</source>
        <translation>Die Prüfung konnte nicht laufen: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Passed: %1</source>
        <translation>Bestanden: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not yet: %1</source>
        <translation>Noch nicht: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 (target %2)</source>
        <translation>%1 (Ziel %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing to measure yet</source>
        <translation>noch nichts zu messen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PASS, %1 points: %2</source>
        <translation>BESTANDEN, %1 Punkte: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FAIL: %1</source>
        <translation>NICHT BESTANDEN: %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Points so far: %1 of %2</source>
        <translation>Punkte bisher: %1 von %2</translation>
    </message>
</context>
<context>
    <name>airmotor::HardwarePanel</name>
    <message>
        <location filename="../app/docks/hardware_panel.cpp" line="+137"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit profile...</source>
        <translation>Profil bearbeiten...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+218"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>The rig&apos;s backend: modbus-tcp://HOST:PORT[?unit=N], modbus-rtu:///dev/ttyUSB0?baud=19200&amp;unit=1 or firmata:///dev/ttyACM0?baud=57600. The virtual rig (airmotor-rig --modbus-tcp 127.0.0.1:1502) serves the simulator.</source>
        <translation>Das Backend des Prüfstands: modbus-tcp://HOST:PORT[?unit=N], modbus-rtu:///dev/ttyUSB0?baud=19200&amp;unit=1 oder firmata:///dev/ttyACM0?baud=57600. Der virtuelle Prüfstand (airmotor-rig --modbus-tcp 127.0.0.1:1502) stellt den Simulator bereit.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+49"/>
        <source>default for the URI&apos;s scheme</source>
        <translation>Standard für das Schema der URI</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>A rig profile (JSON: channels, scaling, limits, safe value, sample time); empty takes the virtual rig&apos;s profile for the URI&apos;s scheme</source>
        <translation>Ein Prüfstandsprofil (JSON: Kanäle, Skalierung, Grenzen, sicherer Wert, Abtastzeit); leer nimmt das Profil des virtuellen Prüfstands für das Schema der URI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a rig profile file</source>
        <translation>Eine Prüfstandsprofil-Datei wählen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edit the rig profile (channels, scaling, limits, safe value, valves, registers or pins); the edited profile is used for the next Connect and run</source>
        <translation>Das Prüfstandsprofil bearbeiten (Kanäle, Skalierung, Grenzen, sicherer Wert, Ventile, Register oder Pins); das bearbeitete Profil gilt für das nächste Verbinden und den nächsten Lauf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Check the connection: connect, take one reading and disconnect, off the GUI thread</source>
        <translation>Die Verbindung prüfen: verbinden, einen Messwert lesen und trennen, außerhalb des GUI-Threads</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Samples read, samples dropped (read but not recorded), overruns (work past the next deadline), backend timeouts and retries, and the request latency</source>
        <translation>Gelesene Abtastwerte, verworfene Abtastwerte (gelesen, aber nicht aufgezeichnet), Überläufe (Arbeit über die nächste Frist hinaus), Zeitüberschreitungen und Wiederholungen des Backends sowie die Anfragelatenz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>URI</source>
        <translation>URI</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+79"/>
        <source>Rig profile</source>
        <translation>Prüfstandsprofil</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>edited profile &apos;%1&apos;, not saved</source>
        <translation>bearbeitetes Profil &apos;%1&apos;, nicht gespeichert</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Rig profiles (*.json)</source>
        <translation>Prüfstandsprofile (*.json)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>connecting to %1...</source>
        <translation>Verbinde mit %1...</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2 bei %3</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+29"/>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <location line="-25"/>
        <location line="+27"/>
        <source>connecting…</source>
        <translation>verbinde…</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+25"/>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <location line="-21"/>
        <location line="+24"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>rig profile &apos;%1&apos;: %2</source>
        <translation>Prüfstandsprofil &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;%1&apos; is not a backend URI</source>
        <translation>&apos;%1&apos; ist keine Backend-URI</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>samples %1 · dropped %2 · overruns %3 · timeouts %4 · retries %5 · latency %6 ms (max %7 ms)</source>
        <translation>Abtastwerte %1 · verworfen %2 · Überläufe %3 · Zeitüberschreitungen %4 · Wiederholungen %5 · Latenz %6 ms (max. %7 ms)</translation>
    </message>
</context>
<context>
    <name>airmotor::HorizonPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="+29"/>
        <source>Prediction horizon (samples ahead)</source>
        <translation>Vorhersagehorizont (Abtastschritte voraus)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit (%)</source>
        <translation>Anpassung (%)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>free run</source>
        <translation>Freilauf</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
</context>
<context>
    <name>airmotor::MainWindow</name>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+70"/>
        <source>Acquisition</source>
        <translation>Messung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run an excitation on the simulated air motor or a rig and record u and y.</source>
        <translation>Eine Anregung auf den simulierten Druckluftmotor oder einen Prüfstand geben und u und y aufzeichnen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Training</source>
        <translation>Training</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit NARX MLP, Elman and ARX models to the data and watch training live.</source>
        <translation>NARX-MLP-, Elman- und ARX-Modelle an die Daten anpassen und das Training live verfolgen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validation</source>
        <translation>Validierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One-step-ahead and free-run prediction, error metrics, correlation tests.</source>
        <translation>Einschritt- und freie Prädiktion, Fehlermaße, Korrelationstests.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ANFIS</source>
        <translation>ANFIS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>First-order TSK ANFIS models and a membership-function editor.</source>
        <translation>ANFIS-Modelle erster Ordnung (TSK) und ein Editor für Zugehörigkeitsfunktionen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control</source>
        <translation>Regelung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PI control with saturation and anti-windup around a plant or a model.</source>
        <translation>PI-Regelung mit Begrenzung und Anti-Windup um eine Strecke oder ein Modell.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Data sets</source>
        <translation>Datensätze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The project&apos;s data sets: their length, sample time and channels, which one estimates and which one tests; rename one by editing its name.</source>
        <translation>Die Datensätze des Projekts: Länge, Abtastzeit und Kanäle, welcher schätzt und welcher testet; einen umbenennen, indem man seinen Namen bearbeitet.</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="+2"/>
        <source>%1 samples, Ts %2 s, %3 s long; inputs: %4; outputs: %5</source>
        <translation>%1 Abtastwerte, Ts %2 s, %3 s lang; Eingänge: %4; Ausgänge: %5</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+16"/>
        <source>Air Motor Workbench</source>
        <translation>Air Motor Workbench</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h2&gt;Air Motor Workbench&lt;/h2&gt;&lt;p&gt;Open a data set with &lt;b&gt;File &amp;gt; Open data&lt;/b&gt; (CSV), or design an excitation with &lt;b&gt;Tools &amp;gt; Excitation designer&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Air Motor Workbench&lt;/h2&gt;&lt;p&gt;Einen Datensatz mit &lt;b&gt;Datei &amp;gt; Daten öffnen&lt;/b&gt; (CSV) öffnen oder eine Anregung mit &lt;b&gt;Werkzeuge &amp;gt; Anregungsdesigner&lt;/b&gt; entwerfen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+10"/>
        <location filename="../app/workbench/main_window_data.cpp" line="+252"/>
        <source>No data set</source>
        <translation>Kein Datensatz</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Acquisition (running)</source>
        <translation>Messung (läuft)</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;data (CSV, MAT)...</source>
        <translation>&amp;Daten öffnen (CSV, MAT)...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save data as &amp;CSV or MAT...</source>
        <translation>Daten als &amp;CSV oder MAT speichern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the data set on display as CSV or as a MATLAB .mat file</source>
        <translation>Den angezeigten Datensatz als CSV oder als MATLAB-.mat-Datei schreiben</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Reset layout</source>
        <translation>Layout &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every dock back in its first place, and the window fitted to the screen</source>
        <translation>Jedes Dock zurück an seinen ersten Platz, das Fenster an den Bildschirm angepasst</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Presentation mode</source>
        <translation>&amp;Präsentationsmodus</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Larger type and wider plot lines, for a projector and the back row</source>
        <translation>Größere Schrift und breitere Diagrammlinien, für einen Beamer und die hinteren Reihen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Data plot</source>
        <translation>&amp;Datenplot</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Validation results</source>
        <translation>&amp;Validierungsergebnisse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;ANFIS editor</source>
        <translation>&amp;ANFIS-Editor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;ontrol runs</source>
        <translation>Regel&amp;läufe</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Show it in the centre of the window</source>
        <translation>In der Fenstermitte zeigen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Set up the s&amp;tudy</source>
        <translation>S&amp;tudie einrichten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The settings airmotor paper uses, in every dock: the record, the three models&apos; training and the PI test on the ANFIS model</source>
        <translation>Die Einstellungen von airmotor paper in allen Docks: die Aufzeichnung, das Training der drei Modelle und der PI-Versuch am ANFIS-Modell</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="-86"/>
        <source>%1 estimates; choose another data set to test on.</source>
        <translation>%1 schätzt; einen anderen Datensatz zum Testen wählen.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>There is no data set %1.</source>
        <translation>Es gibt keinen Datensatz %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A data set needs a name.</source>
        <translation>Ein Datensatz braucht einen Namen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is already a data set %1.</source>
        <translation>Es gibt bereits einen Datensatz %1.</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Renamed %1 to %2.</source>
        <translation>%1 in %2 umbenannt.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>CSV data (*.csv);;MATLAB data (*.mat)</source>
        <translation>CSV-Daten (*.csv);;MATLAB-Daten (*.mat)</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+111"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location line="-148"/>
        <source>&amp;Export plot</source>
        <translation>Diagramm &amp;exportieren</translation>
    </message>
    <message>
        <location line="-225"/>
        <location filename="../app/workbench/main_window_exercise.cpp" line="+86"/>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A lab exercise: its text, its tasks and a check for each, on your own motor (File &gt; Open exercise...).</source>
        <translation>Eine Laborübung: ihr Text, ihre Aufgaben und eine Prüfung für jede, an Ihrem eigenen Motor (Datei &gt; Übung öffnen...).</translation>
    </message>
    <message>
        <location line="+227"/>
        <source>As %1...</source>
        <translation>Als %1...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Excitation designer...</source>
        <translation>&amp;Anregungsdesigner...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Static map of the air motor...</source>
        <translation>&amp;Statisches Kennfeld des Druckluftmotors...</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="-217"/>
        <source>Open data</source>
        <translation>Daten öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data (*.csv *.txt *.mat);;All files (*)</source>
        <translation>Daten (*.csv *.txt *.mat);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+23"/>
        <source>Cannot open data</source>
        <translation>Daten können nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="-12"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+183"/>
        <source>Reading %1...</source>
        <translation>Lese %1...</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not read %1</source>
        <translation>%1 konnte nicht gelesen werden</translation>
    </message>
    <message>
        <location line="+184"/>
        <source>Save data</source>
        <translation>Daten speichern</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+246"/>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+8"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+76"/>
        <source>Excitation designer</source>
        <translation>Anregungsdesigner</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a data set first.</source>
        <translation>Zuerst einen Datensatz öffnen.</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_project.cpp" line="-392"/>
        <source>Air Motor Workbench projects (*.airmotor)</source>
        <translation>Air-Motor-Workbench-Projekte (*.airmotor)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;New project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>New project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open project...</source>
        <translation>Projekt ö&amp;ffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save project &amp;as...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open e&amp;xercise...</source>
        <translation>Ü&amp;bung öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercises (*.json)</source>
        <translation>Übungen (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Your student ID:</source>
        <translation>Ihre Matrikelnummer:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export &amp;report (PDF, HTML)...</source>
        <translation>Be&amp;richt exportieren (PDF, HTML)...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>%1 - Air Motor Workbench</source>
        <translation>%1 - Air Motor Workbench</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Project in use</source>
        <translation>Projekt in Gebrauch</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+118"/>
        <source>open it</source>
        <translation>es öffnen</translation>
    </message>
    <message>
        <location line="-108"/>
        <source>Salvaging %1...</source>
        <translation>%1 wird gerettet...</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not salvage %1</source>
        <translation>%1 konnte nicht gerettet werden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot salvage project</source>
        <translation>Projekt kann nicht gerettet werden</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Salvaged project</source>
        <translation>Gerettetes Projekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 holds what could be read of %2. Not recovered:

%3</source>
        <translation>%1 enthält, was von %2 gelesen werden konnte. Nicht wiederhergestellt:

%3</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1</source>
        <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Salvage...</source>
        <translation>Retten...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save what this project still holds as a new project and open it</source>
        <translation>Speichert, was dieses Projekt noch enthält, als neues Projekt und öffnet es</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save the salvaged project as</source>
        <translation>Gerettetes Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (salvaged).airmotor</source>
        <translation> (gerettet).airmotor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Air Motor projects (*.airmotor)</source>
        <translation>Air-Motor-Projekte (*.airmotor)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 (%2 samples)</source>
        <translation>%1 (%2 Abtastwerte)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Interrupted records</source>
        <translation>Unterbrochene Aufzeichnungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These records were cut short (the workbench or the command that recorded them stopped before they finished):

%1

Keep the samples they have?</source>
        <translation>Diese Aufzeichnungen wurden abgebrochen (die Workbench oder der aufzeichnende Befehl endete vor ihrem Abschluss):

%1

Die vorhandenen Abtastwerte behalten?</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Opened %1; not restored: %2</source>
        <translation>%1 geöffnet; nicht wiederhergestellt: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Parts of the project left out</source>
        <translation>Teile des Projekts ausgelassen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These parts of %1 could not be read and are left out; the rest of the project is open. Saving the project writes it without them.

%2</source>
        <translation>Diese Teile von %1 konnten nicht gelesen werden und sind ausgelassen; der Rest des Projekts ist geöffnet. Wird das Projekt gespeichert, fehlen sie in der Datei.

%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Save the changes to %1?</source>
        <translation>Die Änderungen an %1 speichern?</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Discarded changes cannot be recovered.</source>
        <translation>Verworfene Änderungen lassen sich nicht wiederherstellen.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1: a save is already in progress</source>
        <translation>%1: ein Speichervorgang läuft bereits</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: an acquisition is recording into %2; save when it has finished</source>
        <translation>%1: eine Messung zeichnet in %2 auf; nach ihrem Ende speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: a control run is recording into %2; save when it has finished</source>
        <translation>%1: ein Regellauf zeichnet in %2 auf; nach seinem Ende speichern</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>save over it</source>
        <translation>darüber speichern</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saving %1...</source>
        <translation>Speichere %1...</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>%1: a report is already being written</source>
        <translation>%1: ein Bericht wird bereits geschrieben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Writing the report %1...</source>
        <translation>Schreibe den Bericht %1...</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Report not written</source>
        <translation>Bericht nicht geschrieben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Wrote the report %1 (and its HTML version)</source>
        <translation>Bericht %1 geschrieben (und seine HTML-Fassung)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Recover work</source>
        <translation>Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>There is unsaved work from %1 (the workbench was closed without saving, or stopped unexpectedly). Restore it?</source>
        <translation>Es gibt ungespeicherte Arbeit vom %1 (die Workbench wurde ohne Speichern geschlossen oder unerwartet beendet). Wiederherstellen?</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Recover records</source>
        <translation>Aufzeichnungen wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These records were acquired in an untitled project after its last save, and the workbench stopped before it could keep them. Their files are still on disk:

%1

Open them as data sets?</source>
        <translation>Diese Aufzeichnungen wurden in einem unbenannten Projekt nach dessen letzter Speicherung erfasst, und die Workbench wurde beendet, bevor sie sie übernehmen konnte. Ihre Dateien liegen noch auf der Festplatte:

%1

Als Datensätze öffnen?</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Reading %n record(s)...</source>
        <translation>
            <numerusform>Lese %n Aufzeichnung...</numerusform>
            <numerusform>Lese %n Aufzeichnungen...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Cannot open records</source>
        <translation>Aufzeichnungen können nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/workbench/workbench_menus.cpp" line="+30"/>
        <source>&amp;Run</source>
        <translation>A&amp;usführen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start &amp;acquisition</source>
        <translation>&amp;Messung starten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stop a&amp;cquisition</source>
        <translation>Messung s&amp;toppen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Train model</source>
        <translation>Modell &amp;trainieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ca&amp;ncel training</source>
        <translation>Training &amp;abbrechen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Validate models</source>
        <translation>Modelle &amp;validieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+V</source>
        <translation>Ctrl+Shift+V</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Start &amp;control run</source>
        <translation>&amp;Regelungslauf starten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>St&amp;op control run</source>
        <translation>Regelungslauf st&amp;oppen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shift+F5</source>
        <translation>Shift+F5</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stop &amp;everything</source>
        <translation>&amp;Alles stoppen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stop the acquisition, the control run and the training (Esc)</source>
        <translation>Messung, Regelungslauf und Training stoppen (Esc)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Se&amp;ttings...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;About</source>
        <translation>Ü&amp;ber</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_study.cpp" line="+37"/>
        <source>The study is set up (seed %1, as airmotor paper --seed %1): Start the acquisition; train the NARX MLP, then Study &gt; Elman network and Study &gt; ANFIS in the Training dock; validate; run the PI on the ANFIS model without and with anti-windup.</source>
        <translation>Die Studie ist eingerichtet (Startwert %1, wie airmotor paper --seed %1): Erfassung starten; das NARX-MLP trainieren, dann im Training-Dock Studie &gt; Elman-Netz und Studie &gt; ANFIS; validieren; den PI am ANFIS-Modell ohne und mit Anti-Windup laufen lassen.</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_exercise.cpp" line="-63"/>
        <location filename="../app/workbench/main_window_project.cpp" line="-516"/>
        <location line="+4"/>
        <source>Open exercise</source>
        <translation>Übung öffnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>An exercise needs your student ID.</source>
        <translation>Eine Übung braucht Ihre Matrikelnummer.</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Your motor (%1)</source>
        <translation>Ihr Motor (%1)</translation>
    </message>
</context>
<context>
    <name>airmotor::MembershipEditor</name>
    <message>
        <location filename="../widgets/anfis/membership_editor.cpp" line="+68"/>
        <source>Membership (–)</source>
        <translation>Zugehörigkeit (–)</translation>
    </message>
</context>
<context>
    <name>airmotor::OverlayPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="-285"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>estimation | test</source>
        <translation>Schätzung | Test</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
</context>
<context>
    <name>airmotor::SettingsDialog</name>
    <message>
        <location filename="../app/workbench/settings_dialog.cpp" line="+14"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The language of menus, docks and dialogs; System follows the desktop&apos;s locale</source>
        <translation>Die Sprache von Menüs, Docks und Dialogen; System folgt dem Gebietsschema des Desktops</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The language applies the next time the workbench starts.</source>
        <translation>Die Sprache wird beim nächsten Start der Workbench übernommen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
</context>
<context>
    <name>airmotor::StaticMapPlot</name>
    <message>
        <location filename="../widgets/plot/static_map_plot.cpp" line="+46"/>
        <location line="+26"/>
        <location line="+50"/>
        <source>Command increasing</source>
        <translation>Befehl steigend</translation>
    </message>
    <message>
        <location line="-75"/>
        <location line="+26"/>
        <location line="+50"/>
        <source>Command decreasing</source>
        <translation>Befehl fallend</translation>
    </message>
</context>
<context>
    <name>airmotor::StepMetricsTable</name>
    <message>
        <location filename="../widgets/plot/step_metrics_table.cpp" line="+63"/>
        <source>Step metrics of every run, measured from y(0) to the final setpoint</source>
        <translation>Sprungkennwerte aller Läufe, gemessen von y(0) bis zum endgültigen Sollwert</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>y&apos;s unit</source>
        <translation>Einheit von y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u&apos;s unit</source>
        <translation>Einheit von u</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plant</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anti-windup</source>
        <translation>Anti-Windup</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limits (%1)</source>
        <translation>Grenzen (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint (%1)</source>
        <translation>Sollwert (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overshoot (%)</source>
        <translation>Überschwingen (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rise time (s)</source>
        <translation>Anstiegszeit (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settling time (s)</source>
        <translation>Ausregelzeit (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak time (s)</source>
        <translation>Zeit des Maximums (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady-state error (%1)</source>
        <translation>Bleibende Regelabweichung (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IAE (%1·s)</source>
        <translation>IAE (%1·s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ISE ((%1)²·s)</source>
        <translation>ISE ((%1)²·s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE (%1·s²)</source>
        <translation>ITAE (%1·s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max |u| (%1)</source>
        <translation>max |u| (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Saturated (s)</source>
        <translation>In Begrenzung (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Within 2 % of the step for good; — when it never settled</source>
        <translation>Dauerhaft innerhalb 2 % des Sprungs; — wenn nie eingeschwungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time during which the limit stage changed u</source>
        <translation>Zeit, in der die Begrenzungsstufe u verändert hat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run that never moved, or one that did not settle but oscillates</source>
        <translation>Ein Lauf, der sich nie bewegt hat, oder einer, der nicht einschwingt, sondern schwingt</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+6"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>·s</source>
        <translation>·s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>·s²</source>
        <translation>·s²</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>never reached 10 % of the step (at most %1 %)</source>
        <translation>nie 10 % des Sprungs erreicht (höchstens %1 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>sustained oscillation of ±%1 %2, period %3 s</source>
        <translation>Dauerschwingung von ±%1 %2, Periode %3 s</translation>
    </message>
</context>
<context>
    <name>airmotor::StepResponsePlot</name>
    <message>
        <location filename="../widgets/plot/step_response_plot.cpp" line="+166"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Speed (%1)</source>
        <translation>Drehzahl (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Output %1</source>
        <translation>Ausgang %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Output %1 (%2)</source>
        <translation>Ausgang %1 (%2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Control signal %1</source>
        <translation>Stellgröße %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control signal (%1)</source>
        <translation>Stellgröße (%1)</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+155"/>
        <source>Setpoint, %1</source>
        <translation>Sollwert, %1</translation>
    </message>
    <message>
        <location line="-151"/>
        <source>Before the limit, %1</source>
        <translation>Vor der Begrenzung, %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Applied u, %1</source>
        <translation>Angewendetes u, %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Limit %1, %2</source>
        <translation>Grenze %1, %2</translation>
    </message>
    <message>
        <location line="+309"/>
        <source>Setpoint r (dashed)</source>
        <translation>Sollwert r (gestrichelt)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Region %1 (shaded)</source>
        <translation>Bereich %1 (schattiert)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Applied u</source>
        <translation>Angewendetes u</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Controller output before the limit (dotted)</source>
        <translation>Reglerausgang vor der Begrenzung (gepunktet)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limits (dash-dot)</source>
        <translation>Grenzen (Strich-Punkt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Saturated (shaded)</source>
        <translation>In Begrenzung (schattiert)</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>Step response</source>
        <translation>Sprungantwort</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the controller output before the limit</source>
        <translation>Den Reglerausgang vor der Begrenzung anzeigen</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchDialog</name>
    <message>
        <location filename="../app/docks/structure_search_dialog.cpp" line="+27"/>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+297"/>
        <source>Add selected (★) to models</source>
        <translation>Gewähltes (★) zu den Modellen hinzufügen</translation>
    </message>
    <message>
        <location line="-296"/>
        <source>Search structure</source>
        <translation>Struktursuche</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop the search after the fits running; the candidates so far are kept</source>
        <translation>Die Suche nach den laufenden Anpassungen beenden; die bisherigen Kandidaten bleiben erhalten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add the search&apos;s model to the Training dock&apos;s models, with its OSA MSE on the test part: the selected candidate (★, the least free-run MSE over the estimation part), or for an MLP the mean of it and the next best (+)</source>
        <translation>Das Modell der Suche zu den Modellen des Trainings-Docks hinzufügen, mit seinem OSA-MSE auf dem Testteil: der gewählte Kandidat (★, der kleinste MSE der freien Simulation über den Schätzteil) oder beim MLP der Mittelwert aus ihm und den nächstbesten (+)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%v of %m</source>
        <translation>%v von %m</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From the Training dock</source>
        <translation>Aus dem Training-Dock</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hold-out share</source>
        <translation>Hold-out-Anteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Algorithm, epochs, restarts, seed and the rest: the Training dock&apos;s.</source>
        <translation>Algorithmus, Epochen, Neustarts, Startwert und der Rest: wie im Training-Dock.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close the dialog; a running search is cancelled</source>
        <translation>Den Dialog schließen; eine laufende Suche wird abgebrochen</translation>
    </message>
    <message numerus="yes">
        <location line="+75"/>
        <source>%1 and %n more data set(s)</source>
        <translation>
            <numerusform>%1 und %n weiterer Datensatz</numerusform>
            <numerusform>%1 und %n weitere Datensätze</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 estimation samples (the test part&apos;s %3 are not used)</source>
        <translation>%1: %2 Abtastwerte im Schätzteil (die %3 des Testteils werden nicht verwendet)</translation>
    </message>
    <message>
        <location line="+138"/>
        <source>%1; best so far (★): %2, MPO MSE %3</source>
        <translation>%1; bisher bester (★): %2, MSE MPO %3</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Add the mean (★, +) to models</source>
        <translation>Mittelwert (★, +) zu den Modellen hinzufügen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>ny%1 nu%2 nk%3</source>
        <translation>ny%1 nu%2 nk%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>search: %1 mean of %2 %3</source>
        <translation>Suche: %1 Mittel aus %2 %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>search: %1 %2 h%3</source>
        <translation>Suche: %1 %2 h%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>search: %1 %2</source>
        <translation>Suche: %1 %2</translation>
    </message>
    <message numerus="yes">
        <location line="-193"/>
        <source>%n candidate(s)</source>
        <translation>
            <numerusform>%n Kandidat</numerusform>
            <numerusform>%n Kandidaten</numerusform>
        </translation>
    </message>
    <message>
        <location line="-121"/>
        <source>Fit every candidate on the estimation part with the Training dock&apos;s settings, side by side on the cores, and select the least free-run MSE over the estimation part</source>
        <translation>Jeden Kandidaten mit den Einstellungen des Trainings-Docks auf dem Schätzteil anpassen, parallel auf den Kernen, und den kleinsten MSE der freien Simulation über den Schätzteil wählen</translation>
    </message>
    <message>
        <location line="+98"/>
        <source>%1 of the estimation part, its last samples: the candidates stop early on it and are scored on their free run over the whole estimation part</source>
        <translation>%1 des Schätzteils, seine letzten Abtastwerte: Die Kandidaten stoppen darauf früh und werden nach ihrer freien Simulation über den ganzen Schätzteil bewertet</translation>
    </message>
    <message numerus="yes">
        <location line="+76"/>
        <source>Searching %n candidate(s)...</source>
        <translation>
            <numerusform>Suche %n Kandidat...</numerusform>
            <numerusform>Suche %n Kandidaten...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cancelling: waiting for the fits running...</source>
        <translation>Abbruch: warte auf die laufenden Anpassungen...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>ny %1 nu %2 nk %3 h %4</source>
        <translation>ny %1 nu %2 nk %3 h %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>ny %1 nu %2 nk %3</source>
        <translation>ny %1 nu %2 nk %3</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 of %2 candidates fitted, %3 s</source>
        <translation>%1 von %2 Kandidaten angepasst, %3 s</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The search ended without a model: %1</source>
        <translation>Die Suche endete ohne Modell: %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Selected (★): %1, MPO MSE %2 over the estimation part</source>
        <translation>Gewählt (★): %1, MSE MPO %2 über den Schätzteil</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>The mean of the %n best (★, +): %1, MPO MSE %2 over the estimation part (the best alone %3)</source>
        <translation>
            <numerusform>Der Mittelwert der %n besten (★, +): %1, MSE MPO %2 über den Schätzteil (der beste allein %3)</numerusform>
            <numerusform>Der Mittelwert der %n besten (★, +): %1, MSE MPO %2 über den Schätzteil (der beste allein %3)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1; %2 of %3 candidates in %4 s%5</source>
        <translation>%1; %2 von %3 Kandidaten in %4 s%5</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> (cancelled: not every candidate was fitted)</source>
        <translation> (abgebrochen: nicht jeder Kandidat wurde angepasst)</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Added &quot;%1&quot; to the Training dock&apos;s models: OSA test MSE %2</source>
        <translation>„%1“ zu den Modellen des Trainings-Docks hinzugefügt: Einschritt-Test-MSE %2</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchForm</name>
    <message>
        <location filename="../app/docks/structure_search_form.cpp" line="+36"/>
        <source>Candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest number of past outputs in the regressor</source>
        <translation>Kleinste Anzahl vergangener Ausgänge im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest number of past outputs in the regressor</source>
        <translation>Größte Anzahl vergangener Ausgänge im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest number of past inputs in the regressor</source>
        <translation>Kleinste Anzahl vergangener Eingänge im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest number of past inputs in the regressor</source>
        <translation>Größte Anzahl vergangener Eingänge im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest input delay, in samples</source>
        <translation>Kleinste Eingangsverzögerung, in Abtastschritten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest input delay, in samples</source>
        <translation>Größte Eingangsverzögerung, in Abtastschritten</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>MLP: the model handed back is the mean of this many best-scored candidates (within 10x the least score), one network of their widest lags; 1: the best candidate alone</source>
        <translation>MLP: Das zurückgegebene Modell ist der Mittelwert so vieler bestbewerteter Kandidaten (innerhalb des 10-Fachen der kleinsten Bewertung), ein Netz mit ihren größten Verzögerungen; 1: nur der beste Kandidat</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the Training dock&apos;s</source>
        <translation>die des Training-Docks</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MLP and Elman network: the hidden layer sizes to try, a list (5,10,15) or a range (5..20); empty: the Training dock&apos;s</source>
        <translation>MLP und Elman-Netz: die zu probierenden Größen der verdeckten Schicht, eine Liste (5,10,15) oder ein Bereich (5..20); leer: die des Training-Docks</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>ny (output lags)</source>
        <translation>ny (Ausgangsverzögerungen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu (input lags)</source>
        <translation>nu (Eingangsverzögerungen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nk (input delay)</source>
        <translation>nk (Totzeit)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hidden sizes</source>
        <translation>Größen der verdeckten Schicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Combine the best</source>
        <translation>Die besten kombinieren</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1: the range&apos;s start is above its end</source>
        <translation>%1: Der Anfang des Bereichs liegt über seinem Ende</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Hidden sizes: expected a list like 5,10,15 or a range like 5..20 (0 to 10000), got &quot;%1&quot;</source>
        <translation>Größen der verdeckten Schicht: erwartet wird eine Liste wie 5,10,15 oder ein Bereich wie 5..20 (0 bis 10000), nicht „%1“</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchTable</name>
    <message>
        <location filename="../app/docks/structure_search_table.cpp" line="+74"/>
        <source>(output units)²</source>
        <translation>(Ausgangseinheit)²</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hidden</source>
        <translation>Neuronen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MPO MSE</source>
        <translation>MSE MPO</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Held-out MPO MSE</source>
        <translation>Hold-out-MSE MPO</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Held-out OSA MSE</source>
        <translation>Hold-out-MSE OSA</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time
(s)</source>
        <translation>Zeit
(s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The candidate&apos;s number in the search order; ★ marks the best</source>
        <translation>Die Nummer des Kandidaten in der Suchreihenfolge; ★ markiert den besten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neurons in the hidden layer (MLP, Elman network)</source>
        <translation>Neuronen in der verdeckten Schicht (MLP, Elman-Netz)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Free-run (MPO) MSE over the whole estimation part, training and hold-out: the score, the least is selected</source>
        <translation>MSE der freien Simulation (MPO) über den ganzen Schätzteil, Training und Hold-out: die Bewertung, der kleinste wird gewählt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Free-run (MPO) MSE on the hold-out of the estimation part alone</source>
        <translation>MSE der freien Simulation (MPO) nur auf dem Hold-out des Schätzteils</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One-step-ahead (OSA) MSE on the hold-out</source>
        <translation>MSE der Einschrittprädiktion (OSA) auf dem Hold-out</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Akaike&apos;s information criterion of the one-step fit on the training part, N ln V + 2p: lower is better</source>
        <translation>Akaikes Informationskriterium der Einschritt-Anpassung auf dem Trainingsteil, N ln V + 2p: kleiner ist besser</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Akaike&apos;s final prediction error, V (N + p) / (N - p)</source>
        <translation>Akaikes Final Prediction Error, V (N + p) / (N - p)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time the candidate&apos;s fit took, in seconds</source>
        <translation>Dauer der Anpassung des Kandidaten, in Sekunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Why the candidate&apos;s fit failed, or that its free run leaves the estimation record&apos;s output range widened by its span (then it is not selected)</source>
        <translation>Warum die Anpassung des Kandidaten fehlschlug oder dass seine freie Simulation den um seine Spannweite erweiterten Ausgangsbereich des Schätzteils verlässt (dann wird er nicht gewählt)</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>diverges in free run on the estimation record: not selected</source>
        <translation>divergiert in freier Simulation auf dem Schätzteil: nicht gewählt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>its linear part has a pole outside the unit circle: it diverges outside its training data, not selected</source>
        <translation>sein linearer Teil hat einen Pol außerhalb des Einheitskreises: er divergiert außerhalb seiner Trainingsdaten, nicht gewählt</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Selected: the least free-run MSE over the estimation part</source>
        <translation>Gewählt: kleinster MSE der freien Simulation über den Schätzteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The least free-run MSE over the estimation part so far</source>
        <translation>Bisher kleinster MSE der freien Simulation über den Schätzteil</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Combined: the model is the mean of the best (★) and these (+)</source>
        <translation>Kombiniert: Das Modell ist der Mittelwert aus dem besten (★) und diesen (+)</translation>
    </message>
</context>
<context>
    <name>airmotor::TimeSeriesPlot</name>
    <message>
        <location filename="../widgets/plot/time_series_plot.cpp" line="+107"/>
        <source>Outputs</source>
        <translation>Ausgänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inputs</source>
        <translation>Eingänge</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
</context>
<context>
    <name>airmotor::TrainingDock</name>
    <message>
        <location filename="../app/docks/training_dock.cpp" line="+55"/>
        <source>No data set: open one or record one first.</source>
        <translation>Kein Datensatz: zuerst einen öffnen oder aufzeichnen.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Train</source>
        <translation>Trainieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as JSON...</source>
        <translation>Als JSON speichern...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Share of the record used for estimation; the rest is the test part</source>
        <translation>Anteil der Aufzeichnung für die Schätzung; der Rest ist der Testteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+106"/>
        <source>NARX MLP</source>
        <translation>NARX-MLP</translation>
    </message>
    <message>
        <location line="-105"/>
        <location line="+106"/>
        <source>Elman network</source>
        <translation>Elman-Netz</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Linear ARX</source>
        <translation>Lineares ARX</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+105"/>
        <source>ANFIS (first-order TSK)</source>
        <translation>ANFIS (TSK erster Ordnung)</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>ANFIS: membership functions per regressor on a grid over its range; rules = MFs^regressors (2 on 4 regressors: 16 rules)</source>
        <translation>ANFIS: Zugehörigkeitsfunktionen pro Regressor auf einem Raster über seinen Bereich; Regeln = ZF^Regressoren (2 bei 4 Regressoren: 16 Regeln)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ANFIS: the membership functions&apos; shape</source>
        <translation>ANFIS: die Form der Zugehörigkeitsfunktionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The model structure to fit to the estimation part</source>
        <translation>Die Modellstruktur, die an den Schätzteil angepasst wird</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ny: number of past outputs y(k-1) ... y(k-ny) in the regressor</source>
        <translation>ny: Anzahl vergangener Ausgänge y(k-1) ... y(k-ny) im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu: number of past inputs u(k-nk) ... u(k-nk-nu+1) in the regressor</source>
        <translation>nu: Anzahl vergangener Eingänge u(k-nk) ... u(k-nk-nu+1) im Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nk: input delay, in samples</source>
        <translation>nk: Eingangsverzögerung in Abtastschritten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neurons in the hidden (tansig) layer of the MLP or Elman network</source>
        <translation>Neuronen in der verdeckten (tansig-)Schicht des MLP oder Elman-Netzes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Maximum number of training epochs</source>
        <translation>Höchstzahl der Trainingsepochen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Seeds the random initial weights, so that a training can be repeated</source>
        <translation>Initialisiert die zufälligen Startgewichte, damit ein Training wiederholbar ist</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Linear bypass</source>
        <translation>Linearer Bypass</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Combine (ensemble)</source>
        <translation>Kombinieren (Ensemble)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Search...</source>
        <translation>Suchen...</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Trainings from different random initial weights, combined into one network (Combine) or the one whose free run fits the held-out part best kept</source>
        <translation>Trainings mit verschiedenen zufälligen Anfangsgewichten, zu einem Netz vereinigt (Kombinieren) oder das behalten, dessen freier Lauf den zurückgehaltenen Teil am besten trifft</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NARX MLP: y = ARX(regressors) + MLP(regressors), the ARX part started from the least-squares fit and the network&apos;s output weights from zero, trained together: no start is worse than the linear model</source>
        <translation>NARX-MLP: y = ARX(Regressoren) + MLP(Regressoren), der ARX-Teil beginnt mit der Kleinste-Quadrate-Lösung und die Ausgangsgewichte des Netzes mit null, beide zusammen trainiert: kein Start ist schlechter als das lineare Modell</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>NARX MLP: keep the mean of the restarts&apos; networks, one network of restarts x hidden neurons, instead of the best one (a start whose held-out free run is not finite, is over 10x the best start&apos;s, or whose linear part is unstable is left out): its result varies less from seed to seed than one network&apos;s</source>
        <translation>NARX-MLP: den Mittelwert der Netze der Neustarts behalten, ein Netz aus Neustarts x verdeckten Neuronen, statt des besten (ein Start, dessen freier Lauf auf dem zurückgehaltenen Teil nicht endlich ist, mehr als das 10-Fache des besten Starts beträgt oder dessen linearer Teil instabil ist, bleibt außen vor): sein Ergebnis schwankt von Seed zu Seed weniger als das eines einzelnen Netzes</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Share of the estimation part held out of training (its last samples): training stops when the error on it has not improved for a while and keeps the best weights, and the restarts are compared on its free run. The test part is never used. 0 = train on all of the estimation part</source>
        <translation>Anteil des Schätzteils, der vom Training zurückgehalten wird (seine letzten Abtastwerte): Das Training stoppt, wenn sich der Fehler darauf eine Weile nicht verbessert hat, und behält die besten Gewichte; die Neustarts werden an seiner freien Simulation verglichen. Der Testteil wird nie verwendet. 0 = auf dem ganzen Schätzteil trainieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Train the model on the current data set (Ctrl+T)</source>
        <translation>Das Modell auf dem aktuellen Datensatz trainieren (Ctrl+T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the training; the best weights so far are kept</source>
        <translation>Das Training stoppen; die bisher besten Gewichte bleiben erhalten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Search structure: fit every ny, nu, nk (and hidden size) in given ranges with these settings, score each on the hold-out&apos;s free run, and add the best to the models</source>
        <translation>Struktursuche: jedes ny, nu, nk (und jede verdeckte Größe) in gegebenen Bereichen mit diesen Einstellungen anpassen, jedes nach der freien Simulation auf dem Hold-out bewerten und das beste zu den Modellen hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove the selected model from the list</source>
        <translation>Das gewählte Modell aus der Liste entfernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the selected model as a JSON file</source>
        <translation>Das gewählte Modell als JSON-Datei speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levenberg-Marquardt (trainlm)</source>
        <translation>Levenberg-Marquardt (trainlm)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Levenberg-Marquardt, trust region (MINPACK)</source>
        <translation>Levenberg-Marquardt, Trust-Region (MINPACK)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bayesian regularisation (trainbr)</source>
        <translation>Bayes-Regularisierung (trainbr)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gradient descent</source>
        <translation>Gradientenabstieg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gradient descent, adaptive rate</source>
        <translation>Gradientenabstieg, adaptive Rate</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Trust region (the default): Moré&apos;s rule as MINPACK, which reaches MINPACK&apos;s minima. trainlm: mu x10 / x0.1 as MATLAB (the study&apos;s)</source>
        <translation>Vertrauensbereich (Standard): Morés Regel wie MINPACK, die MINPACKs Minima erreicht. trainlm: mu x10 / x0.1 wie MATLAB (das der Studie)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ny</source>
        <translation>ny</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nu</source>
        <translation>nu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nk</source>
        <translation>nk</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation share</source>
        <translation>Schätzanteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+172"/>
        <location line="+92"/>
        <source>the rest of the record</source>
        <translation>Rest der Aufzeichnung</translation>
    </message>
    <message>
        <location line="-262"/>
        <source>Where the test part comes from: the record after the estimation share, or a separate file</source>
        <translation>Woher der Testteil kommt: die Aufzeichnung nach dem Schätzanteil oder eine eigene Datei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File...</source>
        <translation>Datei...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Test on a separate record (CSV or MAT with the same channels and sample time); the whole data set then estimates</source>
        <translation>Auf einer eigenen Aufzeichnung testen (CSV oder MAT mit denselben Kanälen und derselben Abtastzeit); der ganze Datensatz dient dann der Schätzung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test on the rest of the record again</source>
        <translation>Wieder auf dem Rest der Aufzeichnung testen</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+10"/>
        <source>Test data</source>
        <translation>Testdaten</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Data (*.csv *.txt *.mat)</source>
        <translation>Daten (*.csv *.txt *.mat)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot use the test file</source>
        <translation>Die Testdatei ist nicht verwendbar</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The study&apos;s settings for one of its models, as airmotor paper trains it: the estimation half, the lags, neurons or membership functions, the epochs and the hold-out, from the seed below</source>
        <translation>Die Einstellungen der Studie für eines ihrer Modelle, wie airmotor paper es trainiert: die Schätzhälfte, die Verzögerungen, Neuronen oder Zugehörigkeitsfunktionen, die Epochen und der zurückgehaltene Anteil, mit dem Startwert unten</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lags</source>
        <translation>Verzögerungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hidden neurons</source>
        <translation>Verdeckte Neuronen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MFs per regressor</source>
        <translation>ZF pro Regressor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Algorithm</source>
        <translation>Algorithmus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs</source>
        <translation>Epochen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Restarts</source>
        <translation>Neustarts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run epochs</source>
        <translation>Epochen frei (MPO)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After the one-step-ahead epochs, this many more on the free-run (MPO) error, so that the model does not drift in free run (NARX MLP with ny &gt;= 1; 0 = off)</source>
        <translation>Nach den Einschritt-Epochen so viele weitere auf dem Fehler der freien Simulation (MPO), damit das Modell in freier Simulation nicht driftet (NARX-MLP mit ny &gt;= 1; 0 = aus)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hold-out share</source>
        <translation>Hold-out-Anteil</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Trained models (double-click to rename):</source>
        <translation>Trainierte Modelle (Doppelklick zum Umbenennen):</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Open or record a data set first: the others estimate with it.</source>
        <translation>Zuerst einen Datensatz öffnen oder aufzeichnen: die anderen schätzen mit ihm.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is the data set on display: it estimates already.</source>
        <translation>%1 ist der angezeigte Datensatz: er schätzt bereits.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot estimate on these data sets together: %1</source>
        <translation>Auf diesen Datensätzen kann nicht gemeinsam geschätzt werden: %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+92"/>
        <source>the rest of the records</source>
        <translation>der Rest der Aufzeichnungen</translation>
    </message>
    <message>
        <location line="-90"/>
        <location line="+40"/>
        <location line="+25"/>
        <source>%1 (%2 samples)</source>
        <translation>%1 (%2 Abtastwerte)</translation>
    </message>
    <message numerus="yes">
        <location line="-55"/>
        <source>%1 and %n more data set(s) (%2 samples in all)</source>
        <translation>
            <numerusform>%1 und %n weiterer Datensatz (%2 Abtastwerte insgesamt)</numerusform>
            <numerusform>%1 und %n weitere Datensätze (%2 Abtastwerte insgesamt)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Estimated on together, each from its own initial conditions: %1</source>
        <translation>Gemeinsam geschätzt, jeder aus seinen eigenen Anfangsbedingungen: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open or record a data set first: the test file is read with its channels.</source>
        <translation>Zuerst einen Datensatz öffnen oder aufzeichnen: die Testdatei wird mit dessen Kanälen gelesen.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Open or record a data set first.</source>
        <translation>Zuerst einen Datensatz öffnen oder aufzeichnen.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 has other channels than the data set %2: it cannot test its models.</source>
        <translation>%1 hat andere Kanäle als der Datensatz %2: damit lassen sich seine Modelle nicht testen.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: its sample time %2 s is not the data set&apos;s %3 s</source>
        <translation>%1: ihre Abtastzeit %2 s ist nicht die des Datensatzes (%3 s)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Testing on %1; the whole data set estimates.</source>
        <translation>Test auf %1; der ganze Datensatz dient der Schätzung.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Open or record a data set with inputs and an output first.</source>
        <translation>Zuerst einen Datensatz mit Eingängen und einem Ausgang öffnen oder aufzeichnen.</translation>
    </message>
    <message>
        <location line="+136"/>
        <source>normalised</source>
        <translation>normiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>output units²</source>
        <translation>Ausgangseinheiten²</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mu</source>
        <translation>mu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>step size</source>
        <translation>Schrittweite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>learning rate</source>
        <translation>Lernrate</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Training a model for each of the %1 outputs (the curve: the first)...</source>
        <translation>Ein Modell für jeden der %1 Ausgänge wird trainiert (die Kurve: der erste)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training...</source>
        <translation>Training...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Epoch %1, training MSE %2, %3 s</source>
        <translation>Epoche %1, Trainings-MSE %2, %3 s</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Training failed: %1</source>
        <translation>Training fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source> (cancelled after epoch %1)</source>
        <translation> (abgebrochen nach Epoche %1)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>; the mean of %1 starts (the epochs are the best start&apos;s)</source>
        <translation>; der Mittelwert aus %1 Starts (die Epochen sind die des besten Starts)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 %2 after %3 epochs</source>
        <translation>%1 %2 nach %3 Epochen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> (cancelled)</source>
        <translation> (abgebrochen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A model of %1 outputs, %2 s; OSA test MSE %3</source>
        <translation>Ein Modell mit %1 Ausgängen, %2 s; OSA-Test-MSE %3</translation>
    </message>
    <message>
        <location line="-5"/>
        <location filename="../app/docks/training_dock_models.cpp" line="+26"/>
        <source>%1 %2 #%3</source>
        <translation>%1 %2 #%3</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>%1 after %2 epochs (%3), %4 s; OSA test MSE %5</source>
        <translation>%1 nach %2 Epochen (%3), %4 s; Einschritt-Test-MSE %5</translation>
    </message>
    <message>
        <location filename="../app/docks/training_dock_models.cpp" line="+33"/>
        <source>No such model.</source>
        <translation>Kein solches Modell.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>A model needs a name; it stays &quot;%1&quot;.</source>
        <translation>Ein Modell braucht einen Namen; es bleibt &quot;%1&quot;.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Another model is called &quot;%1&quot;; &quot;%2&quot; keeps its name.</source>
        <translation>Ein anderes Modell heißt &quot;%1&quot;; &quot;%2&quot; behält seinen Namen.</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Save model</source>
        <translation>Modell speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Models (*.json)</source>
        <translation>Modelle (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>airmotor::TrainingPlot</name>
    <message>
        <location filename="../widgets/plot/training_plot.cpp" line="+57"/>
        <location line="+27"/>
        <source>MSE (%1)</source>
        <translation>MSE (%1)</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>normalised</source>
        <translation>normiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mu, gradient</source>
        <translation>mu, Gradient</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epoch</source>
        <translation>Epoche</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Training</source>
        <translation>Training</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation</source>
        <translation>Validierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mu</source>
        <translation>mu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gradient norm</source>
        <translation>Gradientennorm</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationDock</name>
    <message>
        <location filename="../app/docks/validation_dock.cpp" line="+30"/>
        <source>No data set yet: open or record one.</source>
        <translation>Noch kein Datensatz: einen öffnen oder aufzeichnen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load model...</source>
        <translation>Modell laden...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validate</source>
        <translation>Validieren</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Share of the record that is the estimation part; the rest is test</source>
        <translation>Anteil der Aufzeichnung, der Schätzteil ist; der Rest ist Test</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correlation tests at lags -L..L</source>
        <translation>Korrelationstests bei Verschiebungen -L..L</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Models to validate: trained ones join here; tick the ones to compare</source>
        <translation>Zu validierende Modelle: trainierte kommen hier hinzu; die zu vergleichenden ankreuzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a model saved as JSON or .fis</source>
        <translation>Ein als JSON oder .fis gespeichertes Modell hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate the ticked models on the data set (OSA and free run; Ctrl+Shift+V)</source>
        <translation>Die angekreuzten Modelle auf dem Datensatz validieren (Einschritt und freie Simulation; Ctrl+Shift+V)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lags</source>
        <translation>Verzögerungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Estimation share</source>
        <translation>Schätzanteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Models</source>
        <translation>Modelle</translation>
    </message>
    <message numerus="yes">
        <location line="+31"/>
        <source>%1 (%n sample(s))</source>
        <translation>
            <numerusform>%1 (%n Abtastwert)</numerusform>
            <numerusform>%1 (%n Abtastwerte)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+117"/>
        <source>Open or record a data set with inputs and an output first.</source>
        <translation>Zuerst einen Datensatz mit Eingängen und einem Ausgang öffnen oder aufzeichnen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Train a model or load one, and tick it.</source>
        <translation>Ein Modell trainieren oder laden und ankreuzen.</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Validating %n model(s)...</source>
        <translation>
            <numerusform>Validiere %n Modell...</numerusform>
            <numerusform>Validiere %n Modelle...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+54"/>
        <source>Validated %n model(s) on %1.</source>
        <translation>
            <numerusform>%n Modell auf %1 validiert.</numerusform>
            <numerusform>%n Modelle auf %1 validiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1: the free run DIVERGED on the %2 part (not finite, or outside the estimation output&apos;s range widened by its span): it is no prediction, and every correlation test fails.</source>
        <translation>%1: Die freie Simulation ist auf dem Teil „%2“ DIVERGIERT (nicht endlich oder außerhalb des um seine Spannweite erweiterten Ausgangsbereichs des Schätzteils): Sie ist keine Prädiktion, und jeder Korrelationstest schlägt fehl.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 is UNSTABLE: a pole of A(q) lies on or outside the unit circle (largest |pole| %2).</source>
        <translation>%1 ist INSTABIL: Ein Pol von A(q) liegt auf oder außerhalb des Einheitskreises (größter |Pol| %2).</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>estimation</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>test</source>
        <translation>Test</translation>
    </message>
    <message numerus="yes">
        <location line="-225"/>
        <source>Copied the table (%n row(s)).</source>
        <translation>
            <numerusform>Tabelle kopiert (%n Zeile).</numerusform>
            <numerusform>Tabelle kopiert (%n Zeilen).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+296"/>
        <source>Load model</source>
        <translation>Modell laden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Models (*.json *.fis)</source>
        <translation>Modelle (*.json *.fis)</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationResults</name>
    <message>
        <location filename="../app/docks/validation_results.cpp" line="+38"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ISE</source>
        <translation>ISE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SSE</source>
        <translation>SSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MSE</source>
        <translation>MSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NDEI</source>
        <translation>NDEI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit %</source>
        <translation>Fit %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>max |e|</source>
        <translation>max |e|</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Predictions</source>
        <translation>Prädiktionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Metrics</source>
        <translation>Fehlermaße</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation tests</source>
        <translation>Korrelationstests</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Horizons</source>
        <translation>Horizonte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit k samples ahead, from one step ahead to the free run</source>
        <translation>Anpassung k Schritte voraus, von einem Schritt bis zum Freilauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Static map</source>
        <translation>Statisches Kennfeld</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Prediction</source>
        <translation>Prädiktion</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tests passed</source>
        <translation>Bestandene Tests</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Errors on the output&apos;s own scale; click a header to sort</source>
        <translation>Fehler im Maßstab des Ausgangs; zum Sortieren auf eine Kopfzeile klicken</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Copy as text</source>
        <translation>Als Text kopieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Copy as CSV</source>
        <translation>Als CSV kopieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tab-separated, for a spreadsheet or a report</source>
        <translation>Tabulatorgetrennt, für eine Tabellenkalkulation oder einen Bericht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comma-separated values</source>
        <translation>Kommagetrennte Werte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as CSV...</source>
        <translation>Als CSV speichern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the table to a CSV file</source>
        <translation>Die Tabelle in eine CSV-Datei schreiben</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>OSA residual, estimation part</source>
        <translation>Einschritt-Residuen, Schätzteil</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>OSA residual, test part</source>
        <translation>Einschritt-Residuen, Testteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run residual, estimation part</source>
        <translation>Residuen der freien Simulation, Schätzteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run residual, test part</source>
        <translation>Residuen der freien Simulation, Testteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whose residuals the tests show</source>
        <translation>Wessen Residuen die Tests zeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Which residual the tests show</source>
        <translation>Welche Residuen die Tests zeigen</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1, test part</source>
        <translation>%1, Testteil</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1, estimation part</source>
        <translation>%1, Schätzteil</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Fit k samples ahead (1 = one step ahead)</source>
        <translation>Anpassung k Schritte voraus (1 = ein Schritt voraus)</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+12"/>
        <source>y&apos;s unit</source>
        <translation>Einheit von y</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Errors on each output&apos;s own scale (%1): IAE in its unit·s, ITAE in its unit·s², ISE in its unit²·s, SSE and MSE in its unit², RMSE and max |e| in its unit; NDEI, fit % and R² have no unit. Tests passed: of the five correlation tests at the 95 % level.</source>
        <translation>Fehler auf der eigenen Skala jedes Ausgangs (%1): IAE in seiner Einheit·s, ITAE in seiner Einheit·s², ISE in seiner Einheit²·s, SSE und MSE in seiner Einheit², RMSE und max |e| in seiner Einheit; NDEI, Fit % und R² haben keine Einheit. Bestandene Tests: von den fünf Korrelationstests auf dem 95-%-Niveau.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Errors on the output&apos;s scale: IAE in %1·s, ITAE in %1·s², ISE in (%1)²·s, SSE and MSE in (%1)², RMSE and max |e| in %1; NDEI, fit % and R² have no unit. Tests passed: of the five correlation tests at the 95 % level.</source>
        <translation>Fehler im Maßstab des Ausgangs: IAE in %1·s, ITAE in %1·s², ISE in (%1)²·s, SSE und MSE in (%1)², RMSE und max |e| in %1; NDEI, Fit % und R² sind einheitenlos. Bestandene Tests: von den fünf Korrelationstests auf dem 95-%-Niveau.</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+1"/>
        <source>estimation</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+2"/>
        <location line="+82"/>
        <source>OSA</source>
        <translation>Einschritt</translation>
    </message>
    <message>
        <location line="-83"/>
        <location line="+2"/>
        <location line="+81"/>
        <source>MPO</source>
        <translation>Frei (MPO)</translation>
    </message>
    <message>
        <location line="-82"/>
        <location line="+1"/>
        <source>test</source>
        <translation>Test</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>diverged</source>
        <translation>divergiert</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>not computed</source>
        <translation>nicht berechnet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 of 5</source>
        <translation>%1 von 5</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>measured %1</source>
        <translation>gemessen %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>, test fit %1 %</source>
        <translation>, Testgüte %1 %</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>One-step-ahead prediction (OSA)</source>
        <translation>Einschrittprädiktion (OSA)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Free-run prediction (MPO)</source>
        <translation>Freie Simulation (MPO)</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationStaticMap</name>
    <message>
        <location filename="../app/docks/validation_static_map.cpp" line="+133"/>
        <source>The model whose static map is swept beside the plant&apos;s</source>
        <translation>Das Modell, dessen statisches Kennfeld neben dem der Strecke durchfahren wird</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Steady output against constant input: solid with circles while the input rises, dashed with triangles while it falls. Double-click to fit; right-click to export.</source>
        <translation>Stationärer Ausgang über konstantem Eingang: durchgezogen mit Kreisen, solange der Eingang steigt, gestrichelt mit Dreiecken, solange er fällt. Doppelklick zum Einpassen der Ansicht; Rechtsklick zum Exportieren.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Where the model&apos;s steady output is furthest from the plant&apos;s: a model identified from a few input levels can be far off between them, where a controller works</source>
        <translation>Wo der stationäre Ausgang des Modells am weitesten von dem der Strecke abweicht: Ein aus wenigen Eingangsstufen identifiziertes Modell kann zwischen ihnen weit danebenliegen, also dort, wo ein Regler arbeitet</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>Open or record a data set with an input and an output to see a model&apos;s static map beside the plant&apos;s.</source>
        <translation>Einen Datensatz mit einem Eingang und einem Ausgang öffnen oder aufzeichnen, um das statische Kennfeld eines Modells neben dem der Strecke zu sehen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Train or load a model to see its static map.</source>
        <translation>Ein Modell trainieren oder laden, um sein statisches Kennfeld zu sehen.</translation>
    </message>
    <message numerus="yes">
        <location line="+25"/>
        <source>Sweeping %1 over %n level(s) up and down...</source>
        <translation>
            <numerusform>Durchfahre %1 über %n Stufe auf- und abwärts...</numerusform>
            <numerusform>Durchfahre %1 über %n Stufen auf- und abwärts...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+35"/>
        <source>No static map of %1: %2</source>
        <translation>Kein statisches Kennfeld von %1: %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Constant input %1</source>
        <translation>Konstanter Eingang %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Constant input</source>
        <translation>Konstanter Eingang</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady output %1</source>
        <translation>Stationärer Ausgang %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady output</source>
        <translation>Stationärer Ausgang</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>model %1</source>
        <translation>Modell %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>plant %1</source>
        <translation>Strecke %1</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>%1 run as a plant over its training input range, %2 .. %3 %4: %n level(s) up and down, each held %5 s, the output averaged over its last %6 s.</source>
        <translation>
            <numerusform>%1 als Strecke über seinen Eingangsbereich aus dem Training, %2 .. %3 %4, betrieben: %n Stufe auf- und abwärts, je %5 s gehalten, der Ausgang jeweils über die letzten %6 s gemittelt.</numerusform>
            <numerusform>%1 als Strecke über seinen Eingangsbereich aus dem Training, %2 .. %3 %4, betrieben: %n Stufen auf- und abwärts, je %5 s gehalten, der Ausgang jeweils über die letzten %6 s gemittelt.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Plant map: the simulator %1, opened afresh (seed %2) at the data set&apos;s sample time, %3 s, and swept over the same levels.</source>
        <translation>Kennfeld der Strecke: der Simulator %1, neu geöffnet (Seed %2) mit der Abtastzeit des Datensatzes, %3 s, und über dieselben Stufen durchfahren.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No plant map: the simulator %1 could not be swept: %2</source>
        <translation>Kein Kennfeld der Strecke: Der Simulator %1 konnte nicht durchfahren werden: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No plant map: the data set came from &apos;%1&apos;, which is no simulator preset (%2); only the simulator&apos;s static map can be swept here.</source>
        <translation>Kein Kennfeld der Strecke: Der Datensatz stammt von „%1“, keiner Simulator-Voreinstellung (%2); hier kann nur das statische Kennfeld des Simulators durchfahren werden.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No plant map: the data set does not say which plant it came from (its metadata has no &apos;plant&apos;; a CSV file from elsewhere, say), so there is no plant to sweep beside the model.</source>
        <translation>Kein Kennfeld der Strecke: Der Datensatz gibt nicht an, von welcher Strecke er stammt (seine Metadaten enthalten kein &apos;plant&apos;, etwa bei einer CSV-Datei von anderswo), daher gibt es keine Strecke, die neben dem Modell durchfahren werden könnte.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Largest |model − plant| difference: %1 %2, at u = %3 %4 on the %5 sweep (model %6, plant %7).</source>
        <translation>Größte Abweichung |Modell − Strecke|: %1 %2, bei u = %3 %4 im %5 Durchlauf (Modell %6, Strecke %7).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rising</source>
        <translation>steigenden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>falling</source>
        <translation>fallenden</translation>
    </message>
</context>
</TS>

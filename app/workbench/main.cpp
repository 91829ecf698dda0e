// airmotor-workbench: the desktop workbench. All the work is in airmotor_workbench_lib.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include <QDockWidget>

#include "control/tuning.h"
#include "dialogs/static_map_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/exercise_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/stop_signals.h"
#include "workbench/language.h"
#include "workbench/main_window.h"

namespace {

// Qt aborts when no display can be opened; say what to do instead.
bool displayAvailable() {
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
  };
  return set("DISPLAY") || set("WAYLAND_DISPLAY") || set("QT_QPA_PLATFORM");
}

}  // namespace

int main(int argc, char** argv) {
  if (!displayAvailable()) {
    std::fprintf(stderr,
                 "airmotor-workbench: no display (DISPLAY and WAYLAND_DISPLAY are not set).\n"
                 "Run it in a virtual X display:  xvfb-run -a -s '-screen 0 1600x1000x24' %s\n"
                 "or without any window system:  QT_QPA_PLATFORM=offscreen %s\n",
                 argv[0], argv[0]);
    return 1;
  }
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("AirMotorWorkbench"));
  QApplication::setApplicationName(QStringLiteral("workbench"));
  QApplication::setApplicationDisplayName(QStringLiteral("Air Motor Workbench"));
  QApplication::setApplicationVersion(QStringLiteral(AIRMOTOR_VERSION));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/airmotor.svg")));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("Identification, simulation and PI control of a pneumatic air motor."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      QStringLiteral("file"),
      QStringLiteral("A project (.airmotor) or a data set (CSV or MAT) to open (the import dialog "
                     "opens unless --u, --y or --t choose the columns)."));
  const QCommandLineOption inputs(QStringLiteral("u"),
                                  QStringLiteral("Input columns, comma-separated."),
                                  QStringLiteral("COLS"));
  const QCommandLineOption outputs(QStringLiteral("y"),
                                   QStringLiteral("Output columns, comma-separated."),
                                   QStringLiteral("COLS"));
  const QCommandLineOption time(QStringLiteral("t"), QStringLiteral("Time column."),
                                QStringLiteral("COL"));
  const QCommandLineOption designer(QStringLiteral("excitation-designer"),
                                    QStringLiteral("Open the excitation designer at start."));
  const QCommandLineOption staticMap(QStringLiteral("static-map"),
                                     QStringLiteral("Open the static map tool and run a sweep."));
  const QCommandLineOption acquire(QStringLiteral("acquire"),
                                   QStringLiteral("Start an acquisition on the simulated air motor "
                                                  "(Acquisition dock settings)."));
  const QCommandLineOption realtime(QStringLiteral("realtime"),
                                    QStringLiteral("With --acquire: pace the run in real time."));
  const QCommandLineOption backend(
      QStringLiteral("backend"),
      QStringLiteral("With --acquire: record from the rig at URI (modbus-tcp://HOST:PORT, "
                     "firmata:///dev/ttyACM0) with the virtual rig's profile for its scheme, "
                     "instead of the simulated air motor; with --control (without --acquire): "
                     "run the PI steps on it."),
      QStringLiteral("URI"));
  const QCommandLineOption rigProfile(
      QStringLiteral("rig"),
      QStringLiteral("With --backend: the rig profile (JSON, docs/hardware.md) to use instead of "
                     "the virtual rig's, as airmotor acquire --rig (e.g. "
                     "resources/rigs/arduino-uno.json for a Uno with StandardFirmata)."),
      QStringLiteral("FILE"));
  const QCommandLineOption train(QStringLiteral("train"),
                                 QStringLiteral("Train a model (Training dock settings) on the "
                                                "data set once it is loaded."));
  const QCommandLineOption validate(
      QStringLiteral("validate"),
      QStringLiteral("With --train: validate the model once trained (Validation dock) and show "
                     "TAB (predictions, metrics, correlations, horizons or static-map)."),
      QStringLiteral("TAB"));
  const QCommandLineOption trainModel(
      QStringLiteral("train-model"),
      QStringLiteral("With --train: the model to train (mlp, elman, arx or anfis); an ANFIS "
                     "then opens in the ANFIS dock."),
      QStringLiteral("KIND"));
  const QCommandLineOption control(
      QStringLiteral("control"),
      QStringLiteral("Open the Control dock and run a limited PI step without and then with "
                     "anti-windup (clamp), overlaid: with --train on the trained model (the "
                     "study's scenario: Kp -0.5, Ki -3, 200 rev/min, its 33 % limit in counts, "
                     "-716:-650), else on the simulated air motor (sim:low) with the dock's "
                     "settings."));
  const QCommandLineOption tune(
      QStringLiteral("tune"),
      QStringLiteral("Open the Control dock on the simulated air motor (its settings) and "
                     "suggest PI gains by METHOD (simc or itae), previewed before they are "
                     "applied."),
      QStringLiteral("METHOD"));
  const QCommandLineOption presentation(
      QStringLiteral("presentation"),
      QStringLiteral("Start in presentation mode (View > Presentation mode: larger type and "
                     "wider plot lines, for a projector)."));
  const QCommandLineOption language(
      QStringLiteral("language"),
      QStringLiteral("The interface language for this run: en, de or zh_CN (default: the one "
                     "chosen in Tools > Settings, else the system's)."),
      QStringLiteral("LANG"));
  const QCommandLineOption exerciseFile(
      QStringLiteral("exercise"),
      QStringLiteral("Open a lab exercise (File > Open exercise) for the student --student ID."),
      QStringLiteral("FILE"));
  const QCommandLineOption student(QStringLiteral("student"),
                                   QStringLiteral("With --exercise: the student's ID."),
                                   QStringLiteral("ID"));
  const QCommandLineOption checkExercise(
      QStringLiteral("check-exercise"),
      QStringLiteral("Check every task of the project's exercise once it is open (Exercise "
                     "dock)."));
  parser.addOptions({inputs, outputs, time, designer, staticMap, acquire, realtime, backend,
                     rigProfile, train, validate, trainModel, control, tune, presentation, language,
                     exerciseFile, student, checkExercise});
  parser.process(app);

  // The translators go in before any window exists, so every tr() sees them.
  const QString code =
      parser.isSet(language) ? parser.value(language) : airmotor::kLanguagePreference.get();
  if (!code.isEmpty() && !airmotor::availableLanguages().contains(code)) {
    std::fprintf(stderr, "airmotor-workbench: --language: expected en, de or zh_CN\n");
    return 2;
  }
  airmotor::installTranslators(code);

  // SIGINT, SIGTERM, SIGHUP (a shutdown, a closed terminal) close the window as File > Quit
  // does: every run stops after its current sample with the actuator at its safe value, what was
  // recorded is on disk, unsaved work is kept for the next start. Declared before the window, so
  // that a second signal during the safe stop is taken too.
  airmotor::StopSignals stopSignals([&app](int signal) {
    QMetaObject::invokeMethod(
        &app,
        [signal] {
          std::fprintf(stderr,
                       "airmotor-workbench: %s: stopping every run with the actuator at its safe "
                       "value, then quitting\n",
                       airmotor::stopSignalName(signal).c_str());
          for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* window = qobject_cast<airmotor::MainWindow*>(top))
              window->closeKeepingUnsavedWork();  // no one is there to answer a question
          QApplication::closeAllWindows();
          QApplication::exit(128 + signal);
        },
        Qt::QueuedConnection);
  });
  airmotor::MainWindow window;
  window.show();
  if (parser.isSet(train)) {
    if (parser.isSet(trainModel)) {
      const std::optional<airmotor::ModelKind> kind =
          airmotor::parseModelKind(parser.value(trainModel).toStdString());
      if (!kind) {
        std::fprintf(stderr,
                     "airmotor-workbench: --train-model: expected mlp, elman, arx or anfis\n");
        return 2;
      }
      window.trainingDock()->setModelKind(*kind);
      if (*kind == airmotor::ModelKind::Anfis) {
        QObject::connect(window.trainingDock(), &airmotor::TrainingDock::trainingFinished, &window,
                         [&window](bool ok) {
                           if (ok) window.dock(QStringLiteral("AnfisDock"))->raise();
                         });
      }
    }
    QObject::connect(&window, &airmotor::MainWindow::dataLoaded, &window, [&window] {
      window.dock(QStringLiteral("TrainingDock"))->raise();
      window.trainingDock()->train();
    });
  }
  if (parser.isSet(validate)) {
    const QString tab = parser.value(validate);
    QObject::connect(window.trainingDock(), &airmotor::TrainingDock::trainingFinished, &window,
                     [&window, tab](bool ok) {
                       if (!ok) return;
                       window.dock(QStringLiteral("ValidationDock"))->raise();
                       window.validationDock()->showTab(tab);
                       window.validationDock()->validate();
                     });
  }
  if (parser.isSet(control)) {
    // Two runs as fast as they compute: without anti-windup, then with clamping.
    const auto compare = [&window] {
      airmotor::ControlDock* dock = window.controlDock();
      window.dock(QStringLiteral("ControlDock"))->show();
      window.dock(QStringLiteral("ControlDock"))->raise();
      dock->setPaced(false);
      dock->setAntiWindup(airmotor::AntiWindup::None);
      auto runs = std::make_shared<int>(0);
      auto connection = std::make_shared<QMetaObject::Connection>();
      *connection = QObject::connect(dock, &airmotor::ControlDock::runFinished, dock,
                                     [dock, runs, connection](int index) {
                                       if (index < 0 || ++*runs == 2) {
                                         QObject::disconnect(*connection);
                                         return;
                                       }
                                       dock->setAntiWindup(airmotor::AntiWindup::Clamp);
                                       dock->start();
                                     });
      dock->start();
    };
    if (parser.isSet(train)) {
      QObject::connect(window.trainingDock(), &airmotor::TrainingDock::trainingFinished, &window,
                       [&window, compare](bool ok) {
                         if (!ok || window.trainingDock()->models().empty()) return;
                         // The study's scenario on its test bed (docs/control.md): its 33 %
                         // limit in counts (of the -850 .. -650 travel from rest at -650), since a
                         // model of a recorded plant has that plant's actuator (issue 19).
                         airmotor::ControlDock* dock = window.controlDock();
                         dock->setPlant(window.trainingDock()->models().back().name);
                         dock->setGains(-0.5, -3.0);
                         dock->setSetpoint(200.0);
                         dock->setLimit(QStringLiteral("-716:-650"));
                         dock->setDuration(20.0);
                         compare();
                       });
    } else if (parser.isSet(backend) && !parser.isSet(acquire)) {
      // On the rig: the Control dock's Hardware... choice connected first, then the runs.
      airmotor::ControlDock* dock = window.controlDock();
      dock->setPlant(airmotor::ControlDock::hardwareKey());
      airmotor::HardwarePanel* rig = dock->hardwarePanel();
      if (parser.isSet(rigProfile)) rig->setProfileFile(parser.value(rigProfile));
      rig->setUri(parser.value(backend));
      auto connection = std::make_shared<QMetaObject::Connection>();
      *connection = QObject::connect(rig, &airmotor::HardwarePanel::stateChanged, dock,
                                     [compare, connection](airmotor::HardwarePanel::State state) {
                                       if (state == airmotor::HardwarePanel::State::Connecting)
                                         return;
                                       QObject::disconnect(*connection);
                                       if (state == airmotor::HardwarePanel::State::Connected)
                                         compare();
                                     });
      QTimer::singleShot(0, rig, [rig] { rig->connectRig(); });
    } else {
      QTimer::singleShot(0, &window, compare);
    }
  }
  if (parser.isSet(presentation)) window.setPresentationMode(true);
  if (parser.isSet(tune)) {
    const std::optional<airmotor::TuningMethod> method =
        airmotor::parseTuningMethod(parser.value(tune).toStdString());
    if (!method) {
      std::fprintf(stderr, "--tune: expected simc or itae, not %s\n",
                   qPrintable(parser.value(tune)));
      return 2;
    }
    QTimer::singleShot(0, &window, [&window, method] {
      window.dock(QStringLiteral("ControlDock"))->show();
      window.dock(QStringLiteral("ControlDock"))->raise();
      window.controlDock()->suggestGains(*method);
    });
  }
  if (parser.isSet(exerciseFile)) {
    const QString path = parser.value(exerciseFile), id = parser.value(student);
    QTimer::singleShot(0, &window, [&window, path, id] { window.openExercise(path, id); });
  }
  if (parser.isSet(checkExercise)) {
    // Every task in turn, each once the one before has been checked.
    const auto next = std::make_shared<int>(0);
    const auto checkAll = [&window, next] {
      airmotor::ExerciseDock* dock = window.exerciseDock();
      if (!dock->hasExercise()) return;
      window.dock(QStringLiteral("ExerciseDock"))->show();
      window.dock(QStringLiteral("ExerciseDock"))->raise();
      QObject::connect(dock, &airmotor::ExerciseDock::checked, dock,
                       [dock, next] { dock->check(++*next); });
      dock->check(0);
    };
    QObject::connect(&window, &airmotor::MainWindow::projectOpened, &window, checkAll);
  }
  const QString file =
      parser.positionalArguments().isEmpty() ? QString() : parser.positionalArguments().first();
  if (file.endsWith(QStringLiteral(".airmotor"))) {
    window.openProject(file);
  } else {
    // Work left unsaved by the last session (closed without saving, or a crash).
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  }
  if (!file.isEmpty() && !file.endsWith(QStringLiteral(".airmotor"))) {
    const QString path = file;
    if (parser.isSet(inputs) || parser.isSet(outputs) || parser.isSet(time)) {
      airmotor::CsvReadOptions options;
      const auto names = [&parser](const QCommandLineOption& o, const char* fallback) {
        std::vector<std::string> list;
        const QString v = parser.isSet(o) ? parser.value(o) : QString::fromLatin1(fallback);
        for (const QString& name : v.split(QLatin1Char(','), Qt::SkipEmptyParts))
          list.push_back(name.trimmed().toStdString());
        return list;
      };
      options.inputColumns = names(inputs, "u");
      options.outputColumns = names(outputs, "y");
      options.timeColumn = parser.value(time).toStdString();
      window.loadData(path, options);
    } else {
      QTimer::singleShot(0, &window, [&window, path] { window.openDataFile(path); });
    }
  }
  if (parser.isSet(designer))
    QTimer::singleShot(0, &window, [&window] { window.showExcitationDesigner(); });
  if (parser.isSet(staticMap)) {
    QTimer::singleShot(0, &window, [&window] {
      window.showStaticMap();
      window.staticMapDialog()->run();
    });
  }
  if (parser.isSet(acquire)) {
    airmotor::AcquisitionDock* dock = window.acquisitionDock();
    if (parser.isSet(realtime)) dock->setTiming(0.055, 60.0, true);
    if (parser.isSet(backend)) {
      // Connect first (the dock's Connect button), then start once the rig answered.
      dock->setPlant(airmotor::AcquisitionDock::hardwareSpec());
      airmotor::HardwarePanel* rig = dock->hardwarePanel();
      if (parser.isSet(rigProfile)) rig->setProfileFile(parser.value(rigProfile));
      rig->setUri(parser.value(backend));
      auto connection = std::make_shared<QMetaObject::Connection>();
      *connection = QObject::connect(rig, &airmotor::HardwarePanel::stateChanged, dock,
                                     [dock, connection](airmotor::HardwarePanel::State state) {
                                       if (state == airmotor::HardwarePanel::State::Connecting)
                                         return;
                                       QObject::disconnect(*connection);
                                       if (state == airmotor::HardwarePanel::State::Connected)
                                         dock->start();
                                     });
      QTimer::singleShot(0, rig, [rig] { rig->connectRig(); });
    } else {
      QTimer::singleShot(0, &window, [dock] { dock->start(); });
    }
  }
  return app.exec();
}

// airmotor-workbench: the desktop workbench. All the work is in airmotor_workbench_lib.
#include <QApplication>
#include <cstdio>
#include <cstdlib>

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
  airmotor::MainWindow window;
  window.show();
  return app.exec();
}

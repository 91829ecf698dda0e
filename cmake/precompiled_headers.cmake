# Precompiled headers. Parsing Qt's and Eigen's headers is most of what a translation unit of ours
# costs to compile (QtTest 1.5 s, QtWidgets with QCustomPlot 3-4 s, against a few tenths for the
# code itself), and every test is its own executable: so every library and every test group
# parses them once, into a precompiled header, instead of once per file.
#
# GCC uses a precompiled header only where the macros it tested are defined the same way, and
# QtTest tests QT_GUI_LIB, QT_WIDGETS_LIB, QT_NETWORK_LIB and QT_TESTCASE_BUILDDIR (the test's
# folder): so a header with QtTest in it serves only tests of one folder that link the same
# libraries (airmotor_test_pch). -Winvalid-pch (set by CMake) reports a header that could not be
# used; the file is then compiled without it.
option(AIRMOTOR_PCH "Use precompiled headers" ON)

set(airmotor_pch_std <algorithm> <cmath> <functional> <memory> <optional> <string> <utility>
                     <vector>)
set(airmotor_pch_eigen <Eigen/Core> <Eigen/Dense>)
set(airmotor_pch_qtcore <QByteArray> <QFile> <QJsonArray> <QJsonDocument> <QJsonObject> <QObject>
                        <QString> <QStringList>)
# The widgets most of our windows use. Not QCustomPlot: qcustomplot.h includes QtPrintSupport,
# and with it all of QtGui and QtWidgets, a 400 MB header that costs more to load (about 2 s) than
# the 40 of 49 app and widgets files that do not include it spend parsing what they use.
set(airmotor_pch_qtwidgets <QApplication> <QCheckBox> <QComboBox> <QDialog> <QDoubleSpinBox>
                           <QFileDialog> <QFormLayout> <QGridLayout> <QGroupBox> <QHBoxLayout>
                           <QHeaderView> <QLabel> <QLineEdit> <QListWidget> <QMessageBox>
                           <QPushButton> <QSpinBox> <QTabWidget> <QTableWidget> <QTimer>
                           <QVBoxLayout> <QWidget>)
# For the plots (widgets/plot and its tests), which all include QCustomPlot.
set(airmotor_pch_plots ${airmotor_pch_qtwidgets} <qcustomplot.h>)

# airmotor_pch(TARGET HEADERS...): TARGET's own precompiled header of the given header lists.
function(airmotor_pch target)
  if(AIRMOTOR_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# airmotor_test_pch(TEST LIB): TEST's precompiled header. A test of a library with Qt reuses that
# library's own header: the test's extra macros (QT_TESTLIB_LIB, QT_TESTCASE_BUILDDIR, ...) appear
# only in QtTest's headers, which are not in it, so GCC takes it, and QtTest costs each test about
# 0.5 s to parse, against 12-26 s for a header of the test's own. The tests of airmotor_core,
# which has no Qt, share one header with QtTest and QtCore per folder (made on first use).
function(airmotor_test_pch test lib)
  if(NOT AIRMOTOR_PCH)
    return()
  endif()
  if(NOT lib STREQUAL "airmotor_core")
    # The library's private Qt modules too (airmotor_io's Qt6::Sql, ...): their QT_*_LIB macros
    # are in its header's state. The test links them anyway, through the static library.
    get_target_property(libraries ${lib} LINK_LIBRARIES)
    list(FILTER libraries INCLUDE REGEX "^Qt6::")
    target_link_libraries(${test} PRIVATE ${libraries})
    target_precompile_headers(${test} REUSE_FROM ${lib})
    return()
  endif()
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  string(MAKE_C_IDENTIFIER "airmotor_pch_${folder}_${lib}" owner)
  if(NOT TARGET ${owner})
    set(anchor "${CMAKE_CURRENT_BINARY_DIR}/${owner}.cpp")
    if(NOT EXISTS "${anchor}")
      file(WRITE "${anchor}" "// The owner of a precompiled header shared by tests (cmake/precompiled_headers.cmake).\nint main() { return 0; }\n")
    endif()
    add_executable(${owner} EXCLUDE_FROM_ALL "${anchor}")
    set_target_properties(${owner} PROPERTIES AIRMOTOR_TEST_CODE ON)
    target_link_libraries(${owner} PRIVATE ${lib} Qt6::Test airmotor_warnings)
    get_target_property(definitions ${test} COMPILE_DEFINITIONS)
    target_compile_definitions(${owner} PRIVATE ${definitions})
    target_precompile_headers(${owner} PRIVATE <QTest> ${airmotor_pch_qtcore} ${airmotor_pch_eigen}
                                               ${airmotor_pch_std})
  endif()
  target_precompile_headers(${test} REUSE_FROM ${owner})
endfunction()

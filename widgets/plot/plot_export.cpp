#include "plot/plot_export.h"

#include <qcustomplot.h>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSvgGenerator>

namespace airmotor {
namespace {

Status exportSvg(QCustomPlot* plot, const QString& path, int width, int height) {
  QSvgGenerator generator;
  generator.setFileName(path);
  generator.setSize(QSize(width, height));
  generator.setViewBox(QRect(0, 0, width, height));
  generator.setTitle(plot->windowTitle());
  generator.setDescription(QStringLiteral("Air Motor Workbench plot"));
  QCPPainter painter;
  if (!painter.begin(&generator))
    return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  plot->toPainter(&painter, width, height);
  painter.end();
  if (!QFileInfo(path).isFile() || QFileInfo(path).size() == 0)
    return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  return {};
}

}  // namespace

Status exportPlot(QCustomPlot* plot, const QString& path, int width, int height) {
  if (width <= 0) width = plot->width();
  if (height <= 0) height = plot->height();
  const QString suffix = QFileInfo(path).suffix().toLower();
  bool written = false;
  if (suffix == QLatin1String("png")) {
    written = plot->savePng(path, width, height);
  } else if (suffix == QLatin1String("pdf")) {
    written = plot->savePdf(path, width, height);
  } else if (suffix == QLatin1String("svg")) {
    return exportSvg(plot, path, width, height);
  } else {
    return Error{QStringLiteral("%1: unknown export format '%2' (use .png, .pdf or .svg)")
                     .arg(path, suffix)
                     .toStdString()};
  }
  if (!written) return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  return {};
}

QString exportPlotInteractively(QCustomPlot* plot, const QString& suffix, QWidget* parent) {
  const QString filter = QObject::tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix);
  QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Export plot"),
                                              QStringLiteral("plot.%1").arg(suffix), filter);
  if (path.isEmpty()) return {};
  if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
  if (Status s = exportPlot(plot, path); !s) {
    QMessageBox::warning(parent, QObject::tr("Export failed"), QString::fromStdString(s.message()));
    return {};
  }
  return path;
}

void addExportActions(QMenu& menu, QCustomPlot* plot, QWidget* parent) {
  for (const char* suffix : {"png", "pdf", "svg"}) {
    const QString s = QString::fromLatin1(suffix);
    menu.addAction(QObject::tr("Export as %1...").arg(s.toUpper()), parent,
                   [plot, s, parent] { exportPlotInteractively(plot, s, parent); });
  }
}

}  // namespace airmotor

#include "plot/plot_export.h"

#include <qcustomplot.h>
#include <QApplication>
#include <QBuffer>
#include <QClipboard>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSpinBox>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>

#include "settings/preference.h"

namespace airmotor {
namespace {

const Preference<QSize> kExportSize{QStringLiteral("PlotExport/size")};
const Preference<double> kExportDpi{QStringLiteral("PlotExport/dpi"), 150.0};
const Preference<QString> kExportFormat{QStringLiteral("PlotExport/format"), QStringLiteral("png")};
const Preference<QString> kExportDirectory{QStringLiteral("PlotExport/directory")};

// The resolution QCustomPlot measures text at: QFontMetrics(font) without a device uses the
// default resolution, which is what a fresh image reports. Every output device is set to it, so
// that a font is as large on the device as the layout assumed; the painter's scale alone maps
// the layout's logical pixels (1/96 inch) onto the device. An image that records its final dpi
// before it is painted draws every text dpi / 96 times too large for its box (issue 23: cut axis
// titles and legends at 150 dpi).
int layoutDpi() {
  static const int dpi = QImage(1, 1, QImage::Format_ARGB32).logicalDpiX();
  return dpi;
}

Error cannotWrite(const QString& path) {
  return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
}

std::optional<Error> checkResolution(const QString& path, double dpi) {
  if (dpi >= 24.0 && dpi <= 2400.0) return std::nullopt;
  return Error{QStringLiteral("%1: a resolution of %2 dpi is outside 24..2400")
                   .arg(path)
                   .arg(dpi)
                   .toStdString()};
}

// Paints the figure on an active painter whose device has layoutDpi(), scaled by `scale`
// device units per logical pixel.
void paintScaled(QCPPainter& painter, const FigurePainter& paint, QSize size, double scale,
                 bool vector) {
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setMode(QCPPainter::pmNoCaching);
  if (vector) painter.setMode(QCPPainter::pmVectorized);
  // Lines keep their width in logical pixels when scaled up (as QCustomPlot::toPixmap does);
  // scaled down they stay cosmetic, so that none disappears.
  if (scale > 1.0) painter.setMode(QCPPainter::pmNonCosmetic);
  painter.scale(scale, scale);
  paint(painter, size);
}

Status writePdf(const FigurePainter& paint, const QString& path, QSize size, const QString& title) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return cannotWrite(path);
  {
    QPdfWriter writer(&file);
    writer.setCreator(QStringLiteral("Air Motor Workbench"));
    writer.setTitle(title);
    // One point per logical pixel; the device at the layout's resolution.
    writer.setPageSize(QPageSize(QSizeF(size), QPageSize::Point, QString(), QPageSize::ExactMatch));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(layoutDpi());
    QCPPainter painter;
    if (!painter.begin(&writer)) return cannotWrite(path);
    painter.fillRect(
        QRectF(0, 0, size.width() * layoutDpi() / 72.0, size.height() * layoutDpi() / 72.0),
        Qt::white);
    paintScaled(painter, paint, size, layoutDpi() / 72.0, true);
    if (!painter.end()) return cannotWrite(path);
  }
  if (!file.commit()) return cannotWrite(path);
  return {};
}

}  // namespace

FigurePainter plotPainter(QCustomPlot* plot) {
  return [plot](QCPPainter& painter, QSize size) {
    plot->toPainter(&painter, size.width(), size.height());
  };
}

QImage figureImage(const FigurePainter& paint, QSize size, double dpi) {
  const double scale = dpi / 96.0;
  QImage image(int(std::lround(size.width() * scale)), int(std::lround(size.height() * scale)),
               QImage::Format_ARGB32);
  if (image.isNull()) return image;
  image.fill(Qt::white);
  const int layoutDotsPerMeter = int(std::lround(layoutDpi() / 0.0254));
  image.setDotsPerMeterX(layoutDotsPerMeter);
  image.setDotsPerMeterY(layoutDotsPerMeter);
  {
    QCPPainter painter(&image);
    paintScaled(painter, paint, size, scale, false);
  }
  // The resolution the file records, set only now that the text is drawn.
  const int dotsPerMeter = int(std::lround(dpi / 0.0254));
  image.setDotsPerMeterX(dotsPerMeter);
  image.setDotsPerMeterY(dotsPerMeter);
  return image;
}

QByteArray figureSvg(const FigurePainter& paint, QSize size, const QString& title) {
  QByteArray svg;
  QBuffer buffer(&svg);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator generator;
  generator.setOutputDevice(&buffer);
  generator.setResolution(layoutDpi());
  generator.setSize(size);
  generator.setViewBox(QRect(QPoint(0, 0), size));
  generator.setTitle(title);
  generator.setDescription(QStringLiteral("Air Motor Workbench plot"));
  QCPPainter painter;
  if (!painter.begin(&generator)) return {};
  paintScaled(painter, paint, size, 1.0, true);
  painter.end();
  return svg;
}

Status exportFigure(const FigurePainter& paint, const QString& path, QSize size, double dpi,
                    const QString& title) {
  if (std::optional<Error> e = checkResolution(path, dpi)) return *e;
  if (size.isEmpty())
    return Error{QStringLiteral("%1: an empty figure (%2 x %3 pixels)")
                     .arg(path)
                     .arg(size.width())
                     .arg(size.height())
                     .toStdString()};
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("png")) {
    const QImage image = figureImage(paint, size, dpi);
    QSaveFile file(path);
    if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") ||
        !file.commit())
      return cannotWrite(path);
    return {};
  }
  if (suffix == QLatin1String("pdf")) return writePdf(paint, path, size, title);
  if (suffix == QLatin1String("svg")) {
    const QByteArray svg = figureSvg(paint, size, title);
    QSaveFile file(path);
    if (svg.isEmpty() || !file.open(QIODevice::WriteOnly) || file.write(svg) != svg.size() ||
        !file.commit())
      return cannotWrite(path);
    return {};
  }
  return Error{QStringLiteral("%1: unknown export format '%2' (use .png, .pdf or .svg)")
                   .arg(path, suffix)
                   .toStdString()};
}

Status exportPlot(QCustomPlot* plot, const QString& path, int width, int height, double dpi) {
  if (width <= 0) width = plot->width();
  if (height <= 0) height = plot->height();
  const Status s =
      exportFigure(plotPainter(plot), path, QSize(width, height), dpi, plot->windowTitle());
  // The layout on screen again (toPainter left the export's in place).
  plot->replot(QCustomPlot::rpQueuedReplot);
  return s;
}

QMimeData* figureMimeData(const FigurePainter& paint, QSize size, double dpi,
                          const QString& title) {
  auto* mime = new QMimeData;
  const QImage image = figureImage(paint, size, dpi);
  mime->setImageData(image);
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  mime->setData(QStringLiteral("image/png"), png);
  mime->setData(QStringLiteral("image/svg+xml"), figureSvg(paint, size, title));
  return mime;
}

PlotExportSize rememberedExportSize(QSize fallback) {
  const QSize size = kExportSize.get();
  const QSize chosen = size.isValid() && !size.isEmpty() ? size : fallback;
  return {chosen.width(), chosen.height(), std::clamp(kExportDpi.get(), 24.0, 2400.0)};
}

void rememberExportSize(const PlotExportSize& size) {
  kExportSize.set(QSize(size.width, size.height));
  kExportDpi.set(size.dpi);
}

QString rememberedExportFormat() {
  const QString format = kExportFormat.get().toLower();
  const bool known = format == QLatin1String("png") || format == QLatin1String("pdf") ||
                     format == QLatin1String("svg");
  return known ? format : QStringLiteral("png");
}

std::optional<PlotExportSize> askExportSize(const QString& suffix, QSize initial, QWidget* parent) {
  const PlotExportSize remembered = rememberedExportSize(initial);
  QDialog dialog(parent);
  dialog.setWindowTitle(QObject::tr("Export size"));
  auto* form = new QFormLayout(&dialog);
  const auto pixels = [](int value) {
    auto* box = new QSpinBox;
    box->setRange(100, 10000);
    box->setValue(std::clamp(value, 100, 10000));
    box->setSuffix(QObject::tr(" px"));
    return box;
  };
  QSpinBox* width = pixels(remembered.width);
  QSpinBox* height = pixels(remembered.height);
  width->setToolTip(QObject::tr("Width of the plot in logical pixels (1/96 inch)"));
  height->setToolTip(QObject::tr("Height of the plot in logical pixels (1/96 inch)"));
  form->addRow(QObject::tr("Width:"), width);
  form->addRow(QObject::tr("Height:"), height);
  auto* dpi = new QSpinBox;
  dpi->setRange(24, 2400);
  dpi->setValue(int(std::lround(remembered.dpi)));
  dpi->setSuffix(QObject::tr(" dpi"));
  dpi->setToolTip(
      QObject::tr("Resolution of the image: the PNG has width x dpi / 96 pixels across"));
  const bool raster = suffix.compare(QLatin1String("png"), Qt::CaseInsensitive) == 0;
  if (raster) form->addRow(QObject::tr("Resolution:"), dpi);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  // A vector export keeps the remembered resolution for the next PNG or copy.
  const PlotExportSize chosen{width->value(), height->value(),
                              raster ? double(dpi->value()) : remembered.dpi};
  rememberExportSize(chosen);
  return PlotExportSize{chosen.width, chosen.height, raster ? chosen.dpi : 96.0};
}

QString exportFigureInteractively(const FigurePainter& paint, QSize natural, const QString& stem,
                                  const QString& suffix, QWidget* parent) {
  const QString format = suffix.isEmpty() ? rememberedExportFormat() : suffix.toLower();
  QStringList filters;
  QString selected;
  for (const char* s : {"png", "pdf", "svg"}) {
    const QString f =
        QObject::tr("%1 files (*.%2)").arg(QString::fromLatin1(s).toUpper(), QLatin1String(s));
    if (suffix.isEmpty() || format == QLatin1String(s)) filters << f;
    if (format == QLatin1String(s)) selected = f;
  }
  const QString directory = kExportDirectory.get();
  const QString offered = QStringLiteral("%1.%2").arg(stem, format);
  QString path = QFileDialog::getSaveFileName(
      parent, QObject::tr("Export plot"),
      directory.isEmpty() ? offered : QDir(directory).filePath(offered),
      filters.join(QStringLiteral(";;")), &selected);
  if (path.isEmpty()) return {};
  QString chosenFormat = QFileInfo(path).suffix().toLower();
  if (chosenFormat.isEmpty()) {
    chosenFormat = format;
    for (const char* s : {"png", "pdf", "svg"})
      if (selected.contains(QStringLiteral("*.%1").arg(QLatin1String(s))))
        chosenFormat = QString::fromLatin1(s);
    path += QLatin1Char('.') + chosenFormat;
  }
  const std::optional<PlotExportSize> size = askExportSize(chosenFormat, natural, parent);
  if (!size) return {};
  if (Status s = exportFigure(paint, path, QSize(size->width, size->height), size->dpi, stem); !s) {
    QMessageBox::warning(parent, QObject::tr("Export failed"), QString::fromStdString(s.message()));
    return {};
  }
  kExportDirectory.set(QFileInfo(path).absolutePath());
  kExportFormat.set(chosenFormat);
  return path;
}

QString exportPlotInteractively(QCustomPlot* plot, const QString& suffix, QWidget* parent) {
  const QString path = exportFigureInteractively(plotPainter(plot), plot->size(),
                                                 QStringLiteral("plot"), suffix, parent);
  plot->replot(QCustomPlot::rpQueuedReplot);
  return path;
}

void copyFigureToClipboard(const FigurePainter& paint, QSize natural, const QString& title) {
  const PlotExportSize size = rememberedExportSize(natural);
  QApplication::clipboard()->setMimeData(
      figureMimeData(paint, QSize(size.width, size.height), size.dpi, title));
}

void addFigureActions(QMenu& menu, const FigurePainter& paint, QSize natural, const QString& stem,
                      QWidget* parent) {
  QAction* copy = menu.addAction(QObject::tr("Copy figure"), parent, [paint, natural, stem] {
    copyFigureToClipboard(paint, natural, stem);
  });
  copy->setToolTip(QObject::tr(
      "Copy the figure as an image and as SVG, at the size and resolution of the last export"));
  menu.addAction(QObject::tr("Export figure..."), parent, [paint, natural, stem, parent] {
    exportFigureInteractively(paint, natural, stem, QString(), parent);
  });
  for (const char* suffix : {"png", "pdf", "svg"}) {
    const QString s = QString::fromLatin1(suffix);
    menu.addAction(QObject::tr("Export as %1...").arg(s.toUpper()), parent,
                   [paint, natural, stem, s, parent] {
                     exportFigureInteractively(paint, natural, stem, s, parent);
                   });
  }
}

void addExportActions(QMenu& menu, QCustomPlot* plot, QWidget* parent) {
  // The plot's layout on screen again after a copy or export laid it out for another size.
  const FigurePainter paint = [plot](QCPPainter& painter, QSize size) {
    plot->toPainter(&painter, size.width(), size.height());
    plot->replot(QCustomPlot::rpQueuedReplot);
  };
  addFigureActions(menu, paint, plot->size(), QStringLiteral("plot"), parent);
}

}  // namespace airmotor

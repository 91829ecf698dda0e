#pragma once
// Figures out of plots: PNG, PDF and SVG files and the clipboard, at a chosen size and
// resolution. Every output is laid out once, in logical pixels (1/96 inch) at the size asked for,
// on a device whose font resolution is the one QCustomPlot measures text at; only the painter's
// scale differs between outputs. A text's size therefore never disagrees with the room the
// layout gave it, whatever the resolution (issue 23).

#include <QByteArray>
#include <QImage>
#include <QSize>
#include <QString>
#include <functional>
#include <optional>

#include "common/result.h"

class QCPPainter;
class QCustomPlot;
class QMenu;
class QMimeData;
class QWidget;

namespace airmotor {

/// Draws a figure into `size` logical pixels with `painter`, origin top left: it lays out its
/// plots for that size and paints them. The painter may be scaled; the device's font resolution
/// is the one QCustomPlot's layout measures text at.
using FigurePainter = std::function<void(QCPPainter& painter, QSize size)>;

/// A FigurePainter for one plot (not owned; it must outlive the painter's use).
FigurePainter plotPainter(QCustomPlot* plot);

/// The figure as an image of size x dpi / 96 pixels (white background), recording `dpi`.
QImage figureImage(const FigurePainter& paint, QSize size, double dpi);
/// The figure as an SVG document of `size` (viewBox in logical pixels), titled `title`.
QByteArray figureSvg(const FigurePainter& paint, QSize size, const QString& title);

/// Writes the figure to `path` in the format its suffix names: .png (raster at `dpi`; the pixel
/// size is `size` scaled by dpi / 96 and the file records the resolution), .pdf (vector, one
/// page of size.width() x size.height() points) or .svg (vector, viewBox of `size`). Fails with
/// a message naming the file when the suffix is not one of these, the dpi is outside 24..2400,
/// the size is empty or the file cannot be written.
Status exportFigure(const FigurePainter& paint, const QString& path, QSize size, double dpi,
                    const QString& title);

/// Writes the plot to `path` as exportFigure does. width/height are the plot's size in logical
/// pixels (0 = its current size); `dpi` applies to a PNG. The plot on screen is unchanged.
Status exportPlot(QCustomPlot* plot, const QString& path, int width = 0, int height = 0,
                  double dpi = 96.0);

/// The clipboard's content for a figure: the image (at `dpi`), the same as "image/png" and the
/// vector drawing as "image/svg+xml". The caller owns the result.
QMimeData* figureMimeData(const FigurePainter& paint, QSize size, double dpi, const QString& title);

/// The size of an export the user chose.
struct PlotExportSize {
  int width = 0;   ///< logical pixels
  int height = 0;  ///< logical pixels
  double dpi = 96.0;
};

/// The size and resolution of the last export or copy (remembered across sessions in the user's
/// settings, "PlotExport/..."); `fallback` (the plot's own size) until the user has chosen one.
PlotExportSize rememberedExportSize(QSize fallback);
/// Remembers `size` for the next export or copy.
void rememberExportSize(const PlotExportSize& size);
/// The format ("png", "pdf" or "svg") of the last export; "png" before the first.
QString rememberedExportFormat();

/// Asks for the export's width, height and (for "png") resolution, starting from the remembered
/// ones (rememberedExportSize(initial)), and remembers what was chosen. Empty when cancelled.
std::optional<PlotExportSize> askExportSize(const QString& suffix, QSize initial, QWidget* parent);

/// Asks for a file name (suffix "png", "pdf" or "svg" preselected; empty = the last format
/// used, any of the three may be chosen) and the size, and exports the figure `paint` draws;
/// shows a message box on failure. `natural` is the figure's size on screen, `stem` the file
/// name offered. Returns the path written, or an empty string.
QString exportFigureInteractively(const FigurePainter& paint, QSize natural, const QString& stem,
                                  const QString& suffix, QWidget* parent);
/// exportFigureInteractively for one plot.
QString exportPlotInteractively(QCustomPlot* plot, const QString& suffix, QWidget* parent);

/// Puts the figure on the clipboard (figureMimeData) at the remembered size and resolution.
void copyFigureToClipboard(const FigurePainter& paint, QSize natural, const QString& title);

/// Adds "Copy figure", "Export figure..." and "Export as PNG/PDF/SVG..." for the figure `paint`
/// draws to a context menu.
void addFigureActions(QMenu& menu, const FigurePainter& paint, QSize natural, const QString& stem,
                      QWidget* parent);
/// addFigureActions for one plot.
void addExportActions(QMenu& menu, QCustomPlot* plot, QWidget* parent);

}  // namespace airmotor

#pragma once

#include <QString>

#include "common/result.h"

class QCustomPlot;
class QMenu;
class QWidget;

namespace airmotor {

/// Writes the plot to `path` in the format its suffix names: .png (raster), .pdf (vector,
/// through Qt's PDF writer) or .svg (vector, through Qt SVG). width/height 0 = the plot's
/// current size. Fails with a message naming the file when the suffix is not one of these or the
/// file cannot be written; the plot is unchanged either way.
Status exportPlot(QCustomPlot* plot, const QString& path, int width = 0, int height = 0);

/// Asks for a file name (filter for the given suffix: "png", "pdf" or "svg") and exports; shows
/// a message box on failure. Returns the path written, or an empty string.
QString exportPlotInteractively(QCustomPlot* plot, const QString& suffix, QWidget* parent);

/// Adds "Export as PNG/PDF/SVG..." actions for `plot` to a context menu.
void addExportActions(QMenu& menu, QCustomPlot* plot, QWidget* parent);

}  // namespace airmotor

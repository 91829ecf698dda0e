#pragma once
// Presentation mode (issue 23, for projectors and the back row of a classroom): larger type and
// wider lines in every plot.

class QCustomPlot;
class QWidget;

namespace airmotor {

/// Fonts `scale` times larger and graph pens `scale` times wider in `plot` (1 restores them),
/// kept so from now on: before each replot, graphs and axes that appeared since, and pens the
/// plot's owner changed, are scaled too (their own size taken as the new base).
void setPlotPresentation(QCustomPlot* plot, double scale);
/// setPlotPresentation for every QCustomPlot under `root` (itself included).
void setPresentation(QWidget* root, double scale);
/// The scale a plot was given (1 by default).
double plotPresentation(const QCustomPlot* plot);

}  // namespace airmotor

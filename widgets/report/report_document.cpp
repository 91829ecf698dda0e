// A report's blocks as they are added, and what its PDF and HTML share (report_document.h); the
// layout is report_layout.cpp, the outputs report_pdf.cpp and report_html.cpp.
#include "report/report_document.h"

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QPainter>
#include <QPicture>
#include <algorithm>
#include <cmath>

#include "report/report_layout.h"

namespace airmotor {

namespace report_detail {

bool numericColumn(const ReportTable& t, std::size_t column) {
  if (t.rows.empty()) return false;
  for (const auto& row : t.rows)
    if (!row[column].numeric) return false;
  return true;
}

void drawPicture(QPainter& p, const QPicture& picture) {
  p.save();
  p.scale(double(picture.logicalDpiX()) / p.device()->logicalDpiX(),
          double(picture.logicalDpiY()) / p.device()->logicalDpiY());
  p.drawPicture(0, 0, picture);
  p.restore();
}

}  // namespace report_detail

ReportCell::ReportCell(double value, int significant)
    : text(ReportDocument::formatNumber(value, significant)), numeric(true) {}

QString ReportDocument::formatNumber(double v, int significant) {
  if (std::isnan(v)) return QStringLiteral("-");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  significant = std::clamp(significant, 1, 17);
  const double a = std::abs(v);
  if (a == 0.0) return QStringLiteral("0");
  if (a < 1e-3 || a >= 1e6) return QString::number(v, 'e', significant - 1);
  if (v == std::round(v)) return QString::number(v, 'f', 0);  // counts stay whole
  const int magnitude = int(std::floor(std::log10(a)));
  const int decimals = std::max(0, significant - 1 - magnitude);
  QString s = QString::number(v, 'f', decimals);
  if (s == QLatin1String("-0")) s = QStringLiteral("0");
  return s;
}

ReportDocument::ReportDocument(ReportTitlePage title) : title_(std::move(title)) {
  if (!title_.date.isValid()) title_.date = QDate::currentDate();
}

void ReportDocument::addHeading(const QString& text, int level) {
  Block b;
  b.kind = Block::Heading;
  b.text = text;
  b.level = std::clamp(level, 1, 2);
  blocks_.push_back(std::move(b));
}

void ReportDocument::addParagraph(const QString& text) {
  Block b;
  b.kind = Block::Paragraph;
  b.text = text;
  blocks_.push_back(std::move(b));
}

void ReportDocument::addTable(const ReportTable& table) {
  for (const auto& row : table.rows)
    Q_ASSERT(row.size() == std::size_t(table.header.size()));
  Block b;
  b.kind = Block::Table;
  b.table = table;
  blocks_.push_back(std::move(b));
}

QString ReportDocument::Block::label() const {
  //: a figure's caption in a report, e.g. "Figure 3: the step responses"
  const QString figure = QCoreApplication::translate("ReportDocument", "Figure %1").arg(number);
  return text.isEmpty() ? figure : QStringLiteral("%1: %2").arg(figure, text);
}

int ReportDocument::addFigure(const QList<QCustomPlot*>& plots, const QString& caption,
                              const QString& name, QSize size) {
  Block b;
  b.kind = Block::Figure;
  b.number = ++figures_;
  b.text = caption;
  b.name = name;
  b.size = size.isValid() && !size.isEmpty() ? size : QSize(800, 450);
  QCPPainter painter;
  if (painter.begin(&b.picture)) {
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    painter.fillRect(QRect(QPoint(0, 0), b.size), Qt::white);
    const int n = std::max<int>(1, int(plots.size()));
    int y = 0;
    for (int i = 0; i < int(plots.size()); ++i) {
      const int h = i == n - 1 ? b.size.height() - y : b.size.height() / n;
      painter.save();
      painter.translate(0, y);
      plots[i]->toPainter(&painter, b.size.width(), h);
      painter.restore();
      y += h;
    }
    painter.end();
  }
  blocks_.push_back(std::move(b));
  return figures_;
}

}  // namespace airmotor

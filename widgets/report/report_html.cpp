// A report as HTML (report_document.h): the page's text and its figures as SVG files.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "report/report_layout.h"

namespace airmotor {
namespace {

using report_detail::drawPicture;
using report_detail::numericColumn;

QString escape(const QString& text) {
  return text.toHtmlEscaped();
}

}  // namespace

QString ReportDocument::html(const QString& filesFolder) const {
  QString h;
  h += QStringLiteral(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
  h += QStringLiteral("<title>%1</title>\n").arg(escape(title_.title));
  h += QStringLiteral(
      "<style>\n"
      "body { font-family: 'DejaVu Sans', sans-serif; max-width: 52em; margin: 2em auto; "
      "padding: 0 1em; line-height: 1.45; color: #111; }\n"
      "header { text-align: center; margin-bottom: 3em; }\n"
      "header p { margin: 0.3em; color: #444; }\n"
      "figure { margin: 1.5em 0; }\n"
      "figure img { width: 100%; height: auto; border: 1px solid #ddd; }\n"
      "figcaption, caption { font-style: italic; font-size: 0.9em; text-align: left; "
      "padding: 0.3em 0; }\n"
      "table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }\n"
      "th, td { padding: 0.25em 0.6em; border-bottom: 1px solid #bbb; }\n"
      "thead th { background: #e6ecf2; border-top: 1px solid #777; border-bottom: 1px solid "
      "#777; }\n"
      "td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }\n"
      "td.num { white-space: nowrap; }\n"
      "tbody tr:nth-child(even) { background: #f6f6f6; }\n"
      "</style>\n</head>\n<body>\n<header>\n");
  h += QStringLiteral("<h1>%1</h1>\n").arg(escape(title_.title));
  if (!title_.subtitle.isEmpty()) h += QStringLiteral("<p>%1</p>\n").arg(escape(title_.subtitle));
  if (!title_.project.isEmpty())
    h += QStringLiteral("<p><strong>%1</strong></p>\n").arg(escape(title_.project));
  h += QStringLiteral("<p><time datetime=\"%1\">%2</time></p>\n</header>\n<main>\n")
           .arg(title_.date.toString(Qt::ISODate),
                QLocale::c().toString(title_.date, QStringLiteral("d MMMM yyyy")));
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Heading:
        h += QStringLiteral("<h%1>%2</h%1>\n").arg(b.level + 1).arg(escape(b.text));
        break;
      case Block::Paragraph:
        h += QStringLiteral("<p>%1</p>\n").arg(escape(b.text));
        break;
      case Block::Table: {
        h += QStringLiteral("<table>\n");
        if (!b.table.caption.isEmpty())
          h += QStringLiteral("<caption>%1</caption>\n").arg(escape(b.table.caption));
        h += QStringLiteral("<thead><tr>");
        for (int c = 0; c < b.table.header.size(); ++c)
          h += QStringLiteral("<th%1>%2</th>")
                   .arg(numericColumn(b.table, std::size_t(c)) ? QStringLiteral(" class=\"num\"")
                                                               : QString(),
                        escape(b.table.header[c]));
        h += QStringLiteral("</tr></thead>\n<tbody>\n");
        for (const auto& row : b.table.rows) {
          h += QStringLiteral("<tr>");
          for (const ReportCell& cell : row)
            h += QStringLiteral("<td%1>%2</td>")
                     .arg(cell.numeric ? QStringLiteral(" class=\"num\"") : QString(),
                          escape(cell.text));
          h += QStringLiteral("</tr>\n");
        }
        h += QStringLiteral("</tbody>\n</table>\n");
        break;
      }
      case Block::Figure:
        h += QStringLiteral(
                 "<figure id=\"figure-%6\">\n<img src=\"%1/%2.svg\" alt=\"%3\" width=\"%4\" "
                 "height=\"%5\">\n<figcaption>%3</figcaption>\n</figure>\n")
                 .arg(escape(filesFolder), escape(b.name), escape(b.label()))
                 .arg(b.size.width())
                 .arg(b.size.height())
                 .arg(b.number);
        break;
    }
  }
  h += QStringLiteral("</main>\n</body>\n</html>\n");
  return h;
}

Status ReportDocument::writeHtml(const QString& path) const {
  const QFileInfo info(path);
  const QString folder = info.completeBaseName() + QStringLiteral("_files");
  QDir dir = info.absoluteDir();
  if (!dir.mkpath(folder))
    return Error{QStringLiteral("%1: cannot be created").arg(dir.filePath(folder)).toStdString()};
  for (const Block& b : blocks_) {
    if (b.kind != Block::Figure) continue;
    const QString file = dir.filePath(folder + QLatin1Char('/') + b.name + QStringLiteral(".svg"));
    QSvgGenerator svg;
    svg.setFileName(file);
    svg.setSize(b.size);
    svg.setViewBox(QRect(QPoint(0, 0), b.size));
    svg.setTitle(b.label().toHtmlEscaped());  // written into the XML as it is
    QPainter p;
    if (!p.begin(&svg))
      return Error{QStringLiteral("%1: cannot be written").arg(file).toStdString()};
    drawPicture(p, b.picture);
    p.end();
    if (!QFileInfo(file).isFile() || QFileInfo(file).size() == 0)
      return Error{QStringLiteral("%1: cannot be written").arg(file).toStdString()};
  }
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly))
    return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  out.write(html(folder).toUtf8());
  if (!out.commit()) return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  return {};
}

}  // namespace airmotor

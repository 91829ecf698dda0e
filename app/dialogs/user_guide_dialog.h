#pragma once

#include <QDialog>
#include <QUrl>

class QTextBrowser;

namespace airmotor {

/// Help > User guide: the Markdown documents shipped inside the executable (":/docs/*.md",
/// copied from docs/ at build time), so the guide works without the source tree. Links between
/// the documents are followed; web links open in the browser.
class UserGuideDialog : public QDialog {
  Q_OBJECT

 public:
  /// The guide's first page.
  static QUrl userGuideUrl() { return QUrl(QStringLiteral("qrc:/docs/user-guide.md")); }

  explicit UserGuideDialog(QWidget* parent = nullptr);

  /// Shows `url` (a "qrc:/docs/..." document).
  void showDocument(const QUrl& url);
  QTextBrowser* browser() const { return browser_; }

 private:
  QTextBrowser* browser_;
};

/// The About box: version, Qt version, license, and links to the shipped documents (which open in
/// `guide`, created on demand with `parent` as parent).
void showAboutBox(QWidget* parent);

}  // namespace airmotor

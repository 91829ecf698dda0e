#include "dialogs/user_guide_dialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QIcon>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace airmotor {

UserGuideDialog::UserGuideDialog(QWidget* parent) : QDialog(parent), browser_(new QTextBrowser) {
  setObjectName(QStringLiteral("UserGuideDialog"));
  setWindowTitle(tr("User guide"));
  browser_->setOpenExternalLinks(true);
  browser_->setSearchPaths({QStringLiteral(":/docs")});
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  QPushButton* back = buttons->addButton(tr("&Back"), QDialogButtonBox::ActionRole);
  QPushButton* home = buttons->addButton(tr("&Contents"), QDialogButtonBox::ActionRole);
  back->setToolTip(tr("Go back to the previous page"));
  home->setToolTip(tr("Go to the first page of the user guide"));
  back->setEnabled(false);
  connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
  connect(browser_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
  connect(home, &QPushButton::clicked, this, [this] { showDocument(userGuideUrl()); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::hide);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(browser_);
  layout->addWidget(buttons);
  // About 90 characters by 40 lines of the user's font, whatever the screen's scale.
  const QFontMetrics fm(font());
  resize(fm.horizontalAdvance(QLatin1Char('x')) * 100, fm.lineSpacing() * 40);
  showDocument(userGuideUrl());
}

void UserGuideDialog::showDocument(const QUrl& url) {
  browser_->setSource(url, QTextDocument::MarkdownResource);
}

void showAboutBox(QWidget* parent) {
  const QString text =
      UserGuideDialog::tr(
          "<p><b>Air Motor Workbench</b> %1</p><p>Identification, simulation and PI control of a "
          "pneumatic vane air motor.</p><p>Built with Qt %2 (running on Qt %3), used under the "
          "GNU LGPL version 3; QCustomPlot under the GNU GPL version 3.</p><p>Documentation: "
          "<a href=\"qrc:/docs/user-guide.md\">user guide</a>, "
          "<a href=\"qrc:/docs/control.md\">PI control</a>, "
          "<a href=\"qrc:/docs/validation.md\">validation</a>, "
          "<a href=\"qrc:/docs/formats.md\">file formats</a>.</p>")
          .arg(QCoreApplication::applicationVersion(), QStringLiteral(QT_VERSION_STR),
               QString::fromLatin1(qVersion()));
  QMessageBox box(QMessageBox::NoIcon, UserGuideDialog::tr("About Air Motor Workbench"), text,
                  QMessageBox::Ok, parent);
  box.setTextFormat(Qt::RichText);
  // 64 device-independent pixels: QIcon picks the device pixels for the screen's scale.
  box.setIconPixmap(QGuiApplication::windowIcon().pixmap(QSize(64, 64), box.devicePixelRatioF()));
  // The links open the documents shipped in the executable, not a browser.
  if (auto* label = box.findChild<QLabel*>(QStringLiteral("qt_msgbox_label"))) {
    label->setOpenExternalLinks(false);
    QObject::connect(label, &QLabel::linkActivated, &box, [parent, &box](const QString& link) {
      auto* guide = parent ? parent->findChild<UserGuideDialog*>() : nullptr;
      if (!guide) guide = new UserGuideDialog(parent);
      guide->showDocument(QUrl(link));
      box.accept();
      guide->show();
      guide->raise();
    });
  }
  box.exec();
}

}  // namespace airmotor

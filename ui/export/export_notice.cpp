#include "ui/export/export_notice.hpp"

#include <QDesktopServices>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QUrl>

namespace vgyro::ui {

ExportNotice::ExportNotice(QWidget* parent)
    : QWidget(parent)
    , text_(new QLabel)
    , open_(new QToolButton)
    , hideTimer_(this) {
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    open_->setObjectName(QStringLiteral("openExportFolder"));
    open_->setText(QStringLiteral("Open folder"));
    open_->setToolTip(QStringLiteral("Show the exported files in the file manager"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(text_);
    layout->addWidget(open_);
    hideTimer_.setSingleShot(true);
    hideTimer_.setInterval(kShownMs);
    connect(&hideTimer_, &QTimer::timeout, this, &QWidget::hide);
    connect(open_, &QToolButton::clicked, this, &ExportNotice::openFolder);
    hide();
}

void ExportNotice::showWritten(const QString& message, const QString& folder) {
    text_->setText(message);
    folder_ = folder;
    show();
    hideTimer_.start();
}

QString ExportNotice::text() const {
    return text_->text();
}

void ExportNotice::openFolder() const {
    QDesktopServices::openUrl(QUrl::fromLocalFile(folder_));
}

} // namespace vgyro::ui

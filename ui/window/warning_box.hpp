#pragma once
// A warning that is not modal to the event loop: the window keeps running (a stream goes on,
// tests read the box), the text can be selected and copied, and the box deletes itself.

#include <QMessageBox>

namespace vgyro::ui {

inline void openWarning(QWidget* parent, const QString& title, const QString& text) {
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->open();
}

} // namespace vgyro::ui

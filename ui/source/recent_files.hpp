#pragma once
// File > Open recent: the last files opened, newest first, kept with QSettings.

#include <QObject>
#include <QString>

class QMenu;

namespace vgyro::ui {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxFiles = 8;

    // Fills `menu` and keeps it up to date; chosen(path) when one of its entries is picked.
    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);
    void add(const QString& path);

signals:
    void chosen(const QString& path);

private:
    void updateMenu();

    QMenu* menu_;
};

} // namespace vgyro::ui

#include "ui/window/dock_column.hpp"

#include <QDockWidget>
#include <QFormLayout>
#include <QMainWindow>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>
#include <algorithm>

namespace vgyro::ui {

namespace {

// Scrolls only vertically: as narrow as its panel can be, never narrower, so that the panel's
// rows wrap (QFormLayout::WrapLongRows) instead of being cut off at the dock's right edge.
class VerticalScrollArea final : public QScrollArea {
public:
    QSize minimumSizeHint() const override {
        const int bar = verticalScrollBar()->sizeHint().width();
        return {widget()->minimumSizeHint().width() + bar + 2 * frameWidth(),
                QScrollArea::minimumSizeHint().height()};
    }
};

// Form rows whose label and field do not fit side by side put the field under the label.
void wrapLongRows(QWidget& panel) {
    for (QFormLayout* form : panel.findChildren<QFormLayout*>()) {
        form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    }
    if (auto* form = qobject_cast<QFormLayout*>(panel.layout())) {
        form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    }
}

QDockWidget* dock(QMainWindow& window, const QString& title, const QString& objectName,
                  QWidget* content) {
    // The panel at the top, spare height below it rather than between its rows.
    auto* holder = new QWidget;
    auto* layout = new QVBoxLayout(holder);
    layout->addWidget(content);
    layout->addStretch(1);
    wrapLongRows(*content);
    auto* scroll = new VerticalScrollArea;
    scroll->setWidget(holder);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* d = new QDockWidget(title, &window);
    d->setObjectName(objectName);
    d->setWidget(scroll);
    window.addDockWidget(Qt::LeftDockWidgetArea, d);
    return d;
}

// The height at which a dock made by dock() shows all of its panel.
int fullHeight(const QDockWidget& dock) {
    const auto* scroll = static_cast<const QScrollArea*>(dock.widget());
    return dock.height() - scroll->viewport()->height() + scroll->widget()->sizeHint().height();
}

} // namespace

DockColumn createDockColumn(QMainWindow& window, const DockPanels& panels) {
    QDockWidget* filter =
        dock(window, QStringLiteral("Filter"), QStringLiteral("filterDock"), panels.filter);
    QDockWidget* reference = dock(window, QStringLiteral("Reference"),
                                  QStringLiteral("referenceDock"), panels.reference);
    QDockWidget* array =
        dock(window, QStringLiteral("Array model"), QStringLiteral("arrayDock"), panels.array);
    auto* liveRows = new QWidget;
    auto* liveLayout = new QFormLayout(liveRows);
    liveLayout->setContentsMargins(0, 0, 0, 0);
    liveLayout->addRow(panels.live);
    liveLayout->addRow(QStringLiteral("plot window"), panels.liveWindow);
    QDockWidget* live = dock(window, QStringLiteral("Live (serial port or replay)"),
                             QStringLiteral("liveDock"), liveRows);
    window.tabifyDockWidget(array, live);
    array->raise();
    auto sizes = [&window, panels, filter, reference, array] {
        const int width =
            std::min(std::max({panels.filter->sizeHint().width(), panels.array->sizeHint().width(),
                               panels.reference->sizeHint().width()}),
                     window.width() / 3);
        window.resizeDocks({filter}, {width}, Qt::Horizontal);
        const int column = filter->height() + reference->height() + array->height();
        const int filterHeight = fullHeight(*filter);
        const int referenceHeight = fullHeight(*reference);
        window.resizeDocks({filter, reference, array},
                           {filterHeight, referenceHeight, column - filterHeight - referenceHeight},
                           Qt::Vertical);
    };
    return {live, sizes};
}

} // namespace vgyro::ui

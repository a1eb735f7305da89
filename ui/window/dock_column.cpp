#include "ui/window/dock_column.hpp"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>

namespace vgyro::ui {

namespace {

QDockWidget* dock(QMainWindow& window, const QString& title, const QString& objectName,
                  QWidget* content) {
    // The panel at the top, spare height below it rather than between its rows.
    auto* holder = new QWidget;
    auto* layout = new QVBoxLayout(holder);
    layout->addWidget(content);
    layout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setWidget(holder);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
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

std::function<void()> createDockColumn(QMainWindow& window, const DockPanels& panels) {
    QDockWidget* filter =
        dock(window, QStringLiteral("Filter"), QStringLiteral("filterDock"), panels.filter);
    QDockWidget* reference = dock(window, QStringLiteral("Reference"),
                                  QStringLiteral("referenceDock"), panels.reference);
    QDockWidget* source =
        dock(window, QStringLiteral("Source"), QStringLiteral("sourceDock"), panels.source);
    QDockWidget* array =
        dock(window, QStringLiteral("Array model"), QStringLiteral("arrayDock"), panels.array);
    window.tabifyDockWidget(source, array);
    source->raise();
    return [&window, panels, filter, reference, source] {
        const int width =
            std::min(std::max({panels.filter->sizeHint().width(), panels.array->sizeHint().width(),
                               panels.source->sizeHint().width()}),
                     window.width() / 3);
        window.resizeDocks({filter}, {width}, Qt::Horizontal);
        const int column = filter->height() + reference->height() + source->height();
        const int filterHeight = fullHeight(*filter);
        const int referenceHeight = fullHeight(*reference);
        window.resizeDocks({filter, reference, source},
                           {filterHeight, referenceHeight, column - filterHeight - referenceHeight},
                           Qt::Vertical);
    };
}

} // namespace vgyro::ui

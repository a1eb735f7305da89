#pragma once
// Lets the user drag the edges of vertical bands (QwtPlotZoneItem, an x interval) on a plot's
// canvas with the left mouse button. A press within a few pixels of a visible band's edge
// starts a drag (the cursor shows a horizontal resize arrow there) and is not passed on, so
// the zoomer's rubber band does not start; every other event goes on to the plot.

#include <QObject>
#include <qwt_interval.h>
#include <vector>

class QwtPlot;
class QwtPlotZoneItem;

namespace vgyro::ui {

class BandEdgeDragger : public QObject {
    Q_OBJECT

public:
    // Pixels from an edge within which a press grabs it.
    static constexpr double grabTolerancePx = 5.0;
    // The narrowest a band can be dragged [px].
    static constexpr double minimumWidthPx = 4.0;

    // Installs itself on the plot's canvas (call after the plot's own pickers, so it sees the
    // events first). The bands are the plot's items; the dragger does not own them.
    explicit BandEdgeDragger(QwtPlot& plot);

    void setBands(std::vector<QwtPlotZoneItem*> bands);

Q_SIGNALS:
    // A drag ended; `interval` is the band's new x interval (already shown).
    void bandDragged(QwtPlotZoneItem* band, QwtInterval interval);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Grab {
        QwtPlotZoneItem* band = nullptr;
        bool minEdge = true;
    };
    Grab edgeAt(double pixelX) const;
    void dragTo(double pixelX);

    QwtPlot& plot_;
    std::vector<QwtPlotZoneItem*> bands_;
    QwtPlotZoneItem* dragged_ = nullptr;
    bool draggingMinEdge_ = true;
    bool cursorSet_ = false;
};

} // namespace vgyro::ui

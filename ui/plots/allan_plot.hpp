#pragma once
// Log-log Allan deviation plot: one curve per channel (each gyro, the mean of the gyros, the
// fused outputs) with 1-sigma error bars, the fitted ARW (-1/2) and RRW (+1/2) lines drawn
// dashed, and the fit regions of the active channel as shaded tau bands whose edges the
// user drags to refit. The data arrive in deg/s (core AllanCurve, NoiseFit) and are shown in
// deg/h, as the axis says. A click near a curve makes its channel the active one.

#include "core/analysis/allan.hpp"
#include "core/analysis/noise_fit.hpp"
#include "ui/plots/interactive_plot.hpp"

#include <QColor>
#include <QString>
#include <vector>

class QwtPlotCurve;
class QwtPlotIntervalCurve;
class QwtPlotMarker;
class QwtPlotZoneItem;

namespace vgyro::ui {

class BandEdgeDragger;

// The two fitted straight-line terms of an Allan curve.
enum class NoiseTerm { Arw, Rrw };

struct AllanChannel {
    QString title; // e.g. "gyro1", "mean of gyros", "direct q=1e4"
    AllanCurve curve;
    NoiseFit fit;
    QColor color;
};

class AllanPlot : public InteractivePlot {
    Q_OBJECT

public:
    explicit AllanPlot(QWidget* parent = nullptr);
    ~AllanPlot() override;

    // Replaces the channels. Throws std::invalid_argument naming the channel and point when
    // the curve's vectors differ in length or a tau, ADEV or bound is not > 0 and finite (a
    // log-log plot cannot show it). Keeps the visibility of titles shown before, and the
    // active channel's index when it still exists (else 0).
    void setChannels(std::vector<AllanChannel> channels);
    // Replaces one channel's fit (after a refit over a dragged region).
    void setFit(int channel, const NoiseFit& fit);
    int channelCount() const { return static_cast<int>(channels_.size()); }

    int activeChannel() const { return activeChannel_; }

    // The drawn items, for tests and exports: ADEV curve and error bars of a channel, its
    // fitted line of a term (no samples when the fit has no such term), and the shaded band
    // of a term for the active channel (hidden when there is none).
    const QwtPlotCurve* adevCurve(int channel) const;
    const QwtPlotIntervalCurve* errorBars(int channel) const;
    const QwtPlotCurve* fitLine(int channel, NoiseTerm term) const;
    const QwtPlotZoneItem* fitBand(NoiseTerm term) const;

    // The tau bounds that select exactly the fitted points of a region: the geometric
    // midpoints to the neighbouring points (half a log step beyond the ends).
    static TauBounds bandBounds(const AllanCurve& curve, const TauRegion& region);

    // "tau = 1.00 s" and the ADEV of every visible channel at the nearest tau.
    QString readoutText(const QPointF& position) const override;
    QString readoutAtTau(double tauS) const;

public Q_SLOTS:
    // Makes `channel` the one whose fit regions are shown and draggable.
    void setActiveChannel(int channel);

Q_SIGNALS:
    // The user dragged a fit region of `channel` to `bounds` [s]; refit and call setFit.
    void fitRegionChanged(int channel, vgyro::ui::NoiseTerm term, vgyro::TauBounds bounds);
    void activeChannelChanged(int channel);

protected:
    void entryShownChanged(QwtPlotItem* main, bool shown) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct ChannelItems {
        AllanChannel data;
        QwtPlotCurve* adev = nullptr;
        QwtPlotIntervalCurve* bars = nullptr;
        QwtPlotCurve* arwLine = nullptr;
        QwtPlotCurve* rrwLine = nullptr;
    };

    // The active channel drawn thicker, with long fit lines and its bands.
    void styleForActiveChannel();
    void updateFitLines(ChannelItems& channel, bool active);
    void updateBands();
    void onBandDragged(QwtPlotZoneItem* band, double minTauS, double maxTauS);
    int channelNear(const QPointF& pixel) const;

    std::vector<ChannelItems> channels_;
    int activeChannel_ = 0;
    QwtPlotZoneItem* arwBand_ = nullptr;
    QwtPlotZoneItem* rrwBand_ = nullptr;
    QwtPlotMarker* arwBandLabel_ = nullptr;
    QwtPlotMarker* rrwBandLabel_ = nullptr;
    BandEdgeDragger* dragger_ = nullptr;
    QPointF pressPixel_;
    bool leftPressed_ = false;
};

} // namespace vgyro::ui

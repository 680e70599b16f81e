#include "SpectrumPlot.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace strata::ui {

SpectrumPlot::SpectrumPlot(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("spectrumPlot"));
    setMinimumHeight(90);
    setToolTip(tr("Amplitude of each octave against its frequency (log scale); orange: warp, blue: density"));
}

void SpectrumPlot::setOctaves(const std::vector<NoiseOctave>& octaves, int selected)
{
    octaves_ = octaves;
    selected_ = selected;
    update();
}

void SpectrumPlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF plot = QRectF(rect()).adjusted(34, 8, -8, -18);
    p.fillRect(rect(), palette().base());
    p.setPen(palette().mid().color());
    p.drawRect(plot);
    // Frequencies from 0.01 to 10 repeats per world unit, three decades.
    const double lo = std::log10(0.01), hi = std::log10(10.0);
    double top = 0.0;
    for (const NoiseOctave& o : octaves_) top = std::max(top, double(std::abs(o.amplitude)));
    top = top > 0 ? top * 1.1 : 1.0;
    p.setPen(palette().text().color());
    for (double f : {0.01, 0.1, 1.0, 10.0}) {
        const double x = plot.left() + (std::log10(f) - lo) / (hi - lo) * plot.width();
        p.drawText(QRectF(x - 20, plot.bottom() + 2, 40, 14), Qt::AlignCenter, QString::number(f));
    }
    p.drawText(QRectF(0, plot.top() - 4, 32, 14), Qt::AlignRight, QString::number(top, 'g', 2));
    p.drawText(QRectF(0, plot.bottom() - 10, 32, 14), Qt::AlignRight, QStringLiteral("0"));
    for (int k = 0; k < int(octaves_.size()); ++k) {
        const NoiseOctave& o = octaves_[size_t(k)];
        const double t = (std::log10(std::max(double(o.frequency), 1e-4)) - lo) / (hi - lo);
        const double x = plot.left() + std::clamp(t, 0.0, 1.0) * plot.width();
        const double h = std::abs(o.amplitude) / top * plot.height();
        const QRectF bar(x - 4, plot.bottom() - h, 8, h);
        p.fillRect(bar, o.target == NoiseTarget::Warp ? QColor(230, 140, 40) : QColor(60, 130, 210));
        if (k == selected_) {
            p.setPen(QPen(palette().highlight().color(), 2));
            p.drawRect(bar.adjusted(-2, -2, 2, 0));
        }
    }
}

} // namespace strata::ui

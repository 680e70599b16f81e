#pragma once
// The noise octaves as an amplitude spectrum: one bar per octave at its frequency (log scale), as tall as
// its |amplitude|, warp octaves and density octaves in two colours; the selected octave outlined.

#include "DensitySettings.h"

#include <QWidget>

#include <vector>

namespace strata::ui {

class SpectrumPlot : public QWidget {
    Q_OBJECT
public:
    explicit SpectrumPlot(QWidget* parent = nullptr);
    void setOctaves(const std::vector<NoiseOctave>& octaves, int selected);
    QSize sizeHint() const override { return {260, 110}; }

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    std::vector<NoiseOctave> octaves_;
    int selected_ = -1;
};

} // namespace strata::ui

#pragma once
// The sun's direction as a point on a disc seen from above: the centre is the zenith, the rim the horizon,
// the angle round the disc the azimuth (the same angle the project stores). Dragging moves the sun; one
// drag is one undo step.

#include "ProjectDocument.h"

#include <QWidget>

namespace strata::ui {

class SunDirectionWidget : public QWidget {
    Q_OBJECT
public:
    SunDirectionWidget(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);
    QSize sizeHint() const override { return {140, 140}; }
    // The widget point of an azimuth/elevation, and back.
    QPointF toWidget(float azimuth, float elevation) const;
    std::pair<float, float> toAngles(QPointF p) const;

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    void moveTo(QPointF p);
    ProjectDocument* doc_;
    float azimuth_ = 0, elevation_ = 45;
    bool dragging_ = false;
};

} // namespace strata::ui

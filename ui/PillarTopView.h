#pragma once
// The cascades pillars seen from above over a live slice of the density at a chosen height: solid rock
// dark, air light, the surface as a line, so the water channel and the outer edge show where the pillars
// stand. Pillars are circles the mouse drags (one undo step per drag); a click selects one.

#include "ProjectDocument.h"

#include <QImage>
#include <QWidget>

#include <glm/vec2.hpp>

namespace strata::ui {

class PillarTopView : public QWidget {
    Q_OBJECT
public:
    PillarTopView(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);
    void setSliceHeight(float y);
    float sliceHeight() const { return sliceY_; }
    int selected() const { return selected_; }
    void setSelected(int pillar);
    // Widget pixels of a world (x, z), and back (the grid's bounds fill the widget, x right, z down).
    QPointF toWidget(float x, float z) const;
    glm::vec2 toWorld(QPointF p) const;
    QSize sizeHint() const override { return {260, 260}; }

Q_SIGNALS:
    void selectedChanged(int pillar);

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    void updateSlice();
    QRectF square() const;

    ProjectDocument* doc_;
    DensitySettings density_;
    glm::vec3 boundsMin_{-1.5f}, boundsMax_{1.5f};
    float sliceY_ = 0.0f;
    QImage slice_;
    bool sliceDirty_ = true;
    int selected_ = -1;
    int dragging_ = -1;
};

} // namespace strata::ui

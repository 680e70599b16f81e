#include "PillarTopView.h"

#include "DensityKernel.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace strata::ui {
namespace {
constexpr int kSliceSide = 128; // density samples per side of the slice
constexpr double kPillarRadius = 7.0;
} // namespace

PillarTopView::PillarTopView(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
{
    setObjectName(QStringLiteral("pillarTopView"));
    setMinimumSize(200, 200); // big enough to aim at a pillar; the fields below keep their room
    setMouseTracking(true);
    setToolTip(tr("Drag a pillar to move it. The slice shows rock (dark) and air at the chosen height."));
}

QRectF PillarTopView::square() const
{
    const double side = std::min(width(), height()) - 2.0;
    return {(width() - side) / 2, (height() - side) / 2, side, side};
}

QPointF PillarTopView::toWidget(float x, float z) const
{
    const QRectF r = square();
    const double u = (x - boundsMin_.x) / (boundsMax_.x - boundsMin_.x);
    const double v = (z - boundsMin_.z) / (boundsMax_.z - boundsMin_.z);
    return {r.left() + u * r.width(), r.top() + v * r.height()};
}

glm::vec2 PillarTopView::toWorld(QPointF p) const
{
    const QRectF r = square();
    const double u = (p.x() - r.left()) / r.width(), v = (p.y() - r.top()) / r.height();
    return {float(boundsMin_.x + u * (boundsMax_.x - boundsMin_.x)),
            float(boundsMin_.z + v * (boundsMax_.z - boundsMin_.z))};
}

void PillarTopView::refresh(const Project& project)
{
    if (!(project.density == density_) || project.grid.boundsMin != boundsMin_ ||
        project.grid.boundsMax != boundsMax_)
        sliceDirty_ = true;
    density_ = project.density;
    boundsMin_ = project.grid.boundsMin;
    boundsMax_ = project.grid.boundsMax;
    if (selected_ >= int(density_.pillars.size())) setSelected(int(density_.pillars.size()) - 1);
    update();
}

void PillarTopView::setSliceHeight(float y)
{
    sliceY_ = y;
    sliceDirty_ = true;
    update();
}

void PillarTopView::setSelected(int pillar)
{
    if (pillar == selected_) return;
    selected_ = pillar;
    update();
    Q_EMIT selectedChanged(pillar);
}

void PillarTopView::updateSlice()
{
    // 16k evaluations of the real density function (noise included): a millisecond or two.
    const DensityKernel kernel(density_);
    slice_ = QImage(kSliceSide, kSliceSide, QImage::Format_RGB32);
    std::vector<float> values(size_t(kSliceSide) * kSliceSide);
    for (int j = 0; j < kSliceSide; ++j)
        for (int i = 0; i < kSliceSide; ++i) {
            const float x = boundsMin_.x + (boundsMax_.x - boundsMin_.x) * (float(i) + 0.5f) / kSliceSide;
            const float z = boundsMin_.z + (boundsMax_.z - boundsMin_.z) * (float(j) + 0.5f) / kSliceSide;
            values[size_t(j) * kSliceSide + size_t(i)] = kernel(glm::vec3(x, sliceY_, z));
        }
    for (int j = 0; j < kSliceSide; ++j)
        for (int i = 0; i < kSliceSide; ++i) {
            const float d = values[size_t(j) * kSliceSide + size_t(i)];
            // Rock dark brown, air pale blue, shaded by how far from the surface; the surface itself a line.
            const bool rock = d > 0;
            const bool edge =
                (i + 1 < kSliceSide && (values[size_t(j) * kSliceSide + size_t(i + 1)] > 0) != rock) ||
                (j + 1 < kSliceSide && (values[size_t(j + 1) * kSliceSide + size_t(i)] > 0) != rock);
            const float t = std::min(std::abs(d) / 3.0f, 1.0f);
            QColor c = rock ? QColor::fromRgbF(0.35f - 0.2f * t, 0.28f - 0.16f * t, 0.22f - 0.12f * t)
                            : QColor::fromRgbF(0.72f + 0.2f * t, 0.8f + 0.15f * t, 0.88f + 0.1f * t);
            if (edge) c = QColor(20, 20, 20);
            slice_.setPixel(i, j, c.rgb());
        }
    sliceDirty_ = false;
}

void PillarTopView::paintEvent(QPaintEvent*)
{
    if (sliceDirty_) updateSlice();
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QRectF r = square();
    p.drawImage(r, slice_);
    p.setRenderHint(QPainter::Antialiasing);
    for (int k = 0; k < int(density_.pillars.size()); ++k) {
        const Pillar& pillar = density_.pillars[size_t(k)];
        const QPointF c = toWidget(pillar.x, pillar.z);
        p.setPen(QPen(k == selected_ ? QColor(255, 200, 0) : QColor(255, 255, 255), k == selected_ ? 3 : 2));
        p.setBrush(pillar.strength >= 0 ? QColor(200, 80, 40) : QColor(60, 120, 200));
        p.drawEllipse(c, kPillarRadius, kPillarRadius);
        p.setPen(Qt::black);
        p.drawText(c + QPointF(kPillarRadius + 2, -kPillarRadius), QString::number(k + 1));
    }
    p.setPen(palette().text().color());
    p.drawText(r.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignBottom,
               tr("slice at y = %1").arg(double(sliceY_), 0, 'f', 2));
}

void PillarTopView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() != Qt::LeftButton) return;
    int hit = -1;
    double best = kPillarRadius + 3;
    for (int k = 0; k < int(density_.pillars.size()); ++k) {
        const QPointF d =
            toWidget(density_.pillars[size_t(k)].x, density_.pillars[size_t(k)].z) - e->position();
        const double distance = std::hypot(d.x(), d.y());
        if (distance < best) {
            best = distance;
            hit = k;
        }
    }
    setSelected(hit);
    if (hit < 0) return;
    dragging_ = hit;
    doc_->beginGesture();
}

void PillarTopView::mouseMoveEvent(QMouseEvent* e)
{
    if (dragging_ < 0) return;
    const glm::vec2 w = toWorld(e->position());
    const int k = dragging_;
    doc_->edit(
        tr("Move pillar %1").arg(k + 1),
        [&](Project& p) {
            if (k >= int(p.density.pillars.size())) return;
            p.density.pillars[size_t(k)].x = w.x;
            p.density.pillars[size_t(k)].z = w.y;
        },
        QStringLiteral("density.pillars[%1].xz").arg(k));
}

void PillarTopView::mouseReleaseEvent(QMouseEvent*)
{
    if (dragging_ >= 0) doc_->endGesture();
    dragging_ = -1;
}

void PillarTopView::resizeEvent(QResizeEvent*)
{
    update();
}

} // namespace strata::ui

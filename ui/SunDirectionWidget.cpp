#include "SunDirectionWidget.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>
#include <numbers>

namespace strata::ui {
namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
}

SunDirectionWidget::SunDirectionWidget(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
{
    setObjectName(QStringLiteral("sunDirection"));
    setMinimumSize(110, 110);
    setToolTip(tr("Drag the sun: the centre is straight up, the rim the horizon"));
}

void SunDirectionWidget::refresh(const Project& project)
{
    azimuth_ = project.light.azimuth;
    elevation_ = project.light.elevation;
    update();
}

QPointF SunDirectionWidget::toWidget(float azimuth, float elevation) const
{
    const double radius = std::min(width(), height()) / 2.0 - 8;
    const double r = radius * (1.0 - std::clamp(double(elevation), 0.0, 90.0) / 90.0);
    const double a = azimuth / kDegrees;
    // Seen from above, x right and z down: the sun vector's (x, z) = (sin az, cos az) * cos el.
    return QPointF(width() / 2.0 + r * std::sin(a), height() / 2.0 + r * std::cos(a));
}

std::pair<float, float> SunDirectionWidget::toAngles(QPointF p) const
{
    const double radius = std::min(width(), height()) / 2.0 - 8;
    const double dx = p.x() - width() / 2.0, dz = p.y() - height() / 2.0;
    const double r = std::min(std::hypot(dx, dz) / radius, 1.0);
    return {float(std::atan2(dx, dz) * kDegrees), float(90.0 * (1.0 - r))};
}

void SunDirectionWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double radius = std::min(width(), height()) / 2.0 - 8;
    const QPointF c(width() / 2.0, height() / 2.0);
    QRadialGradient sky(c, radius);
    sky.setColorAt(0, QColor(90, 130, 200));
    sky.setColorAt(1, QColor(170, 190, 210));
    p.setBrush(sky);
    p.setPen(palette().mid().color());
    p.drawEllipse(c, radius, radius);
    p.setPen(QPen(QColor(255, 255, 255, 90), 1, Qt::DashLine));
    p.drawEllipse(c, radius / 2, radius / 2);
    p.drawLine(c - QPointF(radius, 0), c + QPointF(radius, 0));
    p.drawLine(c - QPointF(0, radius), c + QPointF(0, radius));
    const QPointF sun = toWidget(azimuth_, elevation_);
    p.setPen(QPen(QColor(120, 80, 0), 1.5));
    p.setBrush(QColor(255, 210, 60));
    p.drawEllipse(sun, 7, 7);
    p.setPen(palette().text().color());
    p.drawText(rect().adjusted(2, 0, -2, 0), Qt::AlignBottom | Qt::AlignRight,
               tr("%1°, %2° up").arg(double(azimuth_), 0, 'f', 0).arg(double(elevation_), 0, 'f', 0));
}

void SunDirectionWidget::moveTo(QPointF point)
{
    const auto [azimuth, elevation] = toAngles(point);
    doc_->edit(
        tr("Move the sun"),
        [&, a = azimuth, e = elevation](Project& p) {
            p.light.azimuth = a;
            p.light.elevation = e;
        },
        QStringLiteral("light.direction"));
}

void SunDirectionWidget::mousePressEvent(QMouseEvent* e)
{
    if (e->button() != Qt::LeftButton) return;
    dragging_ = true;
    doc_->beginGesture();
    moveTo(e->position());
}

void SunDirectionWidget::mouseMoveEvent(QMouseEvent* e)
{
    if (dragging_) moveTo(e->position());
}

void SunDirectionWidget::mouseReleaseEvent(QMouseEvent*)
{
    if (dragging_) doc_->endGesture();
    dragging_ = false;
}

} // namespace strata::ui

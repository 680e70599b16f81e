// The rebuild note over the viewport: RebuildIndicator.h.

#include "RebuildIndicator.h"

#include <QEvent>

namespace strata::ui {

RebuildIndicator::RebuildIndicator(QWidget* viewport)
    : QLabel(viewport)
{
    setObjectName(QStringLiteral("rebuildIndicator"));
    setStyleSheet(QStringLiteral("background: rgba(20, 20, 20, 190); color: #ffd27f; padding: 4px 10px; "
                                 "border-radius: 4px; font-weight: bold"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    hide();
    viewport->installEventFilter(this);
}

void RebuildIndicator::setStage(const QString& stage)
{
    if (stage == stage_ && !refusal_) return;
    stage_ = stage;
    refusal_ = false;
    if (stage.isEmpty()) {
        hide();
        return;
    }
    setText(tr("Rebuilding the terrain: %1 \u2026 (the previous mesh is shown)").arg(stage));
    adjustSize();
    place();
    show();
    raise();
}

void RebuildIndicator::setRefusal(const QString& summary)
{
    stage_.clear();
    refusal_ = true;
    setText(summary);
    adjustSize();
    place();
    show();
    raise();
}

bool RebuildIndicator::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == parentWidget() && event->type() == QEvent::Resize) place();
    return QLabel::eventFilter(watched, event);
}

void RebuildIndicator::place()
{
    // Top centre: the top left labels the first material pane, the bottom left holds the frame overlay.
    move((parentWidget()->width() - width()) / 2, 8);
}

} // namespace strata::ui

// Wheel events over unfocused value widgets scroll their dock: WheelGuard.h.

#include "WheelGuard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QScrollArea>
#include <QScrollBar>

namespace strata::ui {
namespace {

bool isValueWidget(const QObject* o)
{
    // A scroll area's own scroll bars are sliders too: they keep the wheel.
    if (qobject_cast<const QScrollBar*>(o)) return false;
    return qobject_cast<const QComboBox*>(o) || qobject_cast<const QAbstractSpinBox*>(o) ||
           qobject_cast<const QAbstractSlider*>(o);
}

QScrollArea* enclosingScrollArea(QWidget* w)
{
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(p)) return area;
    return nullptr;
}

} // namespace

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (!watched->isWidgetType() || !isValueWidget(watched)) return false;
    auto* w = static_cast<QWidget*>(watched);
    // Qt gives wheel focus before any filter sees the wheel event: take that focus policy away first.
    if (event->type() == QEvent::Polish && w->focusPolicy() == Qt::WheelFocus) w->setFocusPolicy(Qt::StrongFocus);
    if (event->type() != QEvent::Wheel || w->hasFocus()) return false;
    if (QScrollArea* area = enclosingScrollArea(w)) QApplication::sendEvent(area->verticalScrollBar(), event);
    return true; // never the value: without a scroll area around it, the wheel does nothing here
}

} // namespace strata::ui

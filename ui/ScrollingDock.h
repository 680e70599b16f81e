#pragma once
// The body of a dock in a vertical scroll area: no sideways scrolling, so the dock is as wide as the
// body's form needs, and tall forms scroll.

#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>

namespace strata::ui {

inline void setScrollingBody(QDockWidget* dock, QWidget* body)
{
    auto* scroll = new QScrollArea(dock);
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(body->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width() + 4);
    dock->setWidget(scroll);
}

} // namespace strata::ui

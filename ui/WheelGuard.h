#pragma once
// The mouse wheel over a dock scrolls the dock. A combo box, spin box or slider changes its value with the
// wheel only once it has focus (a click or Tab gives it): scrolling a long dock past an unfocused combo
// switched the Material dock from Pane 1 to Pane 2. Installed once, on the application.

#include <QObject>

namespace strata::ui {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace strata::ui

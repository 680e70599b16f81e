#pragma once
// Keys for the standard actions that also work where the platform theme binds none: on a plain X11
// session Qt's generic theme leaves QKeySequence::SaveAs (and others) empty, so Ctrl+Shift+S did nothing.
// The README's "Using the studio" table names these keys; a GUI test checks each action has its key.

#include <QKeySequence>
#include <QList>

#include <initializer_list>

namespace strata::ui {

// The platform's bindings for `key`, with each of `fallbacks` added that the platform does not bind.
QList<QKeySequence> standardKeysOr(QKeySequence::StandardKey key, std::initializer_list<QKeySequence> fallbacks);

} // namespace strata::ui

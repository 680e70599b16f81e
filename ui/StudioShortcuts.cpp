// Standard keys with fallbacks: StudioShortcuts.h.

#include "StudioShortcuts.h"

namespace strata::ui {

QList<QKeySequence> standardKeysOr(QKeySequence::StandardKey key, std::initializer_list<QKeySequence> fallbacks)
{
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    for (const QKeySequence& k : fallbacks)
        if (!keys.contains(k)) keys.append(k);
    return keys;
}

} // namespace strata::ui

#pragma once
// The studio's memory budget for terrain builds (core/BuildBudget.h), kept in the user's settings: a
// machine's setting, not a project's. Empty text means the default (a quarter of the machine's memory).

#include <QString>

#include <optional>

class QWidget;

namespace strata::ui {

// Applies the stored budget, if any; at start-up, before the first build. An environment variable
// (STRATA_MEMORY_BUDGET) stays in force when nothing is stored.
void applyStoredMemoryBudget();
// Stores and applies `text` ("6GiB"; empty: the default); a message naming the problem when it is not a size.
std::optional<QString> storeMemoryBudget(const QString& text);
// Asks for a new budget; true when it changed. Without dialogs (STRATA_NO_DIALOGS) nothing is asked.
bool askMemoryBudget(QWidget* parent);

} // namespace strata::ui

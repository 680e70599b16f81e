#include "MemoryBudgetSetting.h"

#include "BuildBudget.h"

#include <QInputDialog>
#include <QMessageBox>
#include <QSettings>

namespace strata::ui {
namespace {
const QString kKey = QStringLiteral("build/memoryBudget");
}

void applyStoredMemoryBudget()
{
    const QString text = QSettings().value(kKey).toString();
    if (text.isEmpty()) return;
    QString error;
    if (const auto bytes = parseByteSize(text, error)) setBuildBudgetBytes(*bytes);
}

std::optional<QString> storeMemoryBudget(const QString& text)
{
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty()) {
        QSettings().remove(kKey);
        setBuildBudgetBytes(0);
        return std::nullopt;
    }
    QString error;
    const auto bytes = parseByteSize(trimmed, error);
    if (!bytes) return error;
    QSettings().setValue(kKey, trimmed);
    setBuildBudgetBytes(*bytes);
    return std::nullopt;
}

bool askMemoryBudget(QWidget* parent)
{
    if (qEnvironmentVariableIsSet("STRATA_NO_DIALOGS")) return false;
    const QString label =
        QObject::tr("The most memory one terrain build may use (samples, mesh, occlusion), e.g. 4GiB.\n"
                    "Leave empty for the default: %1, a quarter of this machine's %2.\n"
                    "A build that would need more is refused, naming what drives its size.")
            .arg(formatBytes(defaultBuildBudgetBytes()), formatBytes(physicalMemoryBytes()));
    QString current = QSettings().value(kKey).toString();
    for (;;) {
        bool ok = false;
        const QString text = QInputDialog::getText(parent, QObject::tr("Memory Budget"), label, QLineEdit::Normal,
                                                   current, &ok);
        if (!ok) return false;
        const auto error = storeMemoryBudget(text);
        if (!error) return true;
        QMessageBox::warning(parent, QObject::tr("Memory Budget"), *error);
        current = text;
    }
}

} // namespace strata::ui

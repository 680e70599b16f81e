#include "ViewportQualityMenu.h"

#include "TerrainViewport.h"

#include <QActionGroup>
#include <QInputDialog>
#include <QMenu>
#include <QSettings>

namespace strata::ui {
namespace {
const QString kPreferenceKey = QStringLiteral("viewport/quality");
const QString kBudgetKey = QStringLiteral("viewport/frameBudgetMs");
using render::FrameBudget;
using render::FrameQualityPreference;

FrameQualityPreference storedPreference()
{
    FrameQualityPreference p = FrameQualityPreference::Auto;
    render::preferenceFromName(QSettings().value(kPreferenceKey).toString().toStdString(), p);
    return p;
}
} // namespace

void addViewportQualityMenu(QMenu* view, TerrainViewport* viewport)
{
    viewport->setFramePreference(storedPreference());
    // A stored budget that is not a number of milliseconds in range (edited by hand) is the default's.
    bool isNumber = false;
    const double stored = QSettings().value(kBudgetKey, FrameBudget::kDefaultBudgetMs).toDouble(&isNumber);
    viewport->setFrameBudgetMs(isNumber && stored >= FrameBudget::kMinBudgetMs && stored <= FrameBudget::kMaxBudgetMs
                                   ? stored
                                   : FrameBudget::kDefaultBudgetMs);

    QMenu* menu = view->addMenu(QObject::tr("Viewport &Quality"));
    auto* group = new QActionGroup(menu);
    const struct {
        QString label;
        FrameQualityPreference preference;
        const char* name;
    } choices[] = {
        {QObject::tr("&Auto: Reduced While Moving When Frames Are Slow"), FrameQualityPreference::Auto,
         "actionQualityAuto"},
        {QObject::tr("Always &Full"), FrameQualityPreference::AlwaysFull, "actionQualityFull"},
        {QObject::tr("Always Fa&st"), FrameQualityPreference::AlwaysFast, "actionQualityFast"}};
    for (const auto& c : choices) {
        QAction* a = menu->addAction(c.label);
        a->setObjectName(QLatin1String(c.name));
        a->setCheckable(true);
        a->setChecked(viewport->framePreference() == c.preference);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, viewport, [viewport, p = c.preference] {
            viewport->setFramePreference(p);
            QSettings().setValue(kPreferenceKey, QLatin1String(render::preferenceName(p)));
        });
    }
    menu->addSeparator();
    QAction* budget = menu->addAction(QObject::tr("Frame &Budget..."));
    budget->setObjectName(QStringLiteral("actionFrameBudget"));
    QObject::connect(budget, &QAction::triggered, viewport, [viewport] {
        if (qEnvironmentVariableIsSet("STRATA_NO_DIALOGS")) return;
        bool ok = false;
        const int ms = QInputDialog::getInt(
            viewport, QObject::tr("Frame Budget"),
            QObject::tr("The longest a frame may take while something moves, in milliseconds.\n"
                        "Frames that take longer are drawn at a reduced resolution until things rest."),
            int(viewport->frameBudgetMs()), int(FrameBudget::kMinBudgetMs), int(FrameBudget::kMaxBudgetMs), 10,
            &ok);
        if (!ok) return;
        viewport->setFrameBudgetMs(ms);
        QSettings().setValue(kBudgetKey, ms);
    });
}

} // namespace strata::ui

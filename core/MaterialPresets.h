#pragma once
// One-click layouts of the material view, among them the seed report's figures 7 and 8.

#include "ProjectSettings.h"

#include <QString>
#include <QStringList>

#include <span>

#include <optional>

namespace strata {

struct MaterialPreset {
    const char* name;
    const char* description;
};

// Every preset, in menu order.
std::span<const MaterialPreset> materialPresets();
QStringList materialPresetNames();

// The material view of preset `name` (panes, wipe, camera), built on `current` so that whatever a preset
// does not set (the camera target, the wipe position) is kept. nullopt for an unknown name.
std::optional<MaterialViewSettings> applyMaterialPreset(const QString& name,
                                                        const MaterialViewSettings& current);

// The one-click layout these settings are, if any (its panes and wipe, whatever the camera): what the
// Material dock's layout chooser shows, however the layout was applied. Empty when edited since.
QString matchingMaterialPreset(const MaterialViewSettings& current);

// The pane a new project gets, and a user adding a pane: the parameter table's defaults.
MaterialPane defaultMaterialPane();

// A pane's settings in a few words, for its label: "POM + shadow, h 0.05, 8-32 layers, brick".
QString materialPaneLabel(const MaterialPane& pane);
// The labels of a view's panes, in order. When the panes do not all show the same shape, each label
// starts with its shape ("cube: POM + shadow, ..."): in the shapes layout the settings alone are equal.
QStringList materialPaneLabels(const std::vector<MaterialPane>& panes);

} // namespace strata

#pragma once
// View > Viewport Quality: how the viewport keeps to its frame budget (Auto, Always Full, Always Fast) and
// the budget itself, kept in the user's settings: a machine's setting, not a project's.

class QMenu;

namespace strata::ui {

class TerrainViewport;

// Adds the submenu to `view`, applying the stored choice to `viewport` now.
void addViewportQualityMenu(QMenu* view, TerrainViewport* viewport);

} // namespace strata::ui

#pragma once
// The Material dock: the terrain's parallax (technique, height factor, layer counts; self-shadowing is
// the "occlusionShadowed" technique), and the material view's panes: the layout presets, the panes (add,
// remove, reorder, up to four) with the selected one's shape, texture set, technique, height factor,
// layers and tiling, and the A/B wipe.

#include "ListEditorButtons.h"
#include "ParamPanel.h"

#include <QDockWidget>

#include <memory>

class QComboBox;
class QVBoxLayout;

namespace strata::ui {

class MaterialDock : public QDockWidget {
    Q_OBJECT
public:
    MaterialDock(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);
    int selectedPane() const { return selected_; }

Q_SIGNALS:
    // A layout preset was chosen (the window applies it: it also moves the camera).
    void presetChosen(const QString& name);

private:
    ProjectDocument* doc_;
    ParamPanel* terrain_;
    ParamPanel* view_;
    QComboBox* panes_;
    QComboBox* presets_; // the one-click layouts; shows the one the panes are
    ListEditorButtons* buttons_;
    std::unique_ptr<ElementFields> fields_;
    int selected_ = 0;
    QVBoxLayout* paneLayout_;
};

} // namespace strata::ui

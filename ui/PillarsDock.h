#pragma once
// The Pillars dock: the cascades pillars as a list (add, remove, reorder) with the selected one's position
// and strength, and the top view where they are dragged over a live slice of the density.

#include "ListEditorButtons.h"
#include "ParamPanel.h"
#include "PillarTopView.h"

#include <QDockWidget>

#include <memory>

class QListWidget;
class QSlider;
class QVBoxLayout;

namespace strata::ui {

class PillarsDock : public QDockWidget {
    Q_OBJECT
public:
    PillarsDock(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);
    PillarTopView* topView() const { return view_; }

private:
    ProjectDocument* doc_;
    PillarTopView* view_;
    QSlider* sliceHeight_;
    QListWidget* list_;
    ListEditorButtons* buttons_;
    std::unique_ptr<ElementFields> fields_;
    QVBoxLayout* layout_;
};

} // namespace strata::ui

#pragma once
// The Density dock: the preset, every parameter of the active preset (from the parameter table), the
// seed with a randomise button, and the grid with the memory it will need.

#include "ParamPanel.h"

#include <QDockWidget>

class QLabel;

namespace strata::ui {

class DensityDock : public QDockWidget {
    Q_OBJECT
public:
    DensityDock(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);

private:
    ParamPanel* model_;
    ParamPanel* grid_;
    ParamPanel* mesh_ = nullptr;
    QLabel* memory_;
};

} // namespace strata::ui

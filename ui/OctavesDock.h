#pragma once
// The Noise Octaves dock: the octaves as a table (add, remove, reorder), the selected one's volume,
// frequency, amplitude and target, and the amplitude spectrum of them all.

#include "ListEditorButtons.h"
#include "ParamPanel.h"
#include "SpectrumPlot.h"

#include <QDockWidget>

#include <memory>

class QTableWidget;
class QVBoxLayout;

namespace strata::ui {

class OctavesDock : public QDockWidget {
    Q_OBJECT
public:
    OctavesDock(ProjectDocument* doc, QWidget* parent = nullptr);
    void refresh(const Project& project);
    QTableWidget* table() const { return table_; }

private:
    ProjectDocument* doc_;
    QTableWidget* table_;
    SpectrumPlot* plot_;
    ListEditorButtons* buttons_;
    std::unique_ptr<ElementFields> fields_;
    int selected_ = -1;
    QVBoxLayout* layout_;
};

} // namespace strata::ui

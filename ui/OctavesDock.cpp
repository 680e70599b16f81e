#include "OctavesDock.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace strata::ui {

OctavesDock::OctavesDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Noise Octaves"), parent)
    , doc_(doc)
{
    setObjectName(QStringLiteral("dockOctaves"));
    auto* body = new QWidget;
    layout_ = new QVBoxLayout(body);
    plot_ = new SpectrumPlot(body);
    layout_->addWidget(plot_);
    table_ = new QTableWidget(0, 4, body);
    table_->setObjectName(QStringLiteral("octaveTable"));
    table_->setHorizontalHeaderLabels({tr("Volume"), tr("Frequency"), tr("Amplitude"), tr("Target")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->verticalHeader()->setVisible(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers); // edited in the fields below
    table_->setMinimumHeight(120);
    layout_->addWidget(table_, 1);
    ListEditorButtons::Operations ops;
    ops.noun = tr("octave");
    ops.maxCount = kOctaveList.maxCount;
    ops.count = [](const Project& p) { return int(p.density.octaves.size()); };
    ops.insert = [](Project& p, int at) {
        NoiseOctave o;
        applyDefaults(octaveFields(), o);
        p.density.octaves.insert(p.density.octaves.begin() + at, o);
    };
    ops.remove = [](Project& p, int at) { p.density.octaves.erase(p.density.octaves.begin() + at); };
    ops.swap = [](Project& p, int a, int b) {
        std::swap(p.density.octaves[size_t(a)], p.density.octaves[size_t(b)]);
    };
    auto select = [this](int row) {
        selected_ = row;
        refresh(doc_->project());
    };
    buttons_ = new ListEditorButtons(
        doc, ops, [this] { return selected_; }, select, body);
    layout_->addWidget(buttons_);
    connect(table_, &QTableWidget::currentCellChanged, this, [select](int row) { select(row); });
    fields_ = std::make_unique<ElementFields>(doc, layout_, octaveFields(), kOctaveList,
                                              [](auto& p) { return &p.density.octaves; });
    setWidget(body);
}

void OctavesDock::refresh(const Project& project)
{
    const auto& octaves = project.density.octaves;
    const int n = int(octaves.size());
    if (selected_ >= n) selected_ = n - 1;
    {
        const QSignalBlocker block(table_);
        table_->setRowCount(n);
        for (int k = 0; k < n; ++k) {
            const NoiseOctave& o = octaves[size_t(k)];
            const QString cells[4] = {QString::number(o.volume), QString::number(double(o.frequency), 'g', 4),
                                      QString::number(double(o.amplitude), 'g', 4),
                                      o.target == NoiseTarget::Warp ? tr("warp") : tr("density")};
            for (int c = 0; c < 4; ++c) {
                if (!table_->item(k, c)) table_->setItem(k, c, new QTableWidgetItem);
                table_->item(k, c)->setText(cells[c]);
            }
        }
        if (selected_ >= 0) table_->setCurrentCell(selected_, 0);
    }
    plot_->setOctaves(octaves, selected_);
    fields_->show(selected_, project);
    buttons_->refresh(project);
}

} // namespace strata::ui

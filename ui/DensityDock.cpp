#include "DensityDock.h"

#include "BuildBudget.h"

#include "ProjectFile.h"
#include "ScrollingDock.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QRandomGenerator>
#include <QVBoxLayout>

namespace strata::ui {

DensityDock::DensityDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Density"), parent)
{
    setObjectName(QStringLiteral("dockDensity"));
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    model_ = new ParamPanel(doc, body);
    model_->add("density.preset");
    ParamEditor* seed = model_->add("density.seed");
    // The seed's row gains a button: a new random seed is one undoable edit like any other.
    auto* randomise = new QPushButton(tr("Randomise"), seed);
    randomise->setObjectName(QStringLiteral("randomiseSeed"));
    randomise->setToolTip(tr("A new random seed for the four noise volumes"));
    seed->layout()->addWidget(randomise);
    connect(randomise, &QPushButton::clicked, doc, [doc] {
        const int value = int(QRandomGenerator::global()->bounded(10000));
        doc->edit(tr("Randomise seed"), [value](Project& p) { p.density.seed = value; });
    });
    model_->addAll("density.", {"density.preset", "density.seed"});
    layout->addWidget(model_);

    auto* gridBox = new QGroupBox(tr("Grid"), body);
    auto* gridLayout = new QVBoxLayout(gridBox);
    grid_ = new ParamPanel(doc, gridBox);
    grid_->addAll("grid.");
    gridLayout->addWidget(grid_);
    memory_ = new QLabel(gridBox);
    memory_->setObjectName(QStringLiteral("gridMemory"));
    gridLayout->addWidget(memory_);
    layout->addWidget(gridBox);

    // How the surface is made from the grid (the seed's figure 11): vertices on edges and normals; and
    // whether it is closed where the rock meets the grid's bounds.
    auto* meshBox = new QGroupBox(tr("Surface"), body);
    auto* meshLayout = new QVBoxLayout(meshBox);
    mesh_ = new ParamPanel(doc, meshBox);
    mesh_->addAll("mesh.");
    meshLayout->addWidget(mesh_);
    layout->addWidget(meshBox);
    layout->addStretch(1);

    setScrollingBody(this, body);
}

void DensityDock::refresh(const Project& project)
{
    model_->refresh(project);
    grid_->refresh(project);
    mesh_->refresh(project);
    const GridSettings& g = project.grid;
    const long long voxels =
        (long long)g.blocksX * g.blocksY * g.blocksZ * g.voxelsPerBlock * g.voxelsPerBlock * g.voxelsPerBlock;
    // What the grid takes before its first triangle against the machine's budget (core/BuildBudget.h);
    // the mesh's own size is known only once the density is, and is checked by the build.
    const double fixed = gridFixedBytes(g), budget = buildBudgetBytes();
    const bool tooLarge = gridMemoryBytes(g) > kGridMemoryBudgetBytes;
    const bool over = tooLarge || fixed > budget;
    memory_->setText(tr("%1 x %2 x %3 blocks of %4^3: %L5 voxels, %6 before the mesh (budget %7)%8")
                         .arg(g.blocksX)
                         .arg(g.blocksY)
                         .arg(g.blocksZ)
                         .arg(g.voxelsPerBlock)
                         .arg(voxels)
                         .arg(formatBytes(fixed), formatBytes(budget))
                         .arg(tooLarge ? tr(" - larger than a project's grid may be: not meshed")
                              : over   ? tr(" - over the memory budget: not meshed")
                                       : QString()));
    memory_->setStyleSheet(over ? QStringLiteral("color: #c0392b") : QString());
}

} // namespace strata::ui

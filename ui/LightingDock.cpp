#include "LightingDock.h"

#include "ColourConfig.h"
#include "ScrollingDock.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QVBoxLayout>

namespace strata::ui {

LightingDock::LightingDock(ProjectDocument* doc, std::shared_ptr<const render::ColourConfig> config,
                           QWidget* parent)
    : QDockWidget(tr("Lighting, AO and Colour"), parent)
    , doc_(doc)
    , config_(std::move(config))
{
    setObjectName(QStringLiteral("dockLighting"));
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    auto group = [&](const QString& title) {
        auto* box = new QGroupBox(title, body);
        auto* l = new QVBoxLayout(box);
        l->setContentsMargins(2, 2, 2, 2);
        layout->addWidget(box);
        return l;
    };
    QVBoxLayout* sunBox = group(tr("Sun and sky"));
    sun_ = new SunDirectionWidget(doc, body);
    sunBox->addWidget(sun_, 0, Qt::AlignHCenter);
    light_ = new ParamPanel(doc, body);
    light_->addAll("light.");
    sunBox->addWidget(light_);
    QVBoxLayout* aoBox = group(tr("Ambient occlusion"));
    ao_ = new ParamPanel(doc, body);
    ao_->addAll("ao.");
    aoBox->addWidget(ao_);
    QVBoxLayout* colourBox = group(tr("Colour (OpenColorIO)"));
    colour_ = new ParamPanel(doc, body);
    // Display and view are the config's names: combo boxes of what it offers, not free text.
    display_ = new QComboBox(body);
    display_->setObjectName(QStringLiteral("colour.display"));
    view_ = new QComboBox(body);
    view_->setObjectName(QStringLiteral("colour.view"));
    if (config_)
        for (const std::string& d : config_->displays()) display_->addItem(QString::fromStdString(d));
    colour_->form()->addRow(tr("display"), display_);
    colour_->form()->addRow(tr("view"), view_);
    colour_->add("colour.exposure");
    colourBox->addWidget(colour_);
    connect(display_, &QComboBox::textActivated, this, [this](const QString& d) {
        // A display's first view, unless the current view exists there too.
        QString view = doc_->project().colour.view;
        if (config_) {
            const auto views = config_->views(d.toStdString());
            if (!views.empty() && std::find(views.begin(), views.end(), view.toStdString()) == views.end())
                view = QString::fromStdString(views.front());
        }
        doc_->edit(tr("Set colour.display"), [&](Project& p) {
            p.colour.display = d;
            p.colour.view = view;
        });
    });
    connect(view_, &QComboBox::textActivated, this, [this](const QString& v) {
        doc_->edit(tr("Set colour.view"), [&](Project& p) { p.colour.view = v; });
    });
    layout->addStretch(1);
    setScrollingBody(this, body);
}

void LightingDock::refresh(const Project& project)
{
    sun_->refresh(project);
    light_->refresh(project);
    ao_->refresh(project);
    colour_->refresh(project);
    const QSignalBlocker a(display_), b(view_);
    if (display_->findText(project.colour.display) < 0) display_->addItem(project.colour.display);
    display_->setCurrentText(project.colour.display);
    view_->clear();
    if (config_)
        for (const std::string& v : config_->views(project.colour.display.toStdString()))
            view_->addItem(QString::fromStdString(v));
    if (view_->findText(project.colour.view) < 0) view_->addItem(project.colour.view);
    view_->setCurrentText(project.colour.view);
}

} // namespace strata::ui

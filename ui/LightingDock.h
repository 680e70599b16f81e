#pragma once
// The Lighting, AO and Colour dock: the sun (a direction widget to drag, intensity, colour), the sky and
// fog, ambient occlusion (rays, ranges, strength), and colour management (OCIO display, view, exposure).

#include "ParamPanel.h"
#include "SunDirectionWidget.h"

#include <QDockWidget>

#include <memory>

class QComboBox;

namespace strata::render {
class ColourConfig;
}

namespace strata::ui {

class LightingDock : public QDockWidget {
    Q_OBJECT
public:
    LightingDock(ProjectDocument* doc, std::shared_ptr<const render::ColourConfig> config,
                 QWidget* parent = nullptr);
    void refresh(const Project& project);
    SunDirectionWidget* sun() const { return sun_; }

private:
    ProjectDocument* doc_;
    std::shared_ptr<const render::ColourConfig> config_;
    SunDirectionWidget* sun_;
    ParamPanel* light_;
    ParamPanel* ao_;
    ParamPanel* colour_;
    QComboBox* display_;
    QComboBox* view_;
};

} // namespace strata::ui

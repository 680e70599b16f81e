#pragma once
// The Texture Sets dock: the project's sets (add, remove), the selected set's name, its five image slots
// (thumbnails, missing badges with Locate, drag and drop) and the albedo's colour space; then the
// triplanar assignment of sets to the four projections, the blend sharpness and the texture scale.

#include "ListEditorButtons.h"
#include "ParamPanel.h"
#include "TextureSlotWidget.h"

#include <QDockWidget>

#include <QImage>

#include <array>
#include <map>
#include <memory>

class QComboBox;
class QLineEdit;
class QListWidget;
class QVBoxLayout;

namespace strata::render {
class ColourConfig;
class TextureCache;
} // namespace strata::render

namespace strata::ui {

class TexturesDock : public QDockWidget {
    Q_OBJECT
public:
    TexturesDock(ProjectDocument* doc, std::shared_ptr<render::TextureCache> cache,
                 std::shared_ptr<const render::ColourConfig> colour, QWidget* parent = nullptr);
    void refresh(const Project& project);
    // After the texture loader filled the cache: thumbnails can be made without reading files.
    void texturesLoaded();
    QListWidget* sets() const { return sets_; }
    TextureSlotWidget* slot(int index) const { return slots_[size_t(index)]; }

private:
    QImage thumbnail(const TextureSet& set, int slot, const ColourSettings& view) const;

    ProjectDocument* doc_;
    std::shared_ptr<render::TextureCache> cache_;
    std::shared_ptr<const render::ColourConfig> colour_;
    QListWidget* sets_;
    ListEditorButtons* buttons_;
    QLineEdit* name_;
    int selected_ = 0;
    QVBoxLayout* setLayout_;
    std::array<TextureSlotWidget*, 5> slots_{};
    std::array<QComboBox*, 4> projections_{};
    ParamPanel* triplanar_;
    bool loaded_ = false;
    mutable std::map<QString, QImage> thumbnails_; // by path and colour space
};

} // namespace strata::ui

#pragma once
// A note over the viewport while the terrain is being rebuilt ("Rebuilding the terrain: ambient
// occlusion..."), so an artist sees at the picture, not only in the status bar, that the mesh drawn is the
// previous one. A child label: showing or changing it draws no new GL frame (a frame of the stale mesh
// costs seconds on llvmpipe).

#include <QLabel>

namespace strata::ui {

class RebuildIndicator : public QLabel {
    Q_OBJECT
public:
    explicit RebuildIndicator(QWidget* viewport);

    // Shows the stage under way ("meshing", "ambient occlusion"); an empty stage hides the note.
    void setStage(const QString& stage);
    const QString& stage() const { return stage_; }
    // Shows why the last build was refused (the memory budget) until the next stage replaces it.
    void setRefusal(const QString& summary);
    bool showsRefusal() const { return refusal_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void place();

    QString stage_;
    bool refusal_ = false;
};

} // namespace strata::ui

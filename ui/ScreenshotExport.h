#pragma once
// A screenshot export off the GUI thread: its own headless GL context (render draws the same frame as
// `strata render`), the terrain meshed on the CPU unless the caller hands over the mesh it already has,
// the image rendered in tiles with progress and written whole or not at all, with the project embedded.

#include "Mesh.h"
#include "Project.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>

namespace strata::render {
class TextureCache;
class ColourConfig;
} // namespace strata::render

namespace strata::ui {

struct ScreenshotRequest {
    Project project; // with the view, colour and size settings the image is for
    QString path;
    int width = 1920;
    int height = 1080;
    int bitDepth = 0; // the format's default
    ViewMode view = ViewMode::Terrain;
    std::shared_ptr<const Mesh> mesh; // the viewport's CPU mesh of this project, if it has one
};

class ScreenshotExport : public QObject {
    Q_OBJECT
public:
    ScreenshotExport(std::shared_ptr<render::TextureCache> textures,
                     std::shared_ptr<const render::ColourConfig> colour, QObject* parent = nullptr);
    ~ScreenshotExport() override; // cancels and waits

    // Starts unless one is running (false then).
    bool start(ScreenshotRequest request);
    void cancel();
    bool running() const { return running_; }

Q_SIGNALS:
    // On the GUI thread. `fraction` 0..1 over meshing and rendering; `stage` says which.
    void progress(double fraction, const QString& stage);
    // An empty error on success; "cancelled" when cancelled (nothing written).
    void finished(const QString& error, const QString& path);

private:
    void run(ScreenshotRequest request);

    std::shared_ptr<render::TextureCache> textures_;
    std::shared_ptr<const render::ColourConfig> colour_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> running_{false};
    std::thread worker_;
};

} // namespace strata::ui

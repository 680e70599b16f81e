#pragma once
// Loads a project's texture sets off the GUI thread into a shared TextureCache. A missing or broken image
// becomes the checker placeholder and a warning naming the file; loading never blocks the project.
//
// Cancellable: the destructor (the window closing, Ctrl+Q) sets a flag the worker checks before each image
// and the decoder checks between bands of rows, then joins. The longest it can wait is one OIIO read call:
// a band of at most 64 rows for PNG, JPEG, TIFF and EXR files as they usually are (11 ms measured in a
// 16384^2 PNG), but the whole image for the layouts OIIO decodes in one go (TGA, interlaced PNG: 2 s for a
// 16384^2 grey one here; progressive JPEG; a TIFF stored as one strip), bounded by what one file may claim
// (TextureLimits), plus the read of the file's bytes (at most 1 GiB) if that is under way.

#include "Project.h"
#include "TextureCache.h"

#include <QObject>
#include <QStringList>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace strata::ui {

class TextureLoader : public QObject {
    Q_OBJECT
public:
    explicit TextureLoader(std::shared_ptr<render::TextureCache> cache, QObject* parent = nullptr);
    ~TextureLoader() override;

    // Replaces any waiting request; the one in progress finishes first. The cache forgets what these sets
    // do not use, so that images no longer shown stop counting against its budget.
    void request(const std::vector<TextureSet>& sets);

Q_SIGNALS:
    // On the GUI thread: how many images loaded, and one warning per image that did not (", shown as a
    // checker") or that was reduced (the size it was reduced to, and why).
    void finished(int loaded, const QStringList& warnings);

private:
    void run();

    std::shared_ptr<render::TextureCache> cache_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<std::vector<TextureSet>> pending_;
    bool quit_ = false;
    CancelFlag cancel_{false}; // the decode in progress stops at its next band of rows
    std::thread worker_;
};

} // namespace strata::ui

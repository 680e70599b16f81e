#pragma once
// Loads a project's texture sets off the GUI thread into a shared TextureCache. A missing or broken image
// becomes the checker placeholder and a warning naming the file; loading never blocks the project.

#include "Project.h"
#include "TextureImage.h"

#include <QObject>
#include <QStringList>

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

    // Replaces any waiting request; the one in progress finishes first.
    void request(const std::vector<TextureSet>& sets);

Q_SIGNALS:
    // On the GUI thread: how many images loaded, and one warning per image that did not.
    void finished(int loaded, const QStringList& warnings);

private:
    void run();

    std::shared_ptr<render::TextureCache> cache_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<std::vector<TextureSet>> pending_;
    bool quit_ = false;
    std::thread worker_;
};

} // namespace strata::ui

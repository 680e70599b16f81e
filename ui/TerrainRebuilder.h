#pragma once
// Meshes projects off the GUI thread. Requests coalesce: while one build runs, only the newest request
// waits, so dragging a slider never queues stale work, and the viewport keeps the old mesh until the
// new one is whole.

#include "Mesh.h"
#include "Project.h"
#include "TerrainBuilder.h"

#include <QObject>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace strata::ui {

class TerrainRebuilder : public QObject {
    Q_OBJECT
public:
    explicit TerrainRebuilder(QObject* parent = nullptr);
    ~TerrainRebuilder() override;

    void request(const Project& project);
    bool busy() const;

Q_SIGNALS:
    void started();
    // Delivered on the GUI thread.
    void finished(std::shared_ptr<const strata::Mesh> mesh, strata::TerrainBuildStats stats);

private:
    void run();

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<Project> pending_;
    bool building_ = false;
    bool quit_ = false;
    std::thread worker_;
};

} // namespace strata::ui

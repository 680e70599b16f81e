#pragma once
// Meshes projects off the GUI thread. Requests coalesce: a new request cancels the build in progress and
// replaces any waiting one, so dragging a slider never queues stale work. Each build reports twice: the
// mesh as soon as it is polygonised, then again with its ambient occlusion. The viewport keeps the old
// mesh until a new one is whole.

#include "Mesh.h"
#include "Project.h"
#include "TerrainBuilder.h"

#include <QObject>

#include <atomic>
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
    // All delivered on the GUI thread.
    void started();
    void meshReady(std::shared_ptr<const strata::Mesh> mesh, strata::TerrainBuildStats stats);
    void finished(std::shared_ptr<const strata::Mesh> mesh, strata::TerrainBuildStats stats);
    // The build was refused (over the memory budget): why, naming the parameters. No mesh follows; the
    // viewport keeps the last good one.
    void refused(const QString& reason);

private:
    void run();
    void post(bool complete, std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats);

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<Project> pending_;
    bool building_ = false;
    bool quit_ = false;
    CancelFlag cancel_{false};
    std::thread worker_;
};

} // namespace strata::ui

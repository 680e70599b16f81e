// The full-quality frame at rest (issue 17: "no GUI-thread work may block input for more than one frame
// budget"): on the real window with the default project, in the terrain view and the material view, an
// event-loop latency probe runs while the frame at rest after an orbit is drawn, and the largest gap between
// its ticks must stay within the frame budget; the frame presented is the frame drawn whole as before; input
// while it is drawn drops it for a new one.

#include "FrameBudget.h"
#include "GuiTestSettings.h"
#include "GuiTestWaits.h"
#include "MainWindow.h"
#include "ProjectDocument.h"
#include "TerrainViewport.h"

#include <QElapsedTimer>
#include <QAction>
#include <QDockWidget>
#include <QImage>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <cstdlib>

using strata::ui::MainWindow;
using strata::ui::TerrainViewport;

namespace {

const QString kBundled = QStringLiteral(":/projects/cascades.strata.json");

// Until the viewport draws nothing for a second: the frame at rest after the last change is on screen.
bool waitForRest(TerrainViewport* viewport)
{
    for (int tries = 0; tries < 60; ++tries) {
        QSignalSpy frames(viewport, &TerrainViewport::frameDrawn);
        // A frame at rest drawn in steps draws nothing until it is whole.
        if (!frames.wait(1000) && !viewport->restFrameInProgress()) return viewport->lastFrameQuality().isFull();
    }
    return false;
}

// A left-button drag of `steps` moves of 10 pixels across the viewport, each drawn before the next (the
// frames of an orbit, reduced by the budget), then the release.
void orbit(TerrainViewport* viewport, int steps)
{
    const QPointF centre = viewport->rect().center();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
    for (int step = 1; step <= steps; ++step) {
        QSignalSpy drawn(viewport, &TerrainViewport::frameDrawn);
        // QTest::mouseMove carries no buttons: the drag's moves are sent as the window system would.
        const QPointF at = centre + QPointF(10.0 * step, 0.0);
        QMouseEvent move(QEvent::MouseMove, at, viewport->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QCoreApplication::sendEvent(viewport, &move);
        QVERIFY(drawn.wait(10000));
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, (centre + QPointF(10.0 * steps, 0.0)).toPoint());
}

// Records the longest time between two ticks of a 5 ms timer: how long the event loop did not come round
// (input waits at most that long).
class LatencyProbe {
public:
    explicit LatencyProbe(QObject* context)
    {
        timer_.setInterval(5);
        timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&timer_, &QTimer::timeout, context, [this] {
            const qint64 now = clock_.nsecsElapsed();
            longestNs_ = std::max(longestNs_, now - lastNs_);
            lastNs_ = now;
        });
    }
    void start()
    {
        longestNs_ = 0;
        clock_.start();
        lastNs_ = 0;
        timer_.start();
    }
    // Stops, counting the time since the last tick too.
    double stopMs()
    {
        const qint64 now = clock_.nsecsElapsed();
        longestNs_ = std::max(longestNs_, now - lastNs_);
        timer_.stop();
        return double(longestNs_) / 1e6;
    }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 lastNs_ = 0, longestNs_ = 0;
};

// The share of pixels where two frames of the same size differ by more than `tolerance` in a channel.
double differingShare(const QImage& a, const QImage& b, int tolerance)
{
    const QImage x = a.convertToFormat(QImage::Format_RGBA8888), y = b.convertToFormat(QImage::Format_RGBA8888);
    qint64 differing = 0;
    for (int row = 0; row < x.height(); ++row) {
        const uchar* p = x.constScanLine(row);
        const uchar* q = y.constScanLine(row);
        for (int col = 0; col < x.width(); ++col) {
            bool off = false;
            for (int c = 0; c < 3; ++c) off = off || std::abs(int(p[col * 4 + c]) - int(q[col * 4 + c])) > tolerance;
            differing += off ? 1 : 0;
        }
    }
    return double(differing) / double(qint64(x.width()) * x.height());
}

// The window with the default project meshed, textured and at rest.
bool openAtRest(MainWindow& w)
{
    w.resize(1500, 1000);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) || !w.openProject(kBundled)) return false;
    if (!QTest::qWaitFor([&] { return strata::test::wholeMeshShown(w) && strata::test::occlusionShown(w); }, 60000)) {
        qWarning("the default project was not meshed");
        return false;
    }
    if (!QTest::qWaitFor([&] { return !w.textureStatus().isEmpty(); }, 30000)) {
        qWarning("its textures were not loaded");
        return false;
    }
    if (!waitForRest(w.viewport())) {
        qWarning("the viewport did not come to rest at full quality");
        return false;
    }
    return true;
}

// After an orbit, the frame at rest is drawn in steps while the event loop keeps coming round within one
// frame budget, nothing is drawn between the orbit's last frame and it, and it is the frame drawn whole.
void expectTheFrameAtRestInSteps(TerrainViewport* viewport)
{
    const double budgetMs = viewport->frameBudgetMs();
    if (viewport->lastFrameMs() <= budgetMs) QSKIP("full frames fit the frame budget here: nothing to spread");

    orbit(viewport, 4);
    QVERIFY(!viewport->lastFrameQuality().isFull());
    // The probe runs from the release (after the drag's last frame) until the frame at rest is presented.
    bool presented = false;
    int framesDrawn = 0; // from the first step on
    bool stepped = false;
    QObject context;
    QObject::connect(viewport, &TerrainViewport::frameDrawn, &context, [&] {
        presented = presented || viewport->lastFrameQuality().isFull();
        framesDrawn += stepped ? 1 : 0;
    });
    QTimer seeSteps; // whether the frame at rest is drawn in steps, and from when
    QObject::connect(&seeSteps, &QTimer::timeout, &context,
                     [&] { stepped = stepped || viewport->restFrameInProgress(); });
    seeSteps.start(1);
    LatencyProbe probe(&context);
    probe.start();
    QTRY_VERIFY_WITH_TIMEOUT(presented, 60000);
    const double longestMs = probe.stopMs();
    seeSteps.stop();
    QObject::disconnect(viewport, nullptr, &context, nullptr);
    qInfo("longest event-loop gap while the frame at rest was drawn: %.1f ms (budget %.0f ms, viewport "
          "%dx%d; %d steps, the longest issued in %.1f ms, %.0f ms of GPU time)",
          longestMs, budgetMs, viewport->width(), viewport->height(), viewport->lastRestFrameSteps(),
          viewport->lastRestFrameLongestStepMs(), viewport->lastFrameMs());
    // The budget, plus 60 ms for llvmpipe's noise on two shared cores (a step issued just as another
    // process takes the core, Qt composing the window after the frame). A frame at rest drawn whole
    // takes 0.6-1.4 s here (the terrain), 130-300 ms (the material view).
    const double boundMs = budgetMs + 60.0;
    QVERIFY2(longestMs < boundMs, qPrintable(QStringLiteral("the GUI thread was blocked for %1 ms (bound %2 ms)")
                                                 .arg(longestMs, 0, 'f', 1)
                                                 .arg(boundMs)));
    QVERIFY2(stepped, "the frame at rest was not drawn in steps");
    // The last frame stayed on screen until the whole frame at rest replaced it: no frame in between.
    QCOMPARE(framesDrawn, 1);

    // What is on screen (a grab presents the frame at rest again) is the frame drawn whole as before,
    // at the same camera: drawn again whole after a change that shows nothing new.
    const QImage inSteps = viewport->grabFramebuffer();
    QVERIFY(viewport->lastFrameQuality().isFull());
    viewport->setRestFrameInSteps(false);
    presented = false;
    QObject::connect(viewport, &TerrainViewport::frameDrawn, &context,
                     [&] { presented = presented || viewport->lastFrameQuality().isFull(); });
    viewport->setFramePreference(strata::render::FrameQualityPreference::Auto); // a frame, then the rest
    QTRY_VERIFY_WITH_TIMEOUT(presented, 60000);
    QObject::disconnect(viewport, nullptr, &context, nullptr);
    QVERIFY(!viewport->restFrameInProgress());
    const QImage whole = viewport->grabFramebuffer();
    viewport->setRestFrameInSteps(true);
    QCOMPARE(inSteps.size(), whole.size());
    // Within 2 of 255 a channel (llvmpipe draws the same passes either way; the tolerance only allows
    // for rounding), on all but 0.1 % of the pixels.
    const double share = differingShare(inSteps, whole, 2);
    qInfo("pixels differing by more than 2/255 from the frame drawn whole: %.4f %%", share * 100.0);
    QVERIFY2(share < 0.001, qPrintable(QStringLiteral("%1 % of the pixels differ").arg(share * 100.0)));
}

} // namespace

class RestFrameTest : public QObject {
    Q_OBJECT
    QTemporaryDir settingsDir_;
private Q_SLOTS:
    void initTestCase() { strata::test::isolateGuiTestSettings(settingsDir_); }

    // After an orbit of the default project, the full frame at rest is drawn while the event loop keeps
    // coming round within one frame budget.
    void theFrameAtRestBlocksTheEventLoopForNoMoreThanAFrameBudget()
    {
        MainWindow w;
        QVERIFY(openAtRest(w));
        expectTheFrameAtRestInSteps(w.viewport());
    }

    // The same in the material view (the techniques' four panes, each a parallax march per pixel), given
    // the whole window as an artist comparing materials does (the docks closed): its frame at rest is drawn
    // in bands of rows instead of whole in paintGL (80 ms beside the docks, ~190 ms without, on llvmpipe).
    void theMaterialViewsFrameAtRestBlocksTheEventLoopForNoMoreThanAFrameBudget()
    {
        MainWindow w;
        QVERIFY(openAtRest(w));
        for (QDockWidget* dock : w.findChildren<QDockWidget*>()) dock->close();
        w.findChild<QAction*>(QStringLiteral("actionMaterialView"))->trigger();
        QVERIFY(waitForRest(w.viewport()));
        qInfo("the material view's full frame: %.0f ms (its steps' GPU time)", w.viewport()->lastFrameMs());
        expectTheFrameAtRestInSteps(w.viewport());
    }

    // The material view's first frame is unmeasured: it is not drawn whole to find out what it costs (it
    // held the thread for 130-140 ms here with the docks closed), but fast, then the full frame in steps.
    void theFirstFullFrameOfAViewIsDrawnInSteps()
    {
        MainWindow w;
        QVERIFY(openAtRest(w));
        for (QDockWidget* dock : w.findChildren<QDockWidget*>()) dock->close();
        QVERIFY(waitForRest(w.viewport()));
        TerrainViewport* viewport = w.viewport();
        // Only a software rasteriser draws the unmeasured frame fast (a GPU draws it whole): the terrain's
        // full frames fitting the budget say this is a GPU.
        if (viewport->lastFrameMs() <= viewport->frameBudgetMs())
            QSKIP("full frames fit the frame budget here (a GPU): the first frame is drawn whole");
        QList<strata::render::FrameQuality> drawn;
        bool stepped = false;
        QObject context;
        LatencyProbe probe(&context);
        // From the first frame on (the switch itself uploads every pane's textures, which is not a frame's
        // work): a full frame drawn whole would be that first frame, which the first check below catches.
        connect(viewport, &TerrainViewport::frameDrawn, &context, [&] {
            if (drawn.isEmpty()) probe.start();
            drawn << viewport->lastFrameQuality();
        });
        QTimer seeSteps;
        connect(&seeSteps, &QTimer::timeout, &context, [&] { stepped = stepped || viewport->restFrameInProgress(); });
        seeSteps.start(1);
        w.findChild<QAction*>(QStringLiteral("actionMaterialView"))->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!drawn.isEmpty() && drawn.back().isFull(), 60000);
        const double longestMs = probe.stopMs();
        seeSteps.stop();
        qInfo("the material view's first frames: %lld, longest event-loop gap %.1f ms, the full frame in %d steps",
              qlonglong(drawn.size()), longestMs, viewport->lastRestFrameSteps());
        QVERIFY2(!drawn.front().isFull(), "the first frame, unmeasured, was drawn whole at full quality");
        QVERIFY2(stepped, "the first full frame was not drawn in steps");
        QCOMPARE(std::count_if(drawn.begin(), drawn.end(), [](const auto& q) { return q.isFull(); }), 1);
        const double boundMs = viewport->frameBudgetMs() + 60.0;
        QVERIFY2(longestMs < boundMs, qPrintable(QStringLiteral("the GUI thread was blocked for %1 ms (bound %2 ms)")
                                                     .arg(longestMs, 0, 'f', 1)
                                                     .arg(boundMs)));
    }

    // An orbit or an edit while the frame at rest is drawn drops it: the next frame is the new view's
    // (reduced, as any moving frame), and the frame at rest that follows shows the new view.
    void inputWhileTheFrameAtRestIsDrawnSupersedesIt()
    {
        MainWindow w;
        QVERIFY(openAtRest(w));
        TerrainViewport* viewport = w.viewport();
        if (viewport->lastFrameMs() <= viewport->frameBudgetMs())
            QSKIP("full frames fit the frame budget here: nothing to spread");

        // An orbit.
        orbit(viewport, 3);
        QTRY_VERIFY_WITH_TIMEOUT(viewport->restFrameInProgress(), 10000);
        const strata::CameraSettings before = viewport->camera();
        QList<strata::render::FrameQuality> drawn;
        const auto record = connect(viewport, &TerrainViewport::frameDrawn, this,
                                    [&] { drawn << viewport->lastFrameQuality(); });
        orbit(viewport, 1); // its move drops the frame at rest at once
        QVERIFY(!(viewport->camera() == before));
        QVERIFY(!drawn.isEmpty());
        QVERIFY2(!drawn.front().isFull(), "the frame at rest of the old view was shown after the orbit");
        QTRY_VERIFY_WITH_TIMEOUT(!drawn.isEmpty() && drawn.back().isFull(), 60000);
        QCOMPARE(std::count_if(drawn.begin(), drawn.end(), [](const auto& q) { return q.isFull(); }), 1);

        // An edit (the sun, through the document as the Lighting dock does).
        drawn.clear();
        orbit(viewport, 1);
        QTRY_VERIFY_WITH_TIMEOUT(viewport->restFrameInProgress(), 10000);
        w.document()->edit(QStringLiteral("sun"), [](strata::Project& p) { p.light.azimuth += 20.0f; });
        QVERIFY2(!viewport->restFrameInProgress(), "an edit left the frame at rest of the old light in progress");
        QTRY_VERIFY_WITH_TIMEOUT(!drawn.isEmpty() && drawn.back().isFull(), 60000);
        QVERIFY(!drawn.front().isFull());
        disconnect(record);
    }
};

QTEST_MAIN(RestFrameTest)
#include "RestFrameTest.moc"

// Sculpting on the real window (issue 15): sculpt mode from its key, the brush's outline over the rock, a
// scripted stroke that changes the mesh only within the brush's reach, one undo step that restores the
// mesh exactly, strokes on the default rock shown at full resolution while drawn, and the layer saved
// with the project and recovered from the autosave after a kill.

#include "BrushOutline.h"
#include "GuiTestSettings.h"
#include "GuiTestWaits.h"
#include "MainWindow.h"
#include "ProjectFile.h"
#include "RecoveryStore.h"
#include "SculptDock.h"
#include "SculptMode.h"
#include "SculptSession.h"
#include "TerrainViewport.h"

#include <QAbstractButton>
#include <QAction>
#include <QCursor>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

using strata::ui::MainWindow;

namespace {

const QString kSphere = QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/sphere.strata.json");
const QString kCascades = QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json");

using Key = std::tuple<long, long, long>;
Key quantised(glm::vec3 p)
{
    return {std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5)};
}

// The mesh's vertex positions farther than `reach` from every point of `path`, quantised and sorted.
std::vector<Key> verticesAway(const strata::Mesh& mesh, const std::vector<glm::vec3>& path, float reach)
{
    std::vector<Key> out;
    for (const glm::vec3& p : mesh.positions) {
        const bool near = std::any_of(path.begin(), path.end(), [&](glm::vec3 c) { return glm::length(p - c) < reach; });
        if (!near) out.push_back(quantised(p));
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Key> allVertices(const strata::Mesh& mesh)
{
    return verticesAway(mesh, {}, 0.0f);
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

// The window shown at 900 x 650 with `path` open (its mesh may still be on the way). A QVERIFY helper:
// call it, then `if (QTest::currentTestFailed()) return;`.
void showWith(MainWindow& w, const QString& path)
{
    w.resize(900, 650);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(path));
}

} // namespace

class SculptTest : public QObject {
    Q_OBJECT
    QTemporaryDir settingsDir_;

private Q_SLOTS:
    void initTestCase()
    {
        strata::test::isolateGuiTestSettings(settingsDir_);
        qputenv("STRATA_MESHER", "cpu");
    }

    void aStrokeChangesTheMeshWithinTheBrushAndUndoRestoresIt()
    {
        MainWindow w;
        showWith(w, kSphere);
        if (QTest::currentTestFailed()) return;
        QTRY_VERIFY_WITH_TIMEOUT(strata::test::wholeMeshShown(w) && strata::test::occlusionShown(w), 120000);
        const auto before = w.viewport()->mesh();
        QVERIFY(before && before->triangleCount() > 1000);
        strata::ui::SculptSession* session = w.sculptSession();
        QVERIFY(!session->active());

        // B turns sculpt mode on (the menu's key), and the dock's toggle follows.
        auto* mode = w.findChild<QAction*>(QStringLiteral("actionSculptMode"));
        QVERIFY(mode);
        QVERIFY(mode->shortcuts().contains(QKeySequence(Qt::Key_B)));
        mode->trigger();
        QVERIFY(session->active());
        strata::SculptBrush brush = session->brush();
        brush.tool = strata::SculptTool::Carve;
        brush.radius = 0.25f;
        brush.strength = 1.0f;
        session->setBrush(brush);

        // Hovering the rock shows the outline; off the rock it hides.
        QWidget* viewport = w.viewport();
        const QPointF centre(viewport->width() / 2.0, viewport->height() / 2.0);
        const auto first = w.sculptMode()->surfaceAt(centre);
        QVERIFY2(first, "the sphere is under the viewport's centre");
        sendMouse(viewport, QEvent::MouseMove, centre, Qt::NoButton);
        QVERIFY(w.sculptMode()->outline()->isVisible());
        QVERIFY(w.sculptMode()->outline()->polygon().size() > 10);
        sendMouse(viewport, QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);
        QVERIFY(!w.sculptMode()->outline()->isVisible());

        // A stroke: press at the centre, drag 40 pixels right, release.
        const int shown = w.meshesShown();
        const int steps = w.document()->undoStack()->count();
        std::vector<glm::vec3> path;
        sendMouse(viewport, QEvent::MouseButtonPress, centre, Qt::LeftButton);
        for (int dx = 0; dx <= 40; dx += 4) {
            const QPointF at = centre + QPointF(dx, 0);
            if (const auto hit = w.sculptMode()->surfaceAt(at)) path.push_back(hit->position);
            sendMouse(viewport, QEvent::MouseMove, at, Qt::LeftButton);
            if (dx == 20) {
                // A right click mid-stroke (the sun's drag outside a stroke) must not split its undo step.
                QMouseEvent press(QEvent::MouseButtonPress, at, viewport->mapToGlobal(at), Qt::RightButton,
                                  Qt::LeftButton | Qt::RightButton, Qt::NoModifier);
                QApplication::sendEvent(viewport, &press);
                QMouseEvent release(QEvent::MouseButtonRelease, at, viewport->mapToGlobal(at), Qt::RightButton,
                                    Qt::LeftButton, Qt::NoModifier);
                QApplication::sendEvent(viewport, &release);
                QVERIFY(session->inStroke());
            }
        }
        sendMouse(viewport, QEvent::MouseButtonRelease, centre + QPointF(40, 0), Qt::NoButton);
        QVERIFY(!session->inStroke());
        QVERIFY(session->dabsInStroke() > 1);
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        QCOMPARE(w.document()->undoStack()->text(steps), QStringLiteral("Carve stroke"));
        QVERIFY(!w.project().sculpt.empty());
        QVERIFY(w.document()->isModified());

        QTRY_VERIFY_WITH_TIMEOUT(strata::test::wholeMeshShown(w, shown) && strata::test::occlusionShown(w) &&
                                     w.viewport()->mesh() != before,
                                 120000);
        const auto carved = w.viewport()->mesh();
        // $STRATA_GUI_SHOTS=DIR: the window as it is now, hovering the stroke's end, for a person to look at.
        if (qEnvironmentVariableIsSet("STRATA_GUI_SHOTS")) {
            sendMouse(viewport, QEvent::MouseMove, centre + QPointF(40, 0), Qt::NoButton);
            QTest::qWait(1500);
            w.grab().save(QDir(qEnvironmentVariable("STRATA_GUI_SHOTS")).filePath(QStringLiteral("sculpt-stroke.png")));
        }
        // Within the brush's reach the rock changed; beyond it (the radius and a cell of the grid for the
        // interpolated surface) every vertex is where it was.
        const float cell = 2.0f / 96.0f;
        const float reach = brush.radius + 2.0f * cell;
        QVERIFY(allVertices(*carved) != allVertices(*before));
        QCOMPARE(verticesAway(*carved, path, reach), verticesAway(*before, path, reach));
        // The carve is a hole: the surface under the stroke's first point moved inwards.
        const auto after = w.sculptMode()->surfaceAt(centre);
        QVERIFY(after);
        QVERIFY(after->distance > first->distance + 0.01f);

        // In the material view sculpt mode stands aside: a left press there starts no stroke.
        w.document()->edit(QStringLiteral("Material view"), [](strata::Project& p) { p.view.mode = strata::ViewMode::Materials; });
        sendMouse(viewport, QEvent::MouseButtonPress, centre, Qt::LeftButton);
        QVERIFY(!session->inStroke());
        sendMouse(viewport, QEvent::MouseButtonRelease, centre, Qt::NoButton);
        w.document()->edit(QStringLiteral("Terrain view"), [](strata::Project& p) { p.view.mode = strata::ViewMode::Terrain; });
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);

        // One undo step restores the mesh exactly.
        const int shownCarved = w.meshesShown();
        w.document()->undoStack()->undo();
        QVERIFY(w.project().sculpt.empty());
        QTRY_VERIFY_WITH_TIMEOUT(strata::test::wholeMeshShown(w, shownCarved) && strata::test::occlusionShown(w),
                                 120000);
        QCOMPARE(allVertices(*w.viewport()->mesh()), allVertices(*before));
        QCOMPARE(w.viewport()->mesh()->indices.size(), before->indices.size());
        w.document()->undoStack()->redo();
        QVERIFY(!w.project().sculpt.empty());
    }

    void strokesOnTheDefaultRockShowAtFullResolutionWhileTheyAreDrawn()
    {
        // The default grid has a coarse stage for gestures; a stroke's dabs are updates of the full terrain
        // (core/TerrainBuilder.h), so the rock under the brush shows whole, with its occlusion, before the
        // button is released.
        MainWindow w;
        showWith(w, kCascades);
        if (QTest::currentTestFailed()) return;
        QTRY_VERIFY_WITH_TIMEOUT(strata::test::wholeMeshShown(w) && strata::test::occlusionShown(w), 120000);
        const auto before = w.viewport()->mesh();
        QVERIFY(before && before->triangleCount() > 400000);
        strata::ui::SculptSession* session = w.sculptSession();
        w.findChild<QAction*>(QStringLiteral("actionSculptMode"))->trigger();
        strata::SculptBrush brush = session->brush();
        brush.tool = strata::SculptTool::Add;
        brush.radius = 0.3f;
        brush.strength = 1.0f;
        session->setBrush(brush);

        QWidget* viewport = w.viewport();
        const QPointF centre(viewport->width() / 2.0, viewport->height() / 2.0);
        QVERIFY2(w.sculptMode()->surfaceAt(centre), "the rock is under the viewport's centre");
        const int shown = w.meshesShown();
        sendMouse(viewport, QEvent::MouseButtonPress, centre, Qt::LeftButton);
        sendMouse(viewport, QEvent::MouseMove, centre + QPointF(6, 0), Qt::LeftButton);
        QVERIFY(session->inStroke());
        QTRY_VERIFY_WITH_TIMEOUT(strata::test::wholeMeshShown(w, shown) && w.viewport()->mesh() != before, 120000);
        QVERIFY2(session->inStroke(), "the stroke is still being drawn");
        const auto during = w.viewport()->mesh();
        QVERIFY(strata::test::occlusionShown(w));
        QVERIFY2(during->triangleCount() > before->triangleCount() * 9 / 10,
                 "the full mesh, not the coarse stage (1/16 of the triangles)");
        QVERIFY(allVertices(*during) != allVertices(*before));
        // And the frames drawn while the stroke goes on draw it: not the coarse stage made before the stroke
        // (the frame budget draws a coarse mesh when it has one), of the rock without it.
        QTRY_VERIFY_WITH_TIMEOUT(w.viewport()->lastFrameTriangles() == during->triangleCount(), 30000);
        if (qEnvironmentVariableIsSet("STRATA_GUI_SHOTS")) // for a person to look at: the rock mid-stroke
            w.grab().save(QDir(qEnvironmentVariable("STRATA_GUI_SHOTS")).filePath(QStringLiteral("sculpt-during-stroke.png")));
        sendMouse(viewport, QEvent::MouseButtonRelease, centre + QPointF(6, 0), Qt::NoButton);
        QVERIFY(!session->inStroke());
    }

    // The outline follows the surface under the cursor when the camera moves without the mouse (the
    // wheel's zoom): it is drawn where the brush would sculpt now.
    void theOutlineFollowsAZoom()
    {
        MainWindow w;
        showWith(w, kSphere);
        if (QTest::currentTestFailed()) return;
        QWidget* viewport = w.viewport();
        const QPoint centre = viewport->rect().center();
        QCursor::setPos(viewport->mapToGlobal(centre));
        QTRY_VERIFY(viewport->mapFromGlobal(QCursor::pos()) == centre);
        w.sculptSession()->setActive(true);
        QVERIFY(w.sculptMode()->outline()->isVisible());
        const QPolygonF before = w.sculptMode()->outline()->polygon();
        const float distance = w.project().camera.distance;
        QWheelEvent wheel(QPointF(centre), QPointF(viewport->mapToGlobal(centre)), QPoint(0, 0), QPoint(0, 240),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(viewport, &wheel);
        QVERIFY2(w.project().camera.distance < distance, "the wheel zoomed in");
        QVERIFY(w.sculptMode()->outline()->isVisible());
        QVERIFY2(w.sculptMode()->outline()->polygon() != before, "the outline is where the rock is now");
    }

    void theLayerIsSavedWithTheProjectAndTheDockSaysItsSize()
    {
        QTemporaryDir dir;
        MainWindow w;
        showWith(w, kSphere);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(w.sculptDock()->layerText(), QStringLiteral("Nothing sculpted"));
        strata::ui::SculptSession* session = w.sculptSession();
        session->setActive(true);
        const auto hit = w.sculptMode()->surfaceAt(QPointF(w.viewport()->width() / 2.0, w.viewport()->height() / 2.0));
        QVERIFY(hit);
        QVERIFY(session->beginStroke(*hit));
        session->endStroke();
        QVERIFY(w.sculptDock()->layerText().contains(QLatin1String("blocks")));
        const QString path = dir.filePath(QStringLiteral("carved.strata.json"));
        QVERIFY(w.saveAs(path));
        const strata::ProjectLoad load = strata::loadProject(path);
        QVERIFY(load.ok());
        QVERIFY(load.project->sculpt == w.project().sculpt);
        // Clear Sculpting is one undo step back to the procedural terrain.
        w.findChild<QAction*>(QStringLiteral("actionClearSculpting"))->trigger();
        QVERIFY(w.project().sculpt.empty());
        QCOMPARE(w.sculptDock()->layerText(), QStringLiteral("Nothing sculpted"));
        w.document()->undoStack()->undo();
        QVERIFY(w.project().sculpt == load.project->sculpt);
        w.document()->markSaved(path);
    }

    // A project whose layer is damaged opens on its procedural rock and keeps the layer as it was read; a
    // stroke would replace it on the next save, so the first one asks, and a no keeps the file's layer.
    void aStrokeOverADamagedLayerAsksFirst()
    {
        QTemporaryDir dir;
        QFile sphere(kSphere);
        QVERIFY(sphere.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(sphere.readAll()).object();
        const QJsonObject damaged{{QStringLiteral("format"), 1},
                                  {QStringLiteral("origin"), QJsonArray{-2, -2, -2}},
                                  {QStringLiteral("spacing"), 0.05},
                                  {QStringLiteral("blocks"), 2},
                                  {QStringLiteral("data"), QStringLiteral("not base64 at all")}};
        root.insert(QStringLiteral("sculpt"), damaged);
        // Beside the bundled textures (through a link), so that the damaged layer is the load's only warning.
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("projects")));
        QVERIFY(QFile::link(QStringLiteral(STRATA_SOURCE_DIR "/resources/textures"), dir.filePath(QStringLiteral("textures"))));
        const QString path = dir.filePath(QStringLiteral("projects/damaged.strata.json"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QJsonDocument(root).toJson());
        }
        MainWindow w;
        showWith(w, path);
        if (QTest::currentTestFailed()) return;
        QVERIFY(w.project().sculpt.empty());
        strata::ui::SculptSession* session = w.sculptSession();
        session->setActive(true);
        const auto hit = w.sculptMode()->surfaceAt(QPointF(w.viewport()->width() / 2.0, w.viewport()->height() / 2.0));
        QVERIFY(hit);
        // The studio's own question: the press returns at once (a timer would otherwise have to close the
        // question for it to return), and no stroke starts while it is open.
        bool closedByTimer = false;
        QTimer rescue; // stopped once the press has returned: it must not close the questions asked below
        rescue.setSingleShot(true);
        QObject::connect(&rescue, &QTimer::timeout, &w, [&] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) {
                    closedByTimer = true;
                    box->button(QMessageBox::No)->click();
                }
        });
        rescue.start(5000);
        QVERIFY(!session->beginStroke(*hit));
        rescue.stop();
        QVERIFY2(!closedByTimer, "the question ran an event loop of its own inside the press");
        QMessageBox* question = nullptr;
        QTRY_VERIFY((question = w.findChild<QMessageBox*>(QStringLiteral("replaceDamagedLayerQuestion"))) &&
                    question->isVisible());
        QVERIFY(!session->beginStroke(*hit)); // asked already: no second question, no stroke
        QCOMPARE(w.findChildren<QMessageBox*>(QStringLiteral("replaceDamagedLayerQuestion")).size(), 1);
        QVERIFY2(w.notice().contains(QLatin1String("sculpt.data: damaged")), qPrintable(w.notice()));
        question->button(QMessageBox::No)->click();
        QVERIFY(w.project().sculpt.empty());
        QVERIFY2(w.notice().contains(QLatin1String("sculpt.data: damaged")), qPrintable(w.notice()));
        // Yes: the status bar no longer says the damaged layer is kept, since a save will replace it.
        QVERIFY(!session->beginStroke(*hit));
        QTRY_VERIFY((question = w.findChild<QMessageBox*>(QStringLiteral("replaceDamagedLayerQuestion"))) &&
                    question->isVisible());
        question->button(QMessageBox::Yes)->click();
        QVERIFY2(w.notice().contains(QLatin1String("replaces the damaged one when the project is saved")),
                 qPrintable(w.notice()));
        // The lambda below asks afresh: the same file opened again is another document.
        QVERIFY(w.openProject(path));

        QStringList asked;
        bool answer = false;
        session->setReplaceDamagedPrompt([&](const QString& q, strata::ui::SculptSession::ReplaceDamagedAnswer answered) {
            asked << q;
            answered(answer);
        });
        // No: no stroke, and a save keeps the damaged layer as the file had it.
        QVERIFY(!session->beginStroke(*hit));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.first().contains(QLatin1String("replaces the damaged one")), qPrintable(asked.first()));
        QVERIFY(w.project().sculpt.empty());
        const QString kept = dir.filePath(QStringLiteral("kept.strata.json"));
        QVERIFY(w.saveAs(kept));
        {
            QFile f(kept);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("sculpt")).toObject(), damaged);
        }
        // Yes: that press still starts nothing (its release went to the question); the next one sculpts,
        // without asking again, and the new layer is what a save writes.
        answer = true;
        QVERIFY(!session->beginStroke(*hit));
        QCOMPARE(asked.size(), 2);
        QVERIFY(session->beginStroke(*hit));
        session->endStroke();
        QCOMPARE(asked.size(), 2);
        QVERIFY(!w.project().sculpt.empty());
        const QString replaced = dir.filePath(QStringLiteral("replaced.strata.json"));
        QVERIFY(w.saveAs(replaced));
        const strata::ProjectLoad load = strata::loadProject(replaced);
        QVERIFY(load.ok());
        for (const strata::Diagnostic& d : load.warnings) QVERIFY2(!d.path.startsWith(QLatin1String("sculpt")), qPrintable(d.toString()));
        QVERIFY(load.project->sculpt == w.project().sculpt);
    }

    // Autosave carries the layer: a stroke, an autosave, a kill, and the recovered project has the same
    // offsets, so the same rock.
    void aStrokeSurvivesAKillThroughTheAutosave()
    {
        QTemporaryDir store;
        strata::SculptEdits carved;
        {
            auto recovery = std::make_shared<strata::ui::RecoveryStore>(store.path());
            MainWindow w(nullptr, recovery);
            showWith(w, kSphere);
            if (QTest::currentTestFailed()) return;
            strata::ui::SculptSession* session = w.sculptSession();
            session->setActive(true);
            const auto hit = w.sculptMode()->surfaceAt(QPointF(w.viewport()->width() / 2.0, w.viewport()->height() / 2.0));
            QVERIFY(hit);
            QVERIFY(session->beginStroke(*hit));
            session->endStroke();
            carved = w.project().sculpt;
            QVERIFY(!carved.empty());
            w.autosaveNow();
            recovery->abandonForTest(); // killed: no clean exit
        }
        auto recovery = std::make_shared<strata::ui::RecoveryStore>(store.path());
        MainWindow next(nullptr, recovery);
        next.show();
        next.setRecoveryPrompt([](const QString&) { return true; });
        QVERIFY(next.offerRecovery());
        QVERIFY(!next.project().sculpt.empty());
        QVERIFY(next.project().sculpt == carved);
        QCOMPARE(next.project().sculpt.hash, carved.hash);
        next.setSavePrompt([](const QString&) { return QMessageBox::Discard; });
        QVERIFY(next.close());
    }
};

QTEST_MAIN(SculptTest)
#include "SculptTest.moc"

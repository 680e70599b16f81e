#include "StudioApp.h"

#include "MainWindow.h"
#include "BuildBudget.h"
#include "MemoryBudgetSetting.h"

#include <QApplication>
#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>

#include <algorithm>
#include <cstdio>

namespace strata::ui {

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
}

int runStudio(int& argc, char** argv, const QString& projectPath)
{
    // Without a display Qt's xcb platform aborts; say what to do instead.
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        std::fprintf(stderr,
                     "strata: the studio needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set.\n"
                     "  Headless work: strata validate|mesh PROJECT ... (strata --help)\n"
                     "  A virtual display: xvfb-run -a strata %s\n",
                     projectPath.toLocal8Bit().constData());
        return 1;
    }
    setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Strata"));
    QApplication::setOrganizationName(QStringLiteral("Strata"));
    applyStoredMemoryBudget(); // before the first build
    if (auto problem = memoryBudgetEnvironmentProblem())
        std::fprintf(stderr, "strata: %s; using the default\n", qPrintable(*problem));
    MainWindow window;
    // A first start opens on most of the screen (the docks need room); later starts restore the last size.
    if (!QSettings().contains(QStringLiteral("window/geometry"))) {
        const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
        window.resize(std::min(1920, std::max(1024, int(screen.width() * 0.92))),
                      std::min(1200, std::max(700, int(screen.height() * 0.92))));
    }
    window.show();
    window.openProject(projectPath.isEmpty() ? QString::fromLatin1(kBundledDefaultProject) : projectPath);
    // A studio that did not exit cleanly left its autosave: offer it once the window is up.
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return app.exec();
}

} // namespace strata::ui

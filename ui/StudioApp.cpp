#include "StudioApp.h"

#include "MainWindow.h"

#include <QApplication>
#include <QSurfaceFormat>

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
    setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Strata"));
    QApplication::setOrganizationName(QStringLiteral("Strata"));
    MainWindow window;
    window.resize(1280, 800);
    window.show();
    window.openProject(projectPath.isEmpty() ? QString::fromLatin1(kBundledDefaultProject) : projectPath);
    return app.exec();
}

} // namespace strata::ui

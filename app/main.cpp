// strata: the studio, or a headless subcommand (CommandLine.h).

#include "CommandLine.h"
#include "StudioApp.h"

#include <QCoreApplication>

int main(int argc, char** argv)
{
    QStringList args;
    for (int i = 1; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
    if (strata::app::isCommandLine(args)) {
        // No display and no GL: a core application is enough.
        QCoreApplication app(argc, argv);
        return strata::app::runCommandLine(args);
    }
    return strata::ui::runStudio(argc, argv, args.value(0));
}

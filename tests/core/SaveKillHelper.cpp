// The child of SaveKillLoopTest: saves the old and the new project (SaveKillProjects.h) over PATH in
// turn, through saveProject, until it is killed. Prints "ready" once, before the first save.

#include "ProjectFile.h"
#include "SaveKillProjects.h"

#include <cstdio>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: strata_save_kill_helper PATH\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    const strata::Project projects[2] = {strata::savekill::newProject(), strata::savekill::oldProject()};
    std::fputs("ready\n", stdout);
    std::fflush(stdout);
    // Bounded, so a test that fails to kill it does not leave it running for ever.
    for (int i = 0; i < 100000; ++i)
        if (auto error = strata::saveProject(projects[i % 2], path)) {
            std::fprintf(stderr, "strata_save_kill_helper: %s\n", error->toLocal8Bit().constData());
            return 1;
        }
    return 0;
}

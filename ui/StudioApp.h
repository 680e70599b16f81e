#pragma once

#include <QString>

namespace strata::ui {

// Sets the GL format, creates the application and the main window on `projectPath` (the bundled
// cascades project when empty), and runs the event loop.
int runStudio(int& argc, char** argv, const QString& projectPath);

// The OpenGL format every Strata window asks for: 4.5 core (4.3 is the minimum the renderers check).
void setDefaultSurfaceFormat();

inline const char* kBundledDefaultProject = ":/projects/cascades.strata.json";

} // namespace strata::ui

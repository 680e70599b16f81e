#pragma once
// The headless subcommands of the strata binary (validate, mesh) and --help / --version. They need no
// display and no GL.

#include <QStringList>

namespace strata::app {

// True unless the arguments ask for the GUI ("strata" or "strata PROJECT"). args excludes the program name.
bool isCommandLine(const QStringList& args);
// Runs a subcommand, --help or --version, or reports a usage error; returns the exit code.
int runCommandLine(const QStringList& args);

// The text of `strata --help`.
QString helpText();

} // namespace strata::app

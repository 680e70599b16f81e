#pragma once
// What every GUI test run starts with: no modal dialogs, and settings, recent files and autosaves in a
// folder of the run's own, empty, so no test sees the user's or another run's state.

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace strata::test {

// In initTestCase(); `dir` must outlive the tests.
inline void isolateGuiTestSettings(const QTemporaryDir& dir)
{
    qputenv("STRATA_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(dir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.path());
    QSettings().clear();
}

} // namespace strata::test

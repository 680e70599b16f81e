#pragma once
// The two projects the kill-during-save test alternates (tests/core/SaveKillLoopTest.cpp and its child,
// SaveKillHelper.cpp): different sizes, so a file cut short or mixed from both is never either.

#include "ParamTable.h"
#include "Project.h"
#include "ProjectFile.h"

namespace strata::savekill {

inline Project oldProject()
{
    return Project::defaults();
}

inline Project newProject()
{
    Project p = Project::defaults();
    p.density.shelf = 2;
    // A few kilobytes more than the old one: the write is not one small block.
    for (int i = 0; i < 48; ++i) {
        CameraBookmark b;
        applyDefaults(bookmarkFields(), b);
        b.name = QStringLiteral("bookmark %1").arg(i);
        b.camera.yaw = float(i);
        p.view.bookmarks.push_back(b);
    }
    return p;
}

} // namespace strata::savekill

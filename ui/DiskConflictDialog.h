#pragma once
// The question Save asks when the project's file changed on disk since this window read or wrote it
// (FileOnDisk): write over it, save elsewhere, load the file as it is now, or do nothing.

#include <QString>

class QWidget;

namespace strata::ui {

enum class DiskConflictChoice {
    Overwrite, // write ours over theirs (theirs stays as NAME.bak)
    SaveAs,    // ours to another file; theirs stays as it is
    Reload,    // theirs in the window; our changes are discarded
    Cancel,    // nothing written, nothing discarded
};

// "p.strata.json was changed on disk by another program since you opened it." `since`: what this
// window last did with the file ("opened it", "last saved it", ...).
QString diskConflictQuestion(const QString& fileName, const QString& since);

// A modal message box with the four choices; Save As is the default (it loses nothing), Escape cancels.
DiskConflictChoice askDiskConflict(QWidget* parent, const QString& question, const QString& fileName);

} // namespace strata::ui

#include "DiskConflictDialog.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

namespace strata::ui {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("DiskConflictDialog", text);
}

} // namespace

QString diskConflictQuestion(const QString& fileName, const QString& since)
{
    return tr("%1 was changed on disk by another program since you %2.").arg(fileName, since);
}

DiskConflictChoice askDiskConflict(QWidget* parent, const QString& question, const QString& fileName)
{
    QMessageBox box(QMessageBox::Warning, tr("File changed on disk"), question, QMessageBox::NoButton,
                    parent);
    box.setObjectName(QStringLiteral("diskConflictBox"));
    box.setInformativeText(tr("Overwrite replaces that version with yours (it is kept as %1.bak). Save As "
                              "writes yours to another file and leaves it alone. Reload from Disk shows that "
                              "version and discards your changes.")
                               .arg(fileName));
    QPushButton* overwrite = box.addButton(tr("&Overwrite"), QMessageBox::DestructiveRole);
    QPushButton* saveAs = box.addButton(tr("Save &As..."), QMessageBox::AcceptRole);
    QPushButton* reload = box.addButton(tr("&Reload from Disk"), QMessageBox::ResetRole);
    QPushButton* cancel = box.addButton(QMessageBox::Cancel);
    overwrite->setObjectName(QStringLiteral("overwrite"));
    saveAs->setObjectName(QStringLiteral("saveAs"));
    reload->setObjectName(QStringLiteral("reload"));
    box.setDefaultButton(saveAs);
    box.setEscapeButton(cancel);
    box.exec();
    if (box.clickedButton() == overwrite) return DiskConflictChoice::Overwrite;
    if (box.clickedButton() == saveAs) return DiskConflictChoice::SaveAs;
    if (box.clickedButton() == reload) return DiskConflictChoice::Reload;
    return DiskConflictChoice::Cancel;
}

} // namespace strata::ui

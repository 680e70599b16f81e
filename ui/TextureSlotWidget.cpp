#include "TextureSlotWidget.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMimeData>
#include <QPushButton>

namespace strata::ui {

bool isImageFileName(const QString& path)
{
    static const QStringList suffixes = {"png", "jpg", "jpeg", "tif", "tiff", "exr", "tga"};
    return suffixes.contains(QFileInfo(path).suffix().toLower());
}

TextureSlotWidget::TextureSlotWidget(const QString& slotName, QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("slot_") + slotName);
    setAcceptDrops(true);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 1, 0, 1);
    thumbnail_ = new QLabel(this);
    thumbnail_->setFixedSize(40, 40);
    thumbnail_->setFrameShape(QFrame::StyledPanel);
    thumbnail_->setAlignment(Qt::AlignCenter);
    layout->addWidget(thumbnail_);
    auto* name = new QLabel(slotName, this);
    name->setMinimumWidth(64);
    layout->addWidget(name);
    file_ = new QLabel(this);
    file_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(file_, 1);
    colourSpace_ = new QComboBox(this);
    colourSpace_->setObjectName(QStringLiteral("colourSpace"));
    colourSpace_->setToolTip(tr("The OCIO colour space the image is read in (Raw: data, not converted)"));
    layout->addWidget(colourSpace_);
    connect(colourSpace_, &QComboBox::textActivated, this, &TextureSlotWidget::colourSpaceChosen);
    badge_ = new QLabel(tr("missing"), this);
    badge_->setObjectName(QStringLiteral("missingBadge"));
    badge_->setStyleSheet(
        QStringLiteral("background: #c0392b; color: white; border-radius: 3px; padding: 1px 4px"));
    layout->addWidget(badge_);
    locate_ = new QPushButton(tr("Locate..."), this);
    locate_->setObjectName(QStringLiteral("locate"));
    layout->addWidget(locate_);
    connect(locate_, &QPushButton::clicked, this, [this] {
        const QString start = path_.isEmpty() ? QString() : QFileInfo(path_).absolutePath();
        const QString p = QFileDialog::getOpenFileName(
            this, tr("Locate image"), start, tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.tga)"));
        if (!p.isEmpty()) Q_EMIT fileChosen(p);
    });
    setToolTip(tr("Drop an image file here to use it for %1").arg(slotName));
}

void TextureSlotWidget::setColourSpaces(const QStringList& names)
{
    const QSignalBlocker block(colourSpace_);
    const QString current = colourSpace_->currentText();
    colourSpace_->clear();
    colourSpace_->addItems(names);
    colourSpace_->setCurrentText(current);
}

void TextureSlotWidget::show(const QString& path, const QString& colourSpace, const QImage& thumbnail)
{
    {
        const QSignalBlocker block(colourSpace_);
        // A name the config lacks stays visible (the loader reports it), so nothing is changed behind the
        // back.
        if (colourSpace_->findText(colourSpace) < 0) colourSpace_->addItem(colourSpace);
        colourSpace_->setCurrentText(colourSpace);
    }
    path_ = path;
    file_->setText(path.isEmpty() ? tr("(none)") : QFileInfo(path).fileName());
    file_->setToolTip(path);
    const bool missing = isMissing();
    badge_->setVisible(missing);
    badge_->setToolTip(missing ? tr("%1 is not there; it renders as a checker").arg(path) : QString());
    locate_->setVisible(missing || path.isEmpty());
    locate_->setText(missing ? tr("Locate...") : tr("Choose..."));
    thumbnail_->setPixmap(thumbnail.isNull() || missing ? QPixmap() : QPixmap::fromImage(thumbnail));
}

bool TextureSlotWidget::hasThumbnail() const
{
    return !thumbnail_->pixmap().isNull();
}

bool TextureSlotWidget::isMissing() const
{
    return !path_.isEmpty() && !QFileInfo::exists(path_);
}

void TextureSlotWidget::dragEnterEvent(QDragEnterEvent* e)
{
    const auto urls = e->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile() && isImageFileName(urls.first().toLocalFile()))
        e->acceptProposedAction();
}

void TextureSlotWidget::dropEvent(QDropEvent* e)
{
    const auto urls = e->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile()) Q_EMIT fileChosen(urls.first().toLocalFile());
}

} // namespace strata::ui

#include "TextureSlotWidget.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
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
    // Two rows beside the thumbnail, so the button fits the dock at its default width:
    // [name  file.png              ]
    // [colour space v] [missing] [Replace...]
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(0, 1, 0, 1);
    layout->setHorizontalSpacing(6);
    layout->setVerticalSpacing(2);
    thumbnail_ = new QLabel(this);
    thumbnail_->setFixedSize(40, 40);
    thumbnail_->setFrameShape(QFrame::StyledPanel);
    thumbnail_->setAlignment(Qt::AlignCenter);
    layout->addWidget(thumbnail_, 0, 0, 2, 1);
    auto* name = new QLabel(QStringLiteral("<b>%1</b>").arg(slotName), this);
    name->setMinimumWidth(52);
    layout->addWidget(name, 0, 1);
    file_ = new QLabel(this);
    file_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A long file name must not widen the dock: it is elided to the room there is (whole in the tooltip).
    file_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(file_, 0, 2, 1, 3);
    colourSpace_ = new QComboBox(this);
    colourSpace_->setObjectName(QStringLiteral("colourSpace"));
    colourSpace_->setToolTip(tr("The OCIO colour space the image is read in (Raw: data, not converted)"));
    colourSpace_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    colourSpace_->setMinimumContentsLength(10);
    layout->addWidget(colourSpace_, 1, 1, 1, 2);
    connect(colourSpace_, &QComboBox::textActivated, this, &TextureSlotWidget::colourSpaceChosen);
    badge_ = new QLabel(tr("missing"), this);
    badge_->setObjectName(QStringLiteral("missingBadge"));
    badge_->setStyleSheet(
        QStringLiteral("background: #c0392b; color: white; border-radius: 3px; padding: 1px 4px"));
    layout->addWidget(badge_, 1, 3);
    locate_ = new QPushButton(tr("Choose..."), this);
    locate_->setObjectName(QStringLiteral("locate"));
    layout->addWidget(locate_, 1, 4);
    layout->setColumnStretch(2, 1);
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
    fileName_ = path.isEmpty() ? tr("(none)") : QFileInfo(path).fileName();
    elideFileName();
    file_->setToolTip(path);
    const bool missing = isMissing();
    badge_->setVisible(missing);
    badge_->setToolTip(missing ? tr("%1 is not there; it renders as a checker").arg(path) : QString());
    // Always there: an image can be replaced by a click, not only by a drop.
    locate_->setText(missing ? tr("Locate...") : path.isEmpty() ? tr("Choose...") : tr("Replace..."));
    locate_->setToolTip(missing ? tr("Find the missing image") : tr("Pick an image file for this slot"));
    thumbnail_->setPixmap(thumbnail.isNull() || missing ? QPixmap() : QPixmap::fromImage(thumbnail));
}

void TextureSlotWidget::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    elideFileName();
}

void TextureSlotWidget::elideFileName()
{
    file_->setText(file_->fontMetrics().elidedText(fileName_, Qt::ElideMiddle, std::max(40, file_->width())));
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

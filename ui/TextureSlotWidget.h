#pragma once
// One image slot of a texture set (albedo, normal, height, roughness, AO): a thumbnail, the file name, a
// "missing" badge with a Locate button when the file is not there, and a drop target for image files.

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace strata::ui {

class TextureSlotWidget : public QWidget {
    Q_OBJECT
public:
    TextureSlotWidget(const QString& slotName, QWidget* parent = nullptr);
    // The colour spaces a slot may be declared in (the OCIO config's).
    void setColourSpaces(const QStringList& names);
    // The slot's file (absolute, or empty), its colour space and its thumbnail (null when there is none).
    void show(const QString& path, const QString& colourSpace, const QImage& thumbnail);
    bool isMissing() const;
    bool hasThumbnail() const;

Q_SIGNALS:
    // The user chose a file for the slot (dropped, or located with the file dialog).
    void fileChosen(const QString& path);
    void colourSpaceChosen(const QString& name);

protected:
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    void elideFileName();

    QLabel* thumbnail_;
    QLabel* file_;
    QLabel* badge_;
    QPushButton* locate_;
    QComboBox* colourSpace_;
    QString path_;
    QString fileName_; // shown elided in file_
};

// Whether a dropped file looks like an image the texture loader reads.
bool isImageFileName(const QString& path);

} // namespace strata::ui

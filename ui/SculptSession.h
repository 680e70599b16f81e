#pragma once
// The studio's sculpting (issue 15), without widgets: sculpt mode, the brush, and strokes made into edits
// of the document's sculpt layer. A stroke is one gesture, so its dabs merge into one undo step named
// after the tool ("Carve stroke"); each dab is an edit, so the mesh follows the stroke as it is made.
// The brush is the artist's tool, not the document: it is kept in the settings, never in the project.

#include "SculptBrush.h"
#include "TerrainPick.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace strata {
class DensityKernel;
class DensitySimdKernel;
} // namespace strata

namespace strata::ui {

class ProjectDocument;

class SculptSession : public QObject {
    Q_OBJECT
public:
    explicit SculptSession(ProjectDocument* doc, QObject* parent = nullptr);
    ~SculptSession() override;

    bool active() const { return active_; }
    void setActive(bool active);
    const SculptBrush& brush() const { return brush_; }
    // Out-of-range values are brought into the brush's ranges (the widgets offer no others); the radius
    // also stops at radiusLimit(), the largest the project's grid takes (brushRadiusLimit).
    void setBrush(const SculptBrush& brush);
    float radiusLimit() const;
    // `[` and `]`: the radius by a factor, as painting tools step it.
    void scaleRadius(float factor);

    // Where the ray (world origin and direction) meets the terrain as it is now, layer included.
    std::optional<SurfaceHit> pick(glm::vec3 origin, glm::vec3 direction);

    // A stroke: starts where the cursor meets the rock (one dab there), follows it (a dab every quarter
    // radius along the way), ends on release. Each dab is one edit of the document inside the stroke's
    // gesture. False when no stroke could start (sculpt mode off, no rock under the cursor).
    bool beginStroke(const SurfaceHit& at);
    void continueStroke(const SurfaceHit& at);
    // The cursor left the rock: the stroke goes on, but its next dab is where the cursor meets rock again,
    // not along a line through the air to there.
    void liftStroke();
    void endStroke();
    bool inStroke() const { return stroking_; }

    // Asked before a stroke would start a new layer over a damaged one the project keeps as it was read
    // (core/ProjectReader.cpp: saving keeps it, and a new layer would replace it on the next save). The
    // prompt shows the question and returns at once (no event loop of its own under the mouse press that
    // asked); `answered(true)` later lets strokes start, from the next press, for this document. Until
    // then, and unset, no such stroke starts: nothing is lost without someone saying so.
    using ReplaceDamagedAnswer = std::function<void(bool yes)>;
    using ReplaceDamagedPrompt = std::function<void(const QString& question, ReplaceDamagedAnswer answered)>;
    void setReplaceDamagedPrompt(ReplaceDamagedPrompt prompt) { replaceDamaged_ = std::move(prompt); }
    int dabsInStroke() const { return dabs_; }

    // Removes every sculpted edit (one undo step).
    void clearLayer();

    static QString toolName(SculptTool tool);

Q_SIGNALS:
    void activeChanged(bool active);
    void brushChanged(const strata::SculptBrush& brush);

private:
    void dab(const std::vector<glm::vec3>& centres);
    bool mayReplaceDamagedLayer();
    // The project's density kernel, made again only when its density settings change.
    const DensityKernel& kernel();
    const DensitySimdKernel& simdKernel();

    ProjectDocument* doc_;
    bool active_ = false;
    SculptBrush brush_;
    bool stroking_ = false;
    int dabs_ = 0;
    float travelled_ = -1.0f;
    glm::vec3 last_{0.0f};
    SurfaceHit first_;
    ReplaceDamagedPrompt replaceDamaged_;
    bool replacingDamagedAgreed_ = false; // for this document
    bool askingReplaceDamaged_ = false;   // the question is open
    unsigned documentNumber_ = 0;         // counts documents: an answer about an earlier one is dropped
    struct Kernels;
    std::unique_ptr<Kernels> kernels_;
};

} // namespace strata::ui

#include "SculptSession.h"

#include "DensityEvaluation.h"
#include "DensityKernel.h"
#include "DensitySimdKernel.h"
#include "ProjectDocument.h"
#include "SculptLayerJson.h"

#include <QPointer>
#include <QSettings>

#include <glm/geometric.hpp>

#include <algorithm>

namespace strata::ui {

namespace {

const QString kToolKey = QStringLiteral("sculpt/tool");
const QString kRadiusKey = QStringLiteral("sculpt/radius");
const QString kStrengthKey = QStringLiteral("sculpt/strength");
const QString kFalloffKey = QStringLiteral("sculpt/falloff");

SculptBrush withinRanges(SculptBrush b)
{
    b.radius = std::clamp(std::isfinite(b.radius) ? b.radius : 0.3f, kBrushMinRadius, kBrushMaxRadius);
    b.strength = std::clamp(std::isfinite(b.strength) ? b.strength : 0.5f, 0.0f, 1.0f);
    b.falloff = std::clamp(std::isfinite(b.falloff) ? b.falloff : 0.5f, 0.0f, 1.0f);
    return b;
}

} // namespace

struct SculptSession::Kernels {
    DensitySettings settings;
    std::optional<DensityKernel> kernel;
    std::optional<DensitySimdKernel> simd;
};

SculptSession::SculptSession(ProjectDocument* doc, QObject* parent)
    : QObject(parent)
    , doc_(doc)
    , kernels_(std::make_unique<Kernels>())
{
    QSettings s;
    SculptBrush b;
    b.tool = SculptTool(std::clamp(s.value(kToolKey, 0).toInt(), 0, 3));
    b.radius = s.value(kRadiusKey, double(b.radius)).toFloat();
    b.strength = s.value(kStrengthKey, double(b.strength)).toFloat();
    b.falloff = s.value(kFalloffKey, double(b.falloff)).toFloat();
    brush_ = withinRanges(b);
    // Another grid (another project, a resolution edit) may hold a brush this large no more.
    connect(doc_, &ProjectDocument::projectChanged, this, [this](const ProjectChange& change) {
        if (change.reset || change.affects(ChangeAspect::Mesh)) setBrush(brush_);
        if (change.reset) { // another document, asked again
            replacingDamagedAgreed_ = askingReplaceDamaged_ = false;
            ++documentNumber_;
        }
    });
}

SculptSession::~SculptSession() = default;

void SculptSession::setActive(bool active)
{
    if (active == active_) return;
    if (!active && stroking_) endStroke();
    active_ = active;
    Q_EMIT activeChanged(active);
}

float SculptSession::radiusLimit() const
{
    const Project& p = doc_->project();
    return brushRadiusLimit(p.sculpt.empty() ? SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid))
                                             : p.sculpt.layer->lattice());
}

void SculptSession::setBrush(const SculptBrush& brush)
{
    SculptBrush b = withinRanges(brush);
    // A dab's work grows with the cube of its radius in samples (SculptBrush.h): past the grid's limit the
    // radius stops there, and the dock shows it.
    b.radius = std::min(b.radius, radiusLimit());
    if (b.tool == brush_.tool && b.radius == brush_.radius && b.strength == brush_.strength &&
        b.falloff == brush_.falloff)
        return;
    brush_ = b;
    QSettings s;
    s.setValue(kToolKey, int(b.tool));
    s.setValue(kRadiusKey, double(b.radius));
    s.setValue(kStrengthKey, double(b.strength));
    s.setValue(kFalloffKey, double(b.falloff));
    Q_EMIT brushChanged(brush_);
}

void SculptSession::scaleRadius(float factor)
{
    SculptBrush b = brush_;
    b.radius *= factor;
    setBrush(b);
}

const DensityKernel& SculptSession::kernel()
{
    const DensitySettings& now = doc_->project().density;
    if (!kernels_->kernel || !(kernels_->settings == now)) {
        kernels_->settings = now;
        kernels_->kernel.emplace(now);
        kernels_->simd.reset();
    }
    return *kernels_->kernel;
}

const DensitySimdKernel& SculptSession::simdKernel()
{
    const DensityKernel& k = kernel();
    if (!kernels_->simd) kernels_->simd.emplace(k);
    return *kernels_->simd;
}

std::optional<SurfaceHit> SculptSession::pick(glm::vec3 origin, glm::vec3 direction)
{
    const Project& p = doc_->project();
    const DensityKernel& density = kernel();
    const SculptLayer* layer = p.sculpt.empty() ? nullptr : p.sculpt.layer.get();
    return pickSurface([&](glm::vec3 x) { return density(x) + (layer ? layer->sample(x) : 0.0f); },
                       GridGeometry::fromSettings(p.grid), origin, direction);
}

QString SculptSession::toolName(SculptTool tool)
{
    switch (tool) {
    case SculptTool::Add: return tr("Add");
    case SculptTool::Carve: return tr("Carve");
    case SculptTool::Smooth: return tr("Smooth");
    case SculptTool::Flatten: return tr("Flatten");
    }
    return {};
}

bool SculptSession::mayReplaceDamagedLayer()
{
    const Project& p = doc_->project();
    if (replacingDamagedAgreed_ || !p.sculpt.empty() || !p.unknownKeys.contains(QLatin1String(kSculptKey)))
        return true;
    // The press that asked starts no stroke (the answer comes later); the next one after a yes does.
    if (askingReplaceDamaged_ || !replaceDamaged_) return false;
    askingReplaceDamaged_ = true;
    replaceDamaged_(tr("This project's sculpted edits could not be read (its file's layer is damaged), so "
                       "the rock is shown without them, and saving keeps the damaged layer as it is. A "
                       "stroke starts a new layer, which replaces the damaged one when you save. "
                       "Start a new layer?"),
                    [self = QPointer<SculptSession>(this), asked = documentNumber_](bool yes) {
                        if (!self || self->documentNumber_ != asked) return;
                        self->askingReplaceDamaged_ = false;
                        self->replacingDamagedAgreed_ = yes;
                    });
    return false;
}

bool SculptSession::beginStroke(const SurfaceHit& at)
{
    if (!active_ || stroking_ || !mayReplaceDamagedLayer()) return false;
    stroking_ = true;
    dabs_ = 0;
    travelled_ = -1.0f;
    first_ = at;
    last_ = at.position;
    doc_->beginGesture();
    dab(dabsAlong(std::span<const glm::vec3>(&at.position, 1), brush_.radius, travelled_));
    return true;
}

void SculptSession::continueStroke(const SurfaceHit& at)
{
    if (!stroking_) return;
    // A jump of more than two radii (off one pillar onto rock behind it) starts a new run of dabs there:
    // dabs along the straight line between would cut or raise rock the cursor never went over.
    if (travelled_ < 0.0f || glm::length(at.position - last_) > 2.0f * brush_.radius) {
        travelled_ = -1.0f;
        last_ = at.position;
        dab(dabsAlong(std::span<const glm::vec3>(&at.position, 1), brush_.radius, travelled_));
        return;
    }
    const glm::vec3 path[2] = {last_, at.position};
    last_ = at.position;
    dab(dabsAlong(path, brush_.radius, travelled_));
}

void SculptSession::liftStroke()
{
    if (stroking_) travelled_ = -1.0f;
}

void SculptSession::endStroke()
{
    if (!stroking_) return;
    stroking_ = false;
    doc_->endGesture();
}

void SculptSession::dab(const std::vector<glm::vec3>& centres)
{
    if (centres.empty()) return;
    const Project& p = doc_->project();
    const GridGeometry grid = GridGeometry::fromSettings(p.grid);
    // A layer is made on the project's grid, so that its samples are the grid's (exact, SculptLayer.h).
    SculptLayer layer = p.sculpt.empty() ? SculptLayer(SculptLattice::ofGrid(grid)) : *p.sculpt.layer;
    const DensitySimdKernel& simd = simdKernel();
    const DensityOnGrid procedural = [&](const GridGeometry& g, ScalarField& out) { evaluateDensity(simd, g, out); };
    SculptBox changed;
    for (const glm::vec3& c : centres) {
        // Flatten keeps the plane of the stroke's first point, so a stroke levels one shelf.
        const SculptDab d{c, first_.position, first_.normal};
        changed.include(applyDab(layer, brush_, d, procedural));
    }
    dabs_ += int(centres.size());
    if (changed.empty()) return;
    SculptEdits edits = SculptEdits::edited(p.sculpt, std::move(layer), changed);
    doc_->edit(tr("%1 stroke").arg(toolName(brush_.tool)), [&](Project& q) { q.sculpt = std::move(edits); },
               QStringLiteral("sculpt.stroke"));
}

void SculptSession::clearLayer()
{
    if (doc_->project().sculpt.empty()) return;
    doc_->edit(tr("Clear the sculpted edits"), [](Project& q) { q.sculpt = {}; });
}

} // namespace strata::ui

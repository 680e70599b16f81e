#include "ParamEditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMenu>
#include <QSlider>

#include <cmath>

namespace strata::ui {
namespace {

constexpr int kSliderSteps = 1000;

int decimalsFor(double step)
{
    if (step <= 0) return 3;
    return std::clamp(int(std::ceil(-std::log10(step))), 0, 6);
}

} // namespace

ParamBinding bindProjectParam(const ProjectParam& p)
{
    ParamBinding b;
    b.key = toQString(p.key);
    const QString key = b.key;
    b.label = readableName(p.key);
    describeFrom(b, p);
    auto get = p.get;
    auto set = p.set;
    b.get = [get](const Project& project) -> std::optional<ParamValue> { return get(project); };
    b.set = [set](Project& project, const ParamValue& v) { set(project, v); };
    return b;
}

ParamEditor::ParamEditor(ProjectDocument* doc, ParamBinding binding, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
    , binding_(std::move(binding))
{
    setObjectName(binding_.key);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    const ParamBinding& b = binding_;
    QString range;
    switch (b.type) {
    case ParamType::Float:
    case ParamType::Int: {
        number_ = new QDoubleSpinBox(this);
        number_->setRange(b.min, b.max);
        number_->setDecimals(b.type == ParamType::Int ? 0 : decimalsFor(b.step));
        number_->setSingleStep(b.step > 0 ? b.step : 1.0);
        number_->setKeyboardTracking(false); // a typed number is one edit, on Enter or focus out
        number_->setMinimumWidth(80);
        slider_ = new QSlider(Qt::Horizontal, this);
        slider_->setRange(0, kSliderSteps);
        layout->addWidget(slider_, 1);
        layout->addWidget(number_);
        connect(number_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
            if (!refreshing_) commit(ParamValue{v});
        });
        connect(slider_, &QSlider::sliderPressed, doc_, &ProjectDocument::beginGesture);
        connect(slider_, &QSlider::sliderReleased, doc_, &ProjectDocument::endGesture);
        // A refused value leaves the held slider where the mouse was: back to the project's value.
        connect(slider_, &QSlider::sliderReleased, this, [this] { refresh(doc_->project()); });
        connect(slider_, &QSlider::valueChanged, this, [this](int position) {
            if (refreshing_) return;
            double v = sliderToValue(position);
            if (binding_.type == ParamType::Int) v = std::round(v);
            commit(ParamValue{v});
        });
        range = tr("range %1 to %2 (slider %3 to %4)")
                    .arg(b.min, 0, 'g', 6)
                    .arg(b.max, 0, 'g', 6)
                    .arg(b.softMin, 0, 'g', 6)
                    .arg(b.softMax, 0, 'g', 6);
        break;
    }
    case ParamType::Bool:
        check_ = new QCheckBox(this);
        layout->addWidget(check_);
        layout->addStretch(1);
        connect(check_, &QCheckBox::toggled, this, [this](bool on) {
            if (!refreshing_) commit(ParamValue{on});
        });
        break;
    case ParamType::Enum:
        combo_ = new QComboBox(this);
        combo_->addItems(b.enumNames);
        layout->addWidget(combo_, 1);
        connect(combo_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
            if (!refreshing_) commit(ParamValue{name});
        });
        range = tr("one of %1").arg(b.enumNames.join(QStringLiteral(", ")));
        break;
    case ParamType::Vec3:
        for (int a = 0; a < 3; ++a) {
            vector_[a] = new QDoubleSpinBox(this);
            vector_[a]->setRange(b.min, b.max);
            vector_[a]->setDecimals(decimalsFor(b.step));
            vector_[a]->setSingleStep(b.step);
            vector_[a]->setKeyboardTracking(false);
            layout->addWidget(vector_[a], 1);
            connect(vector_[a], &QDoubleSpinBox::valueChanged, this, [this] {
                if (!refreshing_)
                    commit(ParamValue{
                        glm::dvec3(vector_[0]->value(), vector_[1]->value(), vector_[2]->value())});
            });
        }
        range = tr("each component %1 to %2").arg(b.min, 0, 'g', 6).arg(b.max, 0, 'g', 6);
        break;
    case ParamType::String:
    case ParamType::Path:
        text_ = new QLineEdit(this);
        layout->addWidget(text_, 1);
        connect(text_, &QLineEdit::editingFinished, this, [this] {
            if (!refreshing_) commit(ParamValue{text_->text()});
        });
        break;
    }
    QString tip = QStringLiteral("<b>%1</b><br>%2<br>default %3")
                      .arg(b.key, b.description.toHtmlEscaped(), formatValue(b.defaultValue).toHtmlEscaped());
    if (!range.isEmpty()) tip += QStringLiteral("; ") + range.toHtmlEscaped();
    tip += tr("<br><i>Right-click to reset to the default.</i>");
    setToolTip(tip);
    for (QWidget* w : findChildren<QWidget*>()) w->setToolTip(tip);
}

double ParamEditor::sliderToValue(int position) const
{
    return binding_.softMin + (binding_.softMax - binding_.softMin) * double(position) / kSliderSteps;
}

int ParamEditor::valueToSlider(double value) const
{
    const double span = binding_.softMax - binding_.softMin;
    if (span <= 0) return 0;
    return std::clamp(int(std::lround((value - binding_.softMin) / span * kSliderSteps)), 0, kSliderSteps);
}

void ParamEditor::commit(const ParamValue& value)
{
    ParamValue v = value;
    // The widgets' ranges are the hard range already; numbers are rounded to the table's step only by
    // the spin box's display, never silently changed here.
    const ParamBinding& b = binding_;
    doc_->edit(
        tr("Set %1").arg(b.key), [&](Project& p) { b.set(p, v); }, b.key);
}

void ParamEditor::refresh(const Project& project)
{
    const auto value = binding_.get(project);
    setEnabled(value.has_value());
    if (!value) return;
    refreshing_ = true;
    if (const double* d = std::get_if<double>(&*value)) {
        if (number_) {
            // Enough decimals to show the value as stored (0.047 is not "0.05"), never fewer than the step's.
            if (binding_.type == ParamType::Float) {
                int decimals = decimalsFor(binding_.step);
                while (decimals < 6 &&
                       std::abs(std::round(*d * std::pow(10.0, decimals)) / std::pow(10.0, decimals) - *d) >
                           1e-6 * std::max(1.0, std::abs(*d)))
                    ++decimals;
                if (decimals > number_->decimals()) number_->setDecimals(decimals);
            }
            number_->setValue(*d);
        }
        if (slider_ && !slider_->isSliderDown()) slider_->setValue(valueToSlider(*d));
    } else if (const bool* on = std::get_if<bool>(&*value)) {
        if (check_) check_->setChecked(*on);
    } else if (const QString* s = std::get_if<QString>(&*value)) {
        if (combo_) combo_->setCurrentText(*s);
        if (text_ && text_->text() != *s) text_->setText(*s);
    } else if (const glm::dvec3* v = std::get_if<glm::dvec3>(&*value)) {
        for (int a = 0; a < 3; ++a)
            if (vector_[a]) vector_[a]->setValue((*v)[a]);
    }
    refreshing_ = false;
}

void ParamEditor::contextMenuEvent(QContextMenuEvent* e)
{
    QMenu menu(this);
    QAction* reset = menu.addAction(tr("Reset to Default (%1)").arg(formatValue(binding_.defaultValue)));
    reset->setObjectName(QStringLiteral("actionReset"));
    if (menu.exec(e->globalPos()) == reset) resetToDefault();
}

} // namespace strata::ui

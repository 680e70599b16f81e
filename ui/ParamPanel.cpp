#include "ParamPanel.h"

#include <QBoxLayout>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace strata::ui {

ParamPanel::ParamPanel(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
    , form_(new QFormLayout(this))
{
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form_->setContentsMargins(6, 6, 6, 6);
}

ParamEditor* ParamPanel::add(std::string_view key, const QString& label)
{
    const ProjectParam* p = findProjectParam(key);
    if (!p) qFatal("ParamPanel: no parameter %.*s", int(key.size()), key.data());
    ParamBinding b = bindProjectParam(*p);
    if (!label.isEmpty()) b.label = label;
    return add(std::move(b), p->presets);
}

ParamEditor* ParamPanel::add(ParamBinding binding, unsigned presets)
{
    const QString label = binding.label;
    auto* editor = new ParamEditor(doc_, std::move(binding), this);
    form_->addRow(label, editor);
    rows_.push_back({editor, presets});
    return editor;
}

void ParamPanel::addAll(std::string_view prefix, std::initializer_list<std::string_view> except)
{
    for (const ProjectParam& p : projectParams()) {
        if (p.key.substr(0, prefix.size()) != prefix) continue;
        if (std::find(except.begin(), except.end(), p.key) != except.end()) continue;
        add(p.key);
    }
}

void ParamPanel::refresh(const Project& project)
{
    const unsigned active = presetBit(project.density.preset);
    for (const Row& r : rows_) {
        r.editor->refresh(project);
        form_->setRowVisible(r.editor, (r.presets & active) != 0);
    }
}

void ElementFields::reserveRoom(const ListDef& list)
{
    room_ = new QWidget;
    auto* layout = new QVBoxLayout(room_);
    layout->setContentsMargins(0, 0, 0, 0);
    hint_ = new QLabel(QObject::tr("Select an entry to edit it (%1).").arg(toQString(list.description)), room_);
    hint_->setWordWrap(true);
    hint_->setAlignment(Qt::AlignCenter);
    hint_->setEnabled(false);
    layout->addWidget(hint_);
    // As tall as the fields will be: measured on a panel of the same rows.
    ParamPanel measure(doc_);
    populate_(&measure, 0);
    room_->setMinimumHeight(measure.sizeHint().height());
    into_->addWidget(room_);
}

void ElementFields::show(int index, const Project& project)
{
    if (index != index_ || (!panel_ && index >= 0)) {
        delete panel_;
        panel_ = nullptr;
        index_ = index;
        if (index >= 0) {
            panel_ = new ParamPanel(doc_, room_);
            populate_(panel_, index);
            room_->layout()->addWidget(panel_);
        }
    }
    hint_->setVisible(!panel_);
    if (panel_) panel_->refresh(project);
}

} // namespace strata::ui

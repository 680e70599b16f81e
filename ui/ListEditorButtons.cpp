#include "ListEditorButtons.h"

#include <QHBoxLayout>
#include <QPushButton>

namespace strata::ui {

ListEditorButtons::ListEditorButtons(ProjectDocument* doc, Operations ops, std::function<int()> selected,
                                     std::function<void(int)> select, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
    , ops_(std::move(ops))
    , selected_(std::move(selected))
    , select_(std::move(select))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    add_ = new QPushButton(tr("Add"), this);
    remove_ = new QPushButton(tr("Remove"), this);
    up_ = new QPushButton(tr("Up"), this);
    down_ = new QPushButton(tr("Down"), this);
    for (auto [b, name] : {std::pair{add_, "add"}, {remove_, "remove"}, {up_, "up"}, {down_, "down"}}) {
        b->setObjectName(QLatin1String(name));
        layout->addWidget(b);
    }
    layout->addStretch(1);
    connect(add_, &QPushButton::clicked, this, [this] {
        const int at = selected_() < 0 ? ops_.count(doc_->project()) : selected_() + 1;
        doc_->edit(tr("Add %1").arg(ops_.noun), [&](Project& p) { ops_.insert(p, at); });
        select_(at);
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int at = selected_();
        if (at < 0) return;
        doc_->edit(tr("Remove %1 %2").arg(ops_.noun).arg(at + 1), [&](Project& p) { ops_.remove(p, at); });
        select_(std::min(at, ops_.count(doc_->project()) - 1));
    });
    connect(up_, &QPushButton::clicked, this, [this] {
        const int at = selected_();
        if (at <= 0) return;
        doc_->edit(tr("Move %1 %2 up").arg(ops_.noun).arg(at + 1),
                   [&](Project& p) { ops_.swap(p, at, at - 1); });
        select_(at - 1);
    });
    connect(down_, &QPushButton::clicked, this, [this] {
        const int at = selected_();
        if (at < 0 || at + 1 >= ops_.count(doc_->project())) return;
        doc_->edit(tr("Move %1 %2 down").arg(ops_.noun).arg(at + 1),
                   [&](Project& p) { ops_.swap(p, at, at + 1); });
        select_(at + 1);
    });
}

void ListEditorButtons::refresh(const Project& project)
{
    const int n = ops_.count(project), at = selected_();
    add_->setEnabled(n < ops_.maxCount);
    add_->setToolTip(n < ops_.maxCount ? tr("Add a %1 after the selected one").arg(ops_.noun)
                                       : tr("At most %1 (the shader's capacity)").arg(ops_.maxCount));
    remove_->setEnabled(at >= 0 && at < n && n > ops_.minCount);
    up_->setEnabled(at > 0 && at < n);
    down_->setEnabled(at >= 0 && at + 1 < n);
}

} // namespace strata::ui

#pragma once
// One editor widget per parameter of the parameter table (core/ParamTable.h), for a project scalar or a
// field of a list element: a spin box with a slider over the soft range for numbers, a check box, a combo
// box for enumerations, three spin boxes for vectors, a line edit for text. Its tooltip gives the meaning,
// the default and the range; right-click resets it to the default. Every change is an undoable edit of
// the document; a slider drag is one undo step.

#include "ParamTable.h"
#include "ProjectDocument.h"

#include <QWidget>

#include <functional>

class QAbstractSpinBox;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSlider;

namespace strata::ui {

// A FieldDef of any owner, type-erased: where the value lives in the project.
struct ParamBinding {
    QString key;   // for messages, undo text and merging: "density.shelf", "density.pillars[1].x"
    QString label; // what the form shows
    ParamType type{};
    ParamValue defaultValue;
    double min{}, max{}, softMin{}, softMax{}, step{};
    QString description;
    QStringList enumNames;
    std::function<std::optional<ParamValue>(const Project&)> get; // nullopt: the owner is gone
    std::function<void(Project&, const ParamValue&)> set;
};

ParamBinding bindProjectParam(const ProjectParam& p);
// A field of element `index` of a list of the project; `list` is a generic lambda giving the list of a
// const or mutable project (`[](auto& p) { return &p.density.pillars; }`).
template <class Owner, class ListOf>
ParamBinding bindListField(const FieldDef<Owner>& f, const QString& listKey, int index, ListOf list);

class ParamEditor : public QWidget {
    Q_OBJECT
public:
    ParamEditor(ProjectDocument* doc, ParamBinding binding, QWidget* parent = nullptr);
    const ParamBinding& binding() const { return binding_; }
    // Shows the project's value (without editing it).
    void refresh(const Project& project);
    // The table's default, as one undoable edit (the context menu's "Reset to Default").
    void resetToDefault() { commit(binding_.defaultValue); }

protected:
    void contextMenuEvent(QContextMenuEvent* e) override;

private:
    void commit(const ParamValue& value);
    double sliderToValue(int position) const;
    int valueToSlider(double value) const;

    ProjectDocument* doc_;
    ParamBinding binding_;
    QDoubleSpinBox* number_ = nullptr;
    QSlider* slider_ = nullptr;
    QCheckBox* check_ = nullptr;
    QComboBox* combo_ = nullptr;
    QDoubleSpinBox* vector_[3] = {nullptr, nullptr, nullptr};
    QLineEdit* text_ = nullptr;
    bool refreshing_ = false;
};

// ---- template definition

// What every binding copies from its table row: type, default, ranges, step, text, enum names.
template <class Owner> void describeFrom(ParamBinding& b, const FieldDef<Owner>& f)
{
    b.type = f.type;
    b.defaultValue = f.defaultValue;
    b.min = f.min;
    b.max = f.max;
    b.softMin = f.softMin;
    b.softMax = f.softMax;
    b.step = f.step;
    b.description = toQString(f.description);
    for (auto n : f.enumNames) b.enumNames << toQString(n);
}

template <class Owner, class ListOf>
ParamBinding bindListField(const FieldDef<Owner>& f, const QString& listKey, int index, ListOf list)
{
    ParamBinding b;
    b.key = QStringLiteral("%1[%2].%3").arg(listKey).arg(index).arg(toQString(f.key));
    b.label = readableName(f.key);
    describeFrom(b, f);
    auto get = f.get;
    auto set = f.set;
    b.get = [list, index, get](const Project& p) -> std::optional<ParamValue> {
        const auto* l = list(p);
        if (!l || index >= int(l->size())) return std::nullopt;
        return get((*l)[size_t(index)]);
    };
    b.set = [list, index, set](Project& p, const ParamValue& v) {
        auto* l = list(p);
        if (l && index < int(l->size())) set((*l)[size_t(index)], v);
    };
    return b;
}

} // namespace strata::ui

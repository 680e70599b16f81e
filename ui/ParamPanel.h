#pragma once
// A form of parameter editors (ParamEditor) that follows the document: each row refreshes from the project
// after every change, and rows of density parameters show only while their preset is active.

#include "ParamEditor.h"

#include <QWidget>

#include <vector>

class QFormLayout;

namespace strata::ui {

class ParamPanel : public QWidget {
    Q_OBJECT
public:
    ParamPanel(ProjectDocument* doc, QWidget* parent = nullptr);
    // A row for a project parameter (by key; the table is the source) or any binding.
    ParamEditor* add(std::string_view key, const QString& label = {});
    ParamEditor* add(ParamBinding binding, unsigned presets = kAllPresets);
    // Every project parameter whose key starts with `prefix`, in table order.
    void addAll(std::string_view prefix, std::initializer_list<std::string_view> except = {});
    void refresh(const Project& project);
    QFormLayout* form() const { return form_; }

private:
    struct Row {
        ParamEditor* editor;
        unsigned presets;
    };
    ProjectDocument* doc_;
    QFormLayout* form_;
    std::vector<Row> rows_;
};

} // namespace strata::ui

#pragma once
// The parameter reference as Markdown tables, generated from ParamTable: docs/project-format.md embeds
// it between markers (a test keeps the two equal) and `strata help params` prints it.

#include <QString>

namespace strata {

QString paramReferenceMarkdown();

inline constexpr const char* kParamReferenceBegin =
    "<!-- BEGIN GENERATED PARAMETER REFERENCE (strata help params) -->";
inline constexpr const char* kParamReferenceEnd = "<!-- END GENERATED PARAMETER REFERENCE -->";

} // namespace strata

// The parameter table is the one source of truth: it must be self-consistent, match the defaults the
// project applies, and match docs/project-format.md.

#include "ParamTable.h"
#include "ParamReference.h"

#include <QFile>
#include <QSet>

#include <gtest/gtest.h>

namespace strata {
namespace {

template <class Owner> void checkTable(std::span<const FieldDef<Owner>> table, const char* what)
{
    QSet<QString> keys;
    for (const auto& f : table) {
        const QString key = QString::fromUtf8(f.key.data(), qsizetype(f.key.size()));
        SCOPED_TRACE(std::string(what) + " " + key.toStdString());
        EXPECT_FALSE(keys.contains(key)) << "duplicate key";
        keys.insert(key);
        EXPECT_FALSE(f.description.empty());
        if (f.type == ParamType::Float || f.type == ParamType::Int) {
            const double d = std::get<double>(f.defaultValue);
            EXPECT_LE(f.min, d);
            EXPECT_LE(d, f.max);
            EXPECT_LE(f.min, f.softMin);
            EXPECT_LE(f.softMax, f.max);
            EXPECT_LT(f.softMin, f.softMax);
            EXPECT_GT(f.step, 0.0);
        }
        if (f.type == ParamType::Vec3) {
            const auto v = std::get<glm::dvec3>(f.defaultValue);
            for (int a = 0; a < 3; ++a) EXPECT_TRUE(f.min <= v[a] && v[a] <= f.max);
        }
        if (f.type == ParamType::Enum) {
            bool found = false;
            for (auto n : f.enumNames)
                found = found ||
                        QString::fromUtf8(n.data(), qsizetype(n.size())) == std::get<QString>(f.defaultValue);
            EXPECT_TRUE(found) << "default is one of the names";
        }
        // set then get returns the value (rounded to the member's float): the accessors address one member.
        Owner o{};
        f.set(o, f.defaultValue);
        const ParamValue back = f.get(o);
        if (const double* d = std::get_if<double>(&back))
            EXPECT_EQ(*d, double(float(std::get<double>(f.defaultValue))));
        else if (const auto* v = std::get_if<glm::dvec3>(&back)) {
            for (int a = 0; a < 3; ++a) EXPECT_NEAR((*v)[a], std::get<glm::dvec3>(f.defaultValue)[a], 1e-6);
        } else
            EXPECT_EQ(back, f.defaultValue);
    }
}

TEST(ParamTable, TablesAreConsistent)
{
    checkTable(projectParams(), "project");
    checkTable(pillarFields(), "pillar");
    checkTable(octaveFields(), "octave");
    checkTable(textureSetFields(), "texture set");
}

TEST(ParamTable, AccessorsAddressDistinctMembers)
{
    // Setting one parameter to a non-default value changes exactly that parameter.
    for (const auto& f : projectParams()) {
        if (f.type != ParamType::Float) continue;
        Project p = Project::defaults();
        const double changed = std::get<double>(f.defaultValue) == f.max ? f.min : f.max;
        f.set(p, ParamValue{changed});
        for (const auto& g : projectParams())
            if (&g != &f) {
                EXPECT_EQ(g.get(p), g.get(Project::defaults())) << f.key << " also changed " << g.key;
            }
    }
}

TEST(ParamTable, FindsParametersByKey)
{
    ASSERT_NE(findProjectParam("density.shelf"), nullptr);
    EXPECT_EQ(findProjectParam("density.shelf")->type, ParamType::Float);
    EXPECT_EQ(findProjectParam("density.nope"), nullptr);
}

TEST(ParamTable, ProjectFormatDocEmbedsTheGeneratedReference)
{
    QFile doc(QStringLiteral(STRATA_SOURCE_DIR "/docs/project-format.md"));
    ASSERT_TRUE(doc.open(QIODevice::ReadOnly)) << "docs/project-format.md is missing";
    const QString text = QString::fromUtf8(doc.readAll());
    const qsizetype begin = text.indexOf(QLatin1String(kParamReferenceBegin));
    const qsizetype end = text.indexOf(QLatin1String(kParamReferenceEnd));
    ASSERT_GE(begin, 0);
    ASSERT_GT(end, begin);
    const qsizetype from = begin + qsizetype(strlen(kParamReferenceBegin));
    const QString embedded = text.mid(from, end - from).trimmed();
    EXPECT_EQ(embedded.toStdString(), paramReferenceMarkdown().trimmed().toStdString())
        << "regenerate with: build/release/app/strata help params (between the markers)";
}

} // namespace
} // namespace strata

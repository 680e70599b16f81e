// The sculpt layer's data kept out of Qt's JSON (core/JsonStringFind.h): a project read with its data cut
// from the file's bytes is the project read whole, a project written with its data spliced in is the
// document written whole, byte for byte, and whatever is wrong with a file is said as the whole parse says
// it (the reader then parses whole).

#include "DensityKernel.h"
#include "ProjectFile.h"
#include "SculptBrush.h"
#include "SculptLayerJson.h"

#include <gtest/gtest.h>

#include <QJsonDocument>

using namespace strata;

namespace {

// The default project with a few carve dabs on its first pillar: a layer of some dozens of blocks.
Project sculpted()
{
    Project p = Project::defaults();
    const Pillar& pillar = p.density.pillars.at(0);
    SculptLayer layer(SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid)));
    const DensityKernel density(p.density);
    const DensityAt procedural = [&](glm::vec3 at) { return density(at); };
    for (int n = 0; n < 4; ++n)
        applyDab(layer, {SculptTool::Carve, 0.35f, 1.0f, 0.3f}, {glm::vec3(pillar.x, 0.2f * float(n), pillar.z)},
                 procedural);
    p.sculpt = SculptEdits::of(std::move(layer));
    return p;
}

// The document Qt parses whole, read as readProject reads it (no cut).
ProjectLoad readWhole(const QByteArray& bytes)
{
    return readProject(QJsonDocument::fromJson(bytes).object(), QString());
}

QStringList said(const std::vector<Diagnostic>& diagnostics)
{
    QStringList lines;
    for (const Diagnostic& d : diagnostics) lines << d.toString();
    return lines;
}

} // namespace

TEST(ProjectCut, TheSplicedFileIsTheDocumentWrittenWhole)
{
    const Project p = sculpted();
    ASSERT_FALSE(p.sculpt.empty());
    const QByteArray spliced = projectToBytes(p, QString());
    EXPECT_EQ(spliced, QJsonDocument(projectToJson(p, QString())).toJson(QJsonDocument::Indented));
    // Inside another document, as the recovery file holds it.
    const QJsonObject outer{{"strataRecovery", 1}, {"project", "/somewhere/rock.strata.json"}};
    QJsonObject whole = outer;
    whole.insert(QStringLiteral("document"), projectToJson(p, QString()));
    EXPECT_EQ(projectToBytesWithin(outer, QLatin1StringView("document"), p, QString()), QJsonDocument(whole).toJson());
    // And without a layer, nothing to splice.
    EXPECT_EQ(projectToBytes(Project::defaults(), QString()),
              QJsonDocument(projectToJson(Project::defaults(), QString())).toJson(QJsonDocument::Indented));
}

TEST(ProjectCut, AProjectReadWithItsDataCutIsTheProjectReadWhole)
{
    const Project p = sculpted();
    const QByteArray bytes = projectToBytes(p, QString());
    const ProjectLoad cut = parseProject(bytes, QString());
    const ProjectLoad whole = readWhole(bytes);
    ASSERT_TRUE(cut.ok() && whole.ok());
    EXPECT_EQ(said(cut.warnings), said(whole.warnings));
    EXPECT_TRUE(cut.project->sculpt == whole.project->sculpt);
    EXPECT_EQ(cut.project->sculpt.hash, p.sculpt.hash);
    // The cut read did read it: the layer's encoded form is the file's own bytes, not a copy Qt made.
    const EncodedSculptLayer encoded = encodedSculptLayer(cut.project->sculpt.layer);
    EXPECT_GE(encoded.data().data(), bytes.constData());
    EXPECT_LE(encoded.data().data() + encoded.size, bytes.constData() + bytes.size());
    // Written back as the file held it, from the bytes the layer was read from.
    EXPECT_EQ(projectToBytes(*cut.project, QString()), bytes);
}

TEST(ProjectCut, ALayerReadFromAFileIsCopiedWhereAStrokeWritesIt)
{
    const Project p = sculpted();
    const ProjectLoad load = parseProject(projectToBytes(p, QString()), QString());
    ASSERT_TRUE(load.ok());
    const SculptLayer& read = *load.project->sculpt.layer;
    // Its blocks share one buffer (SculptLayerJson.cpp): a stroke on a copy must not write into it.
    SculptLayer stroked = read;
    const auto& [key, block] = *read.blocks().begin();
    const glm::ivec3 sample = glm::ivec3(key[0], key[1], key[2]) * SculptLayer::kBlockSide;
    const float before = (*block)[0];
    stroked.set(sample, before + 0.25f);
    EXPECT_EQ((*block)[0], before) << "the layer read is unchanged";
    EXPECT_FALSE(stroked == read);
    EXPECT_TRUE(read == *p.sculpt.layer);
}

TEST(ProjectCut, WhatIsWrongWithTheDataIsSaidAsTheWholeParseSaysIt)
{
    const QByteArray good = projectToBytes(sculpted(), QString());
    const auto span = [&] {
        const qsizetype at = good.indexOf("\"data\": \"") + 9;
        return std::pair(at, good.indexOf('"', at) - at);
    }();
    ASSERT_GT(span.second, 100);

    // A quote inside the string: not JSON, said where the whole parse says it (line and column).
    QByteArray broken = good;
    broken[span.first + span.second / 2] = '"';
    const ProjectLoad notJson = parseProject(broken, QString());
    ASSERT_FALSE(notJson.ok());
    ASSERT_EQ(notJson.errors.size(), 1u);
    const qsizetype line = broken.left(span.first).count('\n') + 1;
    EXPECT_TRUE(notJson.errors[0].message.startsWith(QStringLiteral("not valid JSON at line %1, column").arg(line)))
        << notJson.errors[0].toString().toStdString();

    // A raw line break, which Qt's parser lets into a string: what base64 refuses, said alike both ways.
    QByteArray lineBreak = good;
    lineBreak[span.first + span.second / 2] = '\n';
    EXPECT_EQ(said(parseProject(lineBreak, QString()).warnings), said(readWhole(lineBreak).warnings));

    // A character that is not base64: the procedural terrain opens, the warning names sculpt.data, and the
    // damaged text is kept exactly as it was for the save.
    QByteArray damaged = good;
    damaged[span.first + span.second / 2] = '*';
    const ProjectLoad opened = parseProject(damaged, QString());
    ASSERT_TRUE(opened.ok());
    EXPECT_TRUE(opened.project->sculpt.empty());
    EXPECT_EQ(said(opened.warnings), said(readWhole(damaged).warnings));
    ASSERT_FALSE(opened.warnings.empty());
    EXPECT_EQ(opened.warnings[0].path, QStringLiteral("sculpt.data"));
    EXPECT_TRUE(projectToBytes(*opened.project, QString()).contains(damaged.mid(span.first, span.second)));

    // Two different layers: not cut (which one Qt keeps is Qt's), read as the whole parse reads it.
    Project other = Project::defaults();
    SculptLayer one(SculptLattice::ofGrid(GridGeometry::fromSettings(other.grid)));
    one.set(glm::ivec3(40, 40, 40), 0.5f);
    other.sculpt = SculptEdits::of(std::move(one));
    const auto sculptMember = [](const QByteArray& b) {
        const qsizetype at = b.indexOf("\"sculpt\"");
        return b.mid(at, b.indexOf("\n    }", at) + 6 - at);
    };
    const QByteArray otherLayer = sculptMember(projectToBytes(other, QString()));
    ASSERT_NE(otherLayer, sculptMember(good));
    QByteArray twice = good;
    twice.insert(twice.indexOf("\"sculpt\""), otherLayer + ",\n    ");
    const ProjectLoad both = parseProject(twice, QString());
    const ProjectLoad whole = readWhole(twice);
    ASSERT_EQ(both.ok(), whole.ok());
    EXPECT_EQ(said(both.warnings), said(whole.warnings));
    if (both.ok()) {
        EXPECT_TRUE(both.project->sculpt == whole.project->sculpt);
    }
}

TEST(ProjectCut, AFileWithABlockOfZerosReadsAsTheLayerWithoutIt)
{
    // Not what Strata writes (strokes prune such blocks), but a file may hold one: the reader's hash, taken
    // as it decodes, must be the pruned layer's, as SculptEdits::of would take it.
    Project p = sculpted();
    SculptLayer layer = *p.sculpt.layer;
    const glm::ivec3 far(1000, 1000, 1000);
    layer.set(far, 0.5f);
    layer.set(far, 0.0f); // a block of zeros, kept until pruned
    ASSERT_EQ(layer.blocks().size(), p.sculpt.layer->blocks().size() + 1);
    QJsonObject root = projectToJson(Project::defaults(), QString());
    root.insert(QStringLiteral("sculpt"), sculptLayerToJson(layer));
    const ProjectLoad load = parseProject(QJsonDocument(root).toJson(), QString());
    ASSERT_TRUE(load.ok());
    EXPECT_EQ(load.project->sculpt.layer->blocks().size(), p.sculpt.layer->blocks().size());
    EXPECT_TRUE(load.project->sculpt == p.sculpt);
    EXPECT_EQ(load.project->sculpt.hash, p.sculpt.hash);
    EXPECT_EQ(load.project->sculpt.hash, load.project->sculpt.layer->contentHash());
}

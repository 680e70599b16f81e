#include "GoldenImage.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <filesystem>
#include <sstream>

namespace strata::test {
namespace {

OIIO::ImageBuf toBuffer(const render::RenderedImage& image)
{
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT16,
                   image.display.data());
    return buf;
}

} // namespace

std::string compareWithGolden(const render::RenderedImage& image, const std::string& name,
                              const GoldenTolerance& tolerance)
{
    const std::filesystem::path golden =
        std::filesystem::path(STRATA_SOURCE_DIR) / "tests/goldens" / (name + ".png");
    const OIIO::ImageBuf actual = toBuffer(image);
    if (!std::filesystem::exists(golden)) {
        std::filesystem::create_directories(golden.parent_path());
        actual.write(golden.string());
        return "no golden " + golden.string() + ": wrote the output there; look at it and commit it if right";
    }
    OIIO::ImageBuf expected(golden.string());
    if (!expected.read()) return "cannot read " + golden.string() + ": " + expected.geterror();
    const std::filesystem::path saved = golden.parent_path() / (name + ".actual.png");
    if (expected.spec().width != image.width || expected.spec().height != image.height) {
        actual.write(saved.string());
        std::ostringstream s;
        s << "size differs: golden " << expected.spec().width << "x" << expected.spec().height << ", output "
          << image.width << "x" << image.height << " (saved as " << saved.string() << ")";
        return s.str();
    }
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(
        actual, expected, float(tolerance.failThreshold), float(tolerance.failThreshold));
    const double samples = double(image.width) * double(image.height) * 4.0;
    // OIIO sets `error` when samples fail as well; only an error with nothing failing is a real one.
    if (r.error && r.nfail == 0) return "comparison failed: " + OIIO::geterror();
    if (double(r.nfail) <= tolerance.failFraction * samples) {
        std::filesystem::remove(saved);
        return {};
    }
    const bool written = actual.write(saved.string());
    std::ostringstream s;
    if (!written) s << "(could not save the output: " << actual.geterror() << ") ";
    s << name << ": " << r.nfail << " of " << samples << " samples differ by more than "
      << tolerance.failThreshold << " (max " << r.maxerror << " at " << r.maxx << "," << r.maxy << "; mean "
      << r.meanerror << "); output saved as " << saved.string() << " beside the golden";
    return s.str();
}

} // namespace strata::test

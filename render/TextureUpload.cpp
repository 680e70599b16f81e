#include "TextureUpload.h"

#include "GlDriver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace strata::render {
namespace {

bool anisotropyWorthIt()
{
    if (isSoftwareRenderer(glRendererName())) return false;
    return epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") ||
           epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic");
}

} // namespace

GpuTexture uploadTexture(const TextureImage& image)
{
    GpuTexture t;
    t.width = image.width;
    t.height = image.height;
    t.levels = 1 + int(std::floor(std::log2(double(std::max(image.width, image.height)))));
    const bool single = image.channels == 1;
    // Bottom row first: the image's top row ends up at v = 1.
    const size_t row = size_t(image.width) * size_t(image.channels);
    std::vector<float> flipped(image.pixels.size());
    for (int y = 0; y < image.height; ++y)
        std::memcpy(&flipped[size_t(y) * row], &image.pixels[size_t(image.height - 1 - y) * row],
                    row * sizeof(float));
    const GLenum formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    glGenTextures(1, &t.id);
    glBindTexture(GL_TEXTURE_2D, t.id);
    glTexStorage2D(GL_TEXTURE_2D, t.levels, single ? GL_R32F : GL_RGBA16F, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, formats[image.channels - 1], GL_FLOAT,
                    flipped.data());
    if (image.channels == 3) {
        // RGB data into an RGBA texture: alpha reads 1.
        const GLint swizzle[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ONE};
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (anisotropyWorthIt()) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 8.0f);
    return t;
}

void releaseTexture(GpuTexture& texture)
{
    if (texture.id) glDeleteTextures(1, &texture.id);
    texture = {};
}

GpuTexture uploadSolidTexture(int channels, std::initializer_list<float> value)
{
    TextureImage image;
    image.width = image.height = 1;
    image.channels = channels;
    image.pixels = value;
    return uploadTexture(image);
}

} // namespace strata::render

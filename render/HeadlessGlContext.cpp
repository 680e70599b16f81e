#include "HeadlessGlContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace strata::render {

HeadlessGlContext::HeadlessGlContext() = default;

HeadlessGlContext::~HeadlessGlContext()
{
    if (!display_) return;
    auto display = static_cast<EGLDisplay>(display_);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display, static_cast<EGLContext>(context_));
    eglTerminate(display);
}

bool HeadlessGlContext::create()
{
    // Through epoxy, the EXT entry point: epoxy refuses eglGetPlatformDisplay before it knows EGL is 1.5.
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        error_ = "no surfaceless EGL display (Mesa's EGL_MESA_platform_surfaceless is needed for headless "
                 "rendering; install libegl-mesa0)";
        return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        error_ = "eglInitialize failed on the surfaceless display";
        return false;
    }
    display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error_ = "this EGL cannot bind the desktop OpenGL API";
        return false;
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) {
        error_ = "cannot create an OpenGL 4.5 core context on the surfaceless EGL display";
        return false;
    }
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        error_ = "eglMakeCurrent failed for the headless context";
        return false;
    }
    return true;
}

std::string HeadlessGlContext::description() const
{
    if (!context_) return "no context";
    const int v = epoxy_gl_version();
    return "OpenGL " + std::to_string(v / 10) + "." + std::to_string(v % 10) + " (" +
           reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ")";
}

} // namespace strata::render

/* EGL backend: a surfaceless Mesa display (no window system, no pbuffer);
 * frames are drawn into an FBO. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdlib.h>
#include <string.h>

#include "render/gl_context.h"

struct gl_context {
    EGLDisplay display;
    EGLContext context;
};

static int has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
    return 0;
}

static vbi_status open_display(EGLDisplay *dpy, char *err, size_t errsz)
{
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: EGL_MESA_platform_surfaceless not available");
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: no eglGetPlatformDisplayEXT");
    *dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major, minor;
    if (*dpy == EGL_NO_DISPLAY || !eglInitialize(*dpy, &major, &minor))
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: cannot initialise the surfaceless display (0x%x)",
                        (unsigned)eglGetError());
    const char *ext = eglQueryString(*dpy, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
        eglTerminate(*dpy);
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: EGL_KHR_surfaceless_context not available");
    }
    return VBI_OK;
}

static vbi_status egl_create(gl_context **out, int width, int height, char *err, size_t errsz)
{
    (void)width;
    (void)height;
    EGLDisplay dpy = EGL_NO_DISPLAY;
    vbi_status st = open_display(&dpy, err, errsz);
    if (st) return st;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(dpy);
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: eglBindAPI(EGL_OPENGL_API) failed");
    }
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = EGL_NO_CONFIG_KHR;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) config = EGL_NO_CONFIG_KHR;
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT) {
        EGLint e = eglGetError();
        eglTerminate(dpy);
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: no OpenGL 3.3 core context (0x%x)", (unsigned)e);
    }
    gl_context *c = calloc(1, sizeof *c);
    if (!c) {
        eglDestroyContext(dpy, ctx);
        eglTerminate(dpy);
        return vbi_fail(err, errsz, VBI_ERR_MEMORY, "egl: out of memory");
    }
    c->display = dpy;
    c->context = ctx;
    *out = c;
    return VBI_OK;
}

static vbi_status egl_make_current(gl_context *c, char *err, size_t errsz)
{
    if (!eglMakeCurrent(c->display, EGL_NO_SURFACE, EGL_NO_SURFACE, c->context))
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "egl: eglMakeCurrent failed (0x%x)",
                        (unsigned)eglGetError());
    return VBI_OK;
}

static gl_proc egl_get_proc(gl_context *c, const char *name)
{
    (void)c;
    /* Mesa implements EGL_KHR_get_all_proc_addresses: core functions too */
    return (gl_proc)eglGetProcAddress(name);
}

static void egl_read_pixels(gl_context *c, const vbi_gl *gl, int width, int height,
                            unsigned char *rgba)
{
    (void)c;
    gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

static void egl_destroy(gl_context *c)
{
    if (!c) return;
    eglMakeCurrent(c->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(c->display, c->context);
    eglTerminate(c->display);
    eglReleaseThread();
    free(c);
}

const gl_backend gl_backend_egl = {"egl", egl_create, egl_make_current, egl_get_proc,
                                   egl_read_pixels, egl_destroy};

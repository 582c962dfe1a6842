/* OSMesa backend: Mesa's software rasteriser drawing into client memory. */
#include <stdlib.h>

#include "render/gl_context.h"

/* osmesa.h includes the compatibility GL/gl.h, whose version guards would
 * hide half of glcorearb.h's typedefs; vbi needs only glcorearb's types. */
#define __gl_h_
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

struct gl_context {
    OSMesaContext osmesa;
    int width, height;
    unsigned char *buffer; /* OSMesa's colour buffer; vbi draws into an FBO, but
                              OSMesaMakeCurrent wants one */
};

static vbi_status osmesa_create(gl_context **out, int width, int height, char *err, size_t errsz)
{
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    gl_context *c = calloc(1, sizeof *c);
    if (!c) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "osmesa: out of memory");
    c->width = width;
    c->height = height;
    c->osmesa = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c->osmesa) {
        free(c);
        return vbi_fail(err, errsz, VBI_ERR_RENDER,
                        "osmesa: OSMesaCreateContextAttribs failed for OpenGL 3.3 core");
    }
    /* a small colour buffer is enough: every frame is drawn into an FBO */
    c->buffer = calloc(16 * 16, 4);
    if (!c->buffer) {
        OSMesaDestroyContext(c->osmesa);
        free(c);
        return vbi_fail(err, errsz, VBI_ERR_MEMORY, "osmesa: out of memory");
    }
    *out = c;
    return VBI_OK;
}

static vbi_status osmesa_make_current(gl_context *c, char *err, size_t errsz)
{
    if (!OSMesaMakeCurrent(c->osmesa, c->buffer, GL_UNSIGNED_BYTE, 16, 16))
        return vbi_fail(err, errsz, VBI_ERR_RENDER, "osmesa: OSMesaMakeCurrent failed");
    return VBI_OK;
}

static gl_proc osmesa_get_proc(gl_context *c, const char *name)
{
    (void)c;
    return (gl_proc)OSMesaGetProcAddress(name);
}

static void osmesa_read_pixels(gl_context *c, const vbi_gl *gl, int width, int height,
                               unsigned char *rgba)
{
    (void)c;
    gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

static void osmesa_destroy(gl_context *c)
{
    if (!c) return;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c->osmesa);
    free(c->buffer);
    free(c);
}

const gl_backend gl_backend_osmesa = {"osmesa", osmesa_create, osmesa_make_current,
                                      osmesa_get_proc, osmesa_read_pixels, osmesa_destroy};

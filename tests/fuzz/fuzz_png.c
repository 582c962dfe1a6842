/* PNG reading (imgdiff, regress). */
#include "fuzz_util.h"
#include "vbi/image.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_file("image.png", data, size);
    if (!path) return 0;
    vbi_image img;
    char err[VBI_ERRMSG_SIZE];
    if (vbi_png_read(path, &img, err, sizeof err) == VBI_OK) vbi_image_free(&img);
    return 0;
}

// Texture images through OpenImageIO (any format it reads): 8-bit RGB rows,
// top row first.  Grey images are replicated into R, G, B; an alpha channel
// is dropped (textures are opaque: docs/textures.md), read unassociated so
// the colours are the file's own.
extern "C" {
#include "scene.h"
}

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace OIIO;

extern "C" int fxr_host_image_read_oiio(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen)
{
    *rgb = nullptr;
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = ImageInput::open(path, &config);
    if (!in) {
        std::string e = OIIO::geterror();
        std::snprintf(err, errlen, "%s: %s", path, e.empty() ? "cannot read the image" : e.c_str());
        return 2;
    }
    const ImageSpec &s = in->spec();
    if (s.width < 1 || s.height < 1 || s.width > 65536 || s.height > 65536 || s.depth > 1 || s.nchannels < 1) {
        std::snprintf(err, errlen, "%s: unsupported image of %dx%dx%d with %d channels", path, s.width, s.height, s.depth,
                      s.nchannels);
        return 2;
    }
    int nch = s.nchannels >= 3 ? 3 : 1;
    std::vector<uint8_t> px((size_t)s.width * (size_t)s.height * (size_t)nch);
    if (!in->read_image(0, 0, 0, nch, TypeDesc::UINT8, px.data())) {
        std::snprintf(err, errlen, "%s: %s", path, in->geterror().c_str());
        return 2;
    }
    in->close();
    size_t n = (size_t)s.width * (size_t)s.height;
    uint8_t *out = (uint8_t *)std::malloc(n * 3u);
    if (!out) {
        std::snprintf(err, errlen, "%s: out of memory", path);
        return 2;
    }
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            out[3 * i + c] = px[i * (size_t)nch + (nch == 3 ? (size_t)c : 0u)];
    *w = s.width;
    *h = s.height;
    *rgb = out;
    return 0;
}

// OpenImageIO side of the host port: image files out, and the comparison
// of the core's frame with the reference through ImageBufAlgo.
#include "image.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <OpenImageIO/filesystem.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

using namespace OIIO;

namespace {

// Extension of `path` without the dot ("png" when there is none: PNG is the
// default format).
std::string format_of(const char *path, const char *format_ext)
{
    std::string p = format_ext ? format_ext : path;
    size_t slash = p.find_last_of('/');
    size_t dot = p.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "png";
    return p.substr(dot + 1);
}

// Writes n bytes to path (created or truncated): every write(), the fsync()
// and the close() are checked, so a full disk, a quota or a file size
// limit is an error here rather than a short file.
int write_bytes(const char *path, const char *shown, const unsigned char *p, size_t n, char *err, size_t errlen)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        std::snprintf(err, errlen, "%s: %s", shown, std::strerror(errno));
        return 1;
    }
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            std::snprintf(err, errlen, "%s: %s", shown, w < 0 ? std::strerror(errno) : "write returned 0");
            close(fd);
            return 1;
        }
        p += w;
        n -= (size_t)w;
    }
    // Delayed allocation and network file systems report some failures
    // only here.  EINVAL/EROFS: a file that cannot be synced (not an error
    // of the data).
    if (fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
        std::snprintf(err, errlen, "%s: %s", shown, std::strerror(errno));
        close(fd);
        return 1;
    }
    if (close(fd) != 0) {
        std::snprintf(err, errlen, "%s: %s", shown, std::strerror(errno));
        return 1;
    }
    return 0;
}

// Encodes the image with OIIO into `mem` (ioproxy: true) or straight into
// path (the few writers without I/O proxies).
int encode(std::unique_ptr<ImageOutput> &out, const char *path, const char *shown, bool ioproxy,
           std::vector<unsigned char> &mem, const void *pixels, int w, int h, int nch, TypeDesc type,
           char *err, size_t errlen)
{
    ImageSpec spec(w, h, nch, type);
    Filesystem::IOVecOutput vec(mem);
    if (ioproxy && !out->set_ioproxy(&vec)) {
        std::snprintf(err, errlen, "%s: %s", shown, out->geterror().c_str());
        return 1;
    }
    if (!out->open(path, spec)) {
        std::snprintf(err, errlen, "%s: %s", shown, out->geterror().c_str());
        return 1;
    }
    // A writer without 16-bit integers may fall back to half float (OpenEXR
    // does), which keeps only 11 bits: use 32-bit float instead (exact for
    // every 16-bit value, normalized to [0,1]).
    if (type == TypeDesc::UINT16 && out->spec().format == TypeDesc::HALF) {
        out->close();
        mem.clear();
        vec.seek(0);
        spec.set_format(TypeDesc::FLOAT);
        if ((ioproxy && !out->set_ioproxy(&vec)) || !out->open(path, spec)) {
            std::snprintf(err, errlen, "%s: %s", shown, out->geterror().c_str());
            return 1;
        }
    }
    if (!out->write_image(type, pixels)) {
        std::snprintf(err, errlen, "%s: %s", shown, out->geterror().c_str());
        out->close();
        return 1;
    }
    if (!out->close()) {
        std::snprintf(err, errlen, "%s: %s", shown, out->geterror().c_str());
        return 1;
    }
    return 0;
}

// Some OIIO writers (libpng's behind the PNG one) ignore failed writes and
// report success over a truncated or empty file.  So the image is encoded
// into memory through an I/O proxy and the bytes are written here, each
// write checked.  The few writers without proxy support write the file
// themselves; it is then read back whole, which fails on a short file.
int write_image(const char *path, const char *format_ext, const void *pixels, int w, int h, int nch,
                TypeDesc type, char *err, size_t errlen)
{
    // Messages name the final file, not the temporary one being written.
    const char *shown = format_ext ? format_ext : path;
    std::string fmt = format_of(path, format_ext);
    auto out = ImageOutput::create(fmt);
    if (!out) {
        std::snprintf(err, errlen, "%s: no OpenImageIO writer for '.%s'", shown, fmt.c_str());
        return 1;
    }
    bool ioproxy = out->supports("ioproxy");
    std::vector<unsigned char> mem;
    if (encode(out, path, shown, ioproxy, mem, pixels, w, h, nch, type, err, errlen))
        return 1;
    if (ioproxy)
        return write_bytes(path, shown, mem.data(), mem.size(), err, errlen);
    auto in = ImageInput::open(path);
    std::vector<float> back((size_t)w * (size_t)h * (size_t)nch);
    if (!in || in->spec().width != w || in->spec().height != h || in->spec().nchannels != nch ||
        !in->read_image(0, 0, 0, nch, TypeDesc::FLOAT, back.data())) {
        std::string why = in ? in->geterror() : OIIO::geterror();
        std::snprintf(err, errlen, "%s: the written file does not read back%s%s", shown, why.empty() ? "" : ": ",
                      why.c_str());
        return 1;
    }
    return 0;
}

}  // namespace

extern "C" int fxr_img_write_rgb(const char *path, const char *format_ext, const uint8_t *rgb, int w, int h, char *err, size_t errlen)
{
    return write_image(path, format_ext, rgb, w, h, 3, TypeDesc::UINT8, err, errlen);
}

extern "C" int fxr_img_write_gray16(const char *path, const char *format_ext, const uint16_t *z, int w, int h, char *err, size_t errlen)
{
    return write_image(path, format_ext, z, w, h, 1, TypeDesc::UINT16, err, errlen);
}

extern "C" int fxr_img_compare(const uint8_t *a_rgb, const uint16_t *a_z, const uint8_t *b_rgb, const uint16_t *b_z,
                               int w, int h, int depth_cov, const uint8_t clear[3], int tol,
                               fxr_cmp *o, uint8_t *diff_rgb, char *err, size_t errlen)
{
    std::memset(o, 0, sizeof *o);
    const size_t npx = (size_t)w * (size_t)h;
    ImageSpec cs(w, h, 3, TypeDesc::UINT8);
    // Wrap the caller's pixels (read only) - no copies.
    ImageBuf A(cs, const_cast<uint8_t *>(a_rgb));
    ImageBuf B(cs, const_cast<uint8_t *>(b_rgb));

    // Colour: ImageBufAlgo::compare in [0,1] units; a channel counts as over
    // the tolerance when it differs by more than `tol` levels.
    float failthresh = (float)((tol + 0.5) / 255.0);
    ImageBufAlgo::CompareResults cr = ImageBufAlgo::compare(A, B, failthresh, failthresh);
    // cr.error is also set when some pixel fails the threshold (OIIO 2.4),
    // so only an error on the buffers means the comparison itself failed.
    if (A.has_error() || B.has_error()) {
        std::snprintf(err, errlen, "compare failed: %s%s", A.geterror().c_str(), B.geterror().c_str());
        return 1;
    }
    o->rmse = cr.rms_error * 255.0;
    o->psnr_db = o->rmse > 0 ? 20.0 * std::log10(255.0 / o->rmse) : 100.0;
    if (o->psnr_db > 100.0)
        o->psnr_db = 100.0;
    o->max_abs = std::round(cr.maxerror * 255.0);
    o->max_x = cr.maxx;
    o->max_y = cr.maxy;
    o->max_c = cr.maxc;
    o->over_tol_px = (long)cr.nfail;
    o->over_tol_pct = npx ? 100.0 * (double)cr.nfail / (double)npx : 0.0;

    // Coverage masks and per-pixel depth |delta| (both covered) as a float
    // image, summarised by computePixelStats.
    ImageBuf D(ImageSpec(w, h, 1, TypeDesc::FLOAT));
    std::vector<uint8_t> cov(npx);   // bit 0: a covers, bit 1: b covers
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            bool ca, cb;
            if (depth_cov) {
                ca = a_z[i] != 65535;
                cb = b_z[i] != 65535;
            } else {
                ca = a_rgb[3 * i] != clear[0] || a_rgb[3 * i + 1] != clear[1] || a_rgb[3 * i + 2] != clear[2];
                cb = b_rgb[3 * i] != clear[0] || b_rgb[3 * i + 1] != clear[1] || b_rgb[3 * i + 2] != clear[2];
            }
            cov[i] = (uint8_t)((ca ? 1 : 0) | (cb ? 2 : 0));
            o->covered_a += ca;
            o->covered_b += cb;
            float dz = 0.0f;
            if (ca && cb) {
                o->covered_both++;
                if (depth_cov)
                    dz = (float)std::abs((int)a_z[i] - (int)b_z[i]);
            } else if (ca) {
                o->a_only++;
            } else if (cb) {
                o->b_only++;
            }
            D.setpixel(x, y, &dz, 1);
        }
    o->coverage_mismatch_px = o->a_only + o->b_only;
    long either = o->covered_both + o->a_only + o->b_only;
    o->coverage_mismatch_pct = either ? 100.0 * (double)o->coverage_mismatch_px / (double)either : 0.0;
    if (depth_cov && o->covered_both) {
        auto st = ImageBufAlgo::computePixelStats(D);
        if (st.max.empty()) {
            std::snprintf(err, errlen, "computePixelStats failed: %s", D.geterror().c_str());
            return 1;
        }
        o->depth_max_lsb = st.max[0];
        o->depth_mean_lsb = st.sum[0] / (double)o->covered_both;
        // The max is set by a handful of pixels on occlusion boundaries
        // (each renderer shows a different surface there); the percentile
        // and the share over 2 LSB describe the bulk.
        std::vector<int> hist(65536, 0);
        long over2 = 0;
        for (size_t i = 0; i < npx; i++)
            if (cov[i] == 3) {
                int d = std::abs((int)a_z[i] - (int)b_z[i]);
                hist[d]++;
                over2 += d > 2;
            }
        long rank = (long)std::ceil(0.99 * (double)o->covered_both), acc = 0;
        for (int d = 0; d < 65536; d++) {
            acc += hist[d];
            if (acc >= rank) {
                o->depth_p99_lsb = d;
                break;
            }
        }
        o->depth_over2_pct = 100.0 * (double)over2 / (double)o->covered_both;
        // locate the max (first in raster order) for the report
        for (int y = 0, done = 0; y < h && !done; y++)
            for (int x = 0; x < w; x++) {
                float v;
                D.getpixel(x, y, &v, 1);
                if (v == st.max[0]) {
                    o->depth_max_x = x;
                    o->depth_max_y = y;
                    done = 1;
                    break;
                }
            }
    }

    if (diff_rgb) {
        // |a - b| per channel, max over channels, x8 so 32 levels saturate.
        ImageBuf AD = ImageBufAlgo::absdiff(A, B);
        ImageBuf M = ImageBufAlgo::maxchan(AD);
        ImageBuf S = ImageBufAlgo::mul(M, 255.0f / 32.0f);
        ImageBuf C = ImageBufAlgo::clamp(S, 0.0f, 1.0f);
        ImageBuf H = ImageBufAlgo::color_map(C, 0, "inferno");
        if (H.has_error() || !H.initialized()) {
            std::snprintf(err, errlen, "heat map failed: %s", H.geterror().c_str());
            return 1;
        }
        H.get_pixels(ROI(0, w, 0, h, 0, 1, 0, 3), TypeDesc::UINT8, diff_rgb);
        for (size_t i = 0; i < npx; i++) {
            if (cov[i] == 1) {          // only the core covers: cyan
                diff_rgb[3 * i] = 0; diff_rgb[3 * i + 1] = 255; diff_rgb[3 * i + 2] = 255;
            } else if (cov[i] == 2) {   // only the reference covers: magenta
                diff_rgb[3 * i] = 255; diff_rgb[3 * i + 1] = 0; diff_rgb[3 * i + 2] = 255;
            }
        }
    }
    return 0;
}

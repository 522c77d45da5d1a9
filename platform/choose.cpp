// Sink choice: the forced one, or fb, then term, then png dumps.
#include "choose.h"

#include <unistd.h>

#include "drm.h"
#include "fbdev.h"
#include "headless.h"
#include "null.h"
#include "vt.h"

namespace platform {
namespace {

bool open_one(output_kind kind, const options& o, opened_output& out, std::string& error)
{
    out.kind = kind;
    switch (kind) {
    case output_kind::term: {
        term_options t;
        t.colors = o.colors_given ? o.colors : detect_colors();
        t.kitty_keys = o.kitty_keys;
        std::unique_ptr<term_sink> sink = open_term(t, error);
        out.keyboard = sink.get();
        out.sink = std::move(sink);
        break;
    }
    case output_kind::null:
        out.sink = open_null(o.width, o.height);
        break;
    case output_kind::png:
    case output_kind::raw: {
        dump_options d;
        d.dir = o.dump_dir;
        d.every = o.dump_every;
        d.width = o.width;
        d.height = o.height;
        d.rotate = o.rotate;
        d.png = kind == output_kind::png;
        d.raw_format = o.raw_format;
        d.dither = o.dither;
        out.sink = open_dump(d, error);
        break;
    }
    case output_kind::fb: {
        fb_options f;
        f.device = o.fb_device;
        f.rotate = o.rotate;
        f.dither = o.dither;
        f.vsync = o.vsync;
        f.console = o.console;
        if (o.dump_given) {
            f.readback_dir = o.dump_dir;
            f.readback_every = o.dump_every;
        }
        out.sink = open_fbdev(f, error);
        break;
    }
    case output_kind::drm: {
        drm_options d;
        d.device = o.drm_device;
        d.rotate = o.rotate;
        d.console = o.console;
        if (o.dump_given) {
            d.readback_dir = o.dump_dir;
            d.readback_every = o.dump_every;
        }
        out.sink = open_drm(d, error);
        break;
    }
    case output_kind::automatic:
        error = "no output chosen";
        break;
    }
    return out.sink != nullptr;
}

}  // namespace

bool is_headless(output_kind kind)
{
    return kind == output_kind::png || kind == output_kind::raw || kind == output_kind::null;
}

bool open_output(const options& o, opened_output& out, std::string& error)
{
    if (o.output != output_kind::automatic)
        return open_one(o.output, o, out, error);
    std::string ignored;
    if (is_vt(STDIN_FILENO) && open_one(output_kind::fb, o, out, ignored))
        return true;
    if (isatty(STDOUT_FILENO) && open_one(output_kind::term, o, out, ignored))
        return true;
    return open_one(output_kind::png, o, out, error);
}

}  // namespace platform

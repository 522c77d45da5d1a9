// Sink choice: the forced one, or fb, then term, then png dumps.
#include "choose.h"

#include <unistd.h>

#include "null.h"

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
    default:
        error = "this output is not built in yet";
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
    if (isatty(STDOUT_FILENO) && open_one(output_kind::term, o, out, ignored))
        return true;
    return open_one(output_kind::png, o, out, error);
}

}  // namespace platform

// The added views' key handling (see views.h).
#include "spacetime/views.h"

namespace spacetime {

bool added_views::next()
{
    shown_ = shown_ < count_ ? shown_ + 1 : 0;
    return shown_ != 0;
}

void added_views::toggle_projection()
{
    if (ball_ && shown_ == 2) klein_ball = !klein_ball;
    else opts.camera = opts.camera == eye::ship ? eye::outside : eye::ship;
}

void added_views::reset(const shell::settings& s)
{
    eye camera = opts.camera;
    opts = options::from(s);
    opts.camera = camera;
    shown_ = 0;
}

}  // namespace spacetime

// The guided tour's pages, turning and drawing (see tour.h; the pages are in tour_pages.cpp).
#include "app/tour.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ads/game.h"
#include "app/layout.h"
#include "ds/game.h"
#include "math/ads.h"
#include "shell/drawable.h"

namespace app {

namespace {

// Shows the page's view: the added views are selected directly, so a page does not depend on
// how many views of its own a game cycles through first.
void select_view(shell::game& g, const tour_page& page)
{
    if (auto* a = dynamic_cast<ads::game*>(&g)) {
        a->added().show(page.added_view);
        a->added().opts.camera = page.alternate ? spacetime::eye::outside : spacetime::eye::ship;
        if (page.added_view == 0 && page.alternate) a->view().model = ads::projection::klein;
        static constexpr ads::view_mode modes[] = {ads::view_mode::present, ads::view_mode::past_cone,
                                                   ads::view_mode::future_cone};
        a->view().mode = modes[std::clamp(page.own_view, 0, 2)];
    } else if (auto* d = dynamic_cast<ds::game*>(&g)) {
        d->added().show(page.added_view);
        d->added().opts.camera = page.alternate ? spacetime::eye::outside : spacetime::eye::ship;
        d->added().klein_ball = page.alternate;
        static constexpr ds::slice slices[] = {ds::slice::present, ds::slice::past, ds::slice::future};
        d->view().which = slices[std::clamp(page.own_view, 0, 2)];
    }
}

// Puts the page's turret into an AdS scene (what the War Zone's generator makes, without its
// ring of resources) and returns its id.
std::optional<std::size_t> place_turret(shell::game& g, const tour_turret& t)
{
    auto* a = dynamic_cast<ads::game*>(&g);
    if (!a || t.distance <= 0) return std::nullopt;
    ads::world& w = a->state();
    ads::object turret;
    turret.what = ads::kind::turret;
    math::vec4 at{{std::sinh(t.distance) * std::cos(t.angle), std::sinh(t.distance) * std::sin(t.angle), 0,
                   std::cosh(t.distance)}};
    turret.where = {w.ship.tile, w.ship.at * math::lift(math::left_translation(at))};
    std::int32_t k = ads::add_object(w, turret);
    ads::refresh_near(w);
    return w.objects[static_cast<std::size_t>(k)].id;
}

}  // namespace

tour::tour(const shell::settings& s, shell::game_factory factory, int tick_rate, bool attract)
    : settings_(s), factory_(std::move(factory)), tick_rate_(std::max(1, tick_rate)), attract_(attract)
{
    open(0);
}

void tour::open(std::size_t page)
{
    const auto& pages = tour_pages();
    page_ = std::min(page, pages.size() - 1);
    const tour_page& p = pages[page_];
    scene_ = factory_(p.game);
    scene_ticks_ = 0;
    turret_.reset();
    if (!scene_) return;
    shell::settings local = settings_;
    for (auto [key, value] : p.settings) local.set(key, value);
    scene_->reset(local, p.seed);
    turret_ = place_turret(*scene_, p.turret);
    select_view(*scene_, p);
    for (int i = 0; i < p.warm_up_ticks; ++i) run_tick();
}

void tour::run_tick()
{
    if (!scene_) return;
    if (scene_->over() || scene_ticks_ >= static_cast<std::int64_t>(scene_seconds) * tick_rate_) {
        std::int64_t keep = page_ticks_;
        open(page_);
        page_ticks_ = keep;
        return;
    }
    scene_->step(tour_command(tour_pages()[page_].script, scene_ticks_, tick_rate_));
    ++scene_ticks_;
}

void tour::tick(const std::vector<shell::menu_key>& keys)
{
    const std::size_t count = tour_pages().size();
    for (shell::menu_key k : keys) {
        if (k == shell::menu_key::back) {
            done_ = true;
            return;
        }
        if ((k == shell::menu_key::right || k == shell::menu_key::ok) && page_ + 1 < count) open(page_ + 1), page_ticks_ = 0;
        else if (k == shell::menu_key::left && page_ > 0) open(page_ - 1), page_ticks_ = 0;
        else if (k == shell::menu_key::ok) done_ = true;  // ok on the last page leaves
        if (done_) return;
    }
    ++page_ticks_;
    if (attract_ && page_ticks_ >= static_cast<std::int64_t>(attract_seconds) * tick_rate_) {
        if (page_ + 1 >= count) {
            done_ = true;
            return;
        }
        open(page_ + 1);
        page_ticks_ = 0;
    }
    run_tick();
}

void tour::draw(render::painter& p) const
{
    // The caption takes the bottom rows in a smaller type than the menus; the scene is drawn
    // into the rows above it, at their size, so nothing of it hides under the caption.
    layout l(p);
    const tour_page& page = tour_pages()[page_];
    int scale = std::max(1, l.scale() - 1), line = l.line_height() * scale / l.scale();
    int columns = l.columns(scale);
    std::vector<std::string> lines = layout::wrap(page.caption, columns);
    int rows = static_cast<int>(lines.size()) + 2;
    int top = std::max(l.height() / 2, l.height() - rows * line - l.margin());
    render::image_view above = p.target();
    above.height = top;
    render::painter scene_painter(above);
    auto* watched = dynamic_cast<const shell::watchable*>(scene_.get());
    if (watched && turret_ && page.turret.seen_by)
        watched->draw_from(scene_painter, {shell::observer::kind::object, *turret_}, nullptr);
    else if (auto* d = dynamic_cast<const shell::drawable*>(scene_.get()))
        d->draw(scene_painter);
    p.fill_rect(0, top, l.width(), l.height() - top, {0x000000, 255});
    int y = top + l.margin() / 2;
    l.text(l.margin(), y, page.title, palette::accent, scale);
    y += line;
    for (const std::string& text : lines) l.text(l.margin(), y, text, palette::text, scale), y += line;
    std::string hint = "page " + std::to_string(page_ + 1) + "/" + std::to_string(tour_pages().size()) +
                       (attract_ ? "  - press any button" : "  left/right turn pages, back leaves");
    l.text(l.margin(), y, layout::fit(hint, columns), palette::dim, scale);
}

}  // namespace app

// Drawing of every screen of the application with the painter and the
// built-in font: the menus, settings, game over, name entry, score tables,
// help pages, credits, the kiosk's pages and the notices over them.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/application.h"
#include "app/frame.h"
#include "app/layout.h"
#include "render/font.h"
#include "shell/drawable.h"
#include "version.h"

namespace app {
namespace {

using render::pt;

// A quiet sky behind the menus: fixed stars (from a hash of their index,
// so every frame is the same) and the de Sitter game's main star with a
// light-cone ring, sized by the screen.
void backdrop(render::painter& p)
{
    const int w = p.target().width, h = p.target().height;
    std::uint32_t x = 0x9e3779b9u;
    for (int i = 0; i < 90; ++i) {
        x ^= x << 13, x ^= x >> 17, x ^= x << 5;
        int sx = static_cast<int>(x % static_cast<std::uint32_t>(std::max(1, w)));
        int sy = static_cast<int>((x >> 12) % static_cast<std::uint32_t>(std::max(1, h)));
        int size = 1 + h / 540 * static_cast<int>((x >> 28) & 1);
        p.fill_rect(sx, sy, size, size, {0x8088a8, static_cast<std::uint8_t>(60 + (x >> 24) % 140)});
    }
    double r = h / 12.0, cx = w * 0.82, cy = h * 0.80;
    p.fill_circle(pt(cx, cy), render::fixed::from_double(r * 1.6), {palette::accent, 28});
    p.fill_circle(pt(cx, cy), render::fixed::from_double(r), {palette::accent, 230});
    p.stroke_circle(pt(cx, cy), render::fixed::from_double(r * 2.6), render::fixed::from_double(std::max(1.0, h / 400.0)),
                    {0x6fa8ff, 110});
}

// A box with a border around the given area (for notices and the pause menu).
void panel(const layout& l, int x, int y, int w, int h)
{
    render::painter& p = l.painter();
    int b = std::max(1, l.scale());
    p.fill_rect(x, y, w, h, {palette::background, 225});
    p.fill_rect(x, y, w, b, {palette::accent, 255});
    p.fill_rect(x, y + h - b, w, b, {palette::accent, 255});
    p.fill_rect(x, y, b, h, {palette::accent, 255});
    p.fill_rect(x + w - b, y, b, h, {palette::accent, 255});
}

// Lines of text in a centred panel over whatever is on the screen.
void notice_box(const layout& l, const std::vector<std::string>& lines, std::uint32_t rgb)
{
    int h = static_cast<int>(lines.size()) * l.line_height() + l.line_height();
    int y = (l.height() - h) / 2;
    panel(l, l.margin(), y, l.width() - 2 * l.margin(), h);
    for (std::size_t i = 0; i < lines.size(); ++i)
        l.centred(y + l.line_height() / 2 + static_cast<int>(i) * l.line_height(), lines[i], rgb);
}

void dim(render::painter& p) { p.fill_rect(0, 0, p.target().width, p.target().height, {0x000000, 150}); }

// The game's own picture, or, for a game that cannot draw itself, its
// state as the trace reports it.
void draw_game(const layout& l, const shell::game& g)
{
    if (auto d = dynamic_cast<const shell::drawable*>(&g)) {
        d->draw(l.painter());
        return;
    }
    shell::trace_record r;
    g.trace(r);
    char line[160];
    int y = l.margin();
    std::snprintf(line, sizeof line, "%s  proper time %.2f", r.game.c_str(), r.ship_pt);
    l.text(l.margin(), y, line, palette::text);
    std::snprintf(line, sizeof line, "hull %.0f  ammo %.0f  fuel %.1f  oxygen %.1f", r.hp, r.ammo, r.fuel, r.oxygen);
    l.text(l.margin(), y + l.line_height(), line, palette::text);
}

std::string score_text(const std::vector<double>& scores)
{
    std::string out;
    char number[32];
    for (double v : scores) {
        std::snprintf(number, sizeof number, "%s%.0f", out.empty() ? "" : " / ", v);
        out += number;
    }
    return out.empty() ? "0" : out;
}

std::string duration(std::int64_t ticks, int rate)
{
    std::int64_t seconds = ticks / std::max(1, rate);
    char text[32];
    std::snprintf(text, sizeof text, "%lld:%02lld", static_cast<long long>(seconds / 60),
                  static_cast<long long>(seconds % 60));
    return text;
}

const char* game_title(std::string_view id) { return id == "ads" ? "Anti-de Sitter" : "De Sitter"; }

void title_screen(const layout& l, const shell::flow& f, int credits, bool kiosk)
{
    if (l.compact()) {
        l.centred(0, "RELATIVE HELL", palette::accent);
        l.menu(l.line_height() + 2, f.items(), f.cursor());
        return;
    }
    backdrop(l.painter());
    int big = l.scale() * 3;
    if (l.columns(big) < 13) big = l.scale() * 2;
    int y = l.height() / 10;
    l.centred(y, "RELATIVE HELL", palette::accent, big);
    y += render::builtin_font().height() * big + l.scale() * 4;
    l.centred(y, "spaceflight in curved spacetime", palette::dim);
    y += l.line_height() * 2;
    l.menu(y, f.items(), f.cursor());
    if (kiosk) l.footer(credits > 0 ? "credits: " + std::to_string(credits) : "insert a coin or press start");
    else l.footer(std::string("up/down choose, fire or enter selects   v") + rh::version);
}

void help_screen(const layout& l, std::size_t page)
{
    const auto& pages = shell::help_pages();
    text_block body = help_body(l, page);
    l.heading(pages[page % pages.size()].title);
    int y = body.top;
    for (const std::string& line : body.lines) {
        if (y + l.line_height() > body.bottom) break;  // only below 240 rows, where the pages do not fit
        l.text(l.margin(), y, line, palette::text);
        y += l.line_height();
    }
    l.footer("page " + std::to_string(page % pages.size() + 1) + "/" + std::to_string(pages.size()) +
             "  left/right turn, back returns");
}

void credits_screen(const layout& l)
{
    int y = l.heading("Credits");
    const char* lines[] = {
        "Relative Hell for framebuffers",
        "after the game Relative Hell by Zeno Rogue and the paper on its spacetimes",
        "rendering, physics and menus written for this port",
        "font: Terminus Bold (SIL Open Font License)",
    };
    for (const char* line : lines)
        for (const std::string& part : layout::wrap(line, l.columns(0))) {
            l.centred(y, part, palette::text);
            y += l.line_height();
        }
    l.footer("back returns");
}

void scores_table(const layout& l, const shell::score_table& t, std::string_view variant, std::size_t index, int rate, int y)
{
    std::vector<shell::score_entry> rows = t.ranking(variant, index);
    if (rows.empty()) {
        l.centred(y, "no scores yet", palette::dim);
        return;
    }
    char line[200];
    for (std::size_t i = 0; i < rows.size() && y < l.height() - 2 * l.line_height(); ++i, y += l.line_height()) {
        const shell::score_entry& e = rows[i];
        std::snprintf(line, sizeof line, "%2zu %-8s %12s %6s %s", i + 1, e.name.c_str(), score_text(e.scores).c_str(),
                      duration(e.ticks, rate).c_str(), e.reason.c_str());
        l.text(l.margin(), y, line, i == 0 ? palette::accent : palette::text);
    }
}

void settings_screen(const layout& l, const shell::settings_menu& m)
{
    int y = l.heading("Settings");
    std::vector<shell::settings_menu::row> rows = m.rows();
    int help_lines = 3;
    int room = std::max(1, (l.height() - y - (help_lines + 2) * l.line_height()) / l.line_height());
    std::size_t first = m.cursor() >= static_cast<std::size_t>(room / 2) ? m.cursor() - room / 2 : 0;
    first = std::min(first, rows.size() > static_cast<std::size_t>(room) ? rows.size() - room : 0);
    int value_x = l.width() / 2 + l.margin();
    for (std::size_t i = first; i < rows.size() && i < first + room; ++i, y += l.line_height()) {
        bool at = i == m.cursor();
        if (at) l.painter().fill_rect(l.margin(), y - l.scale(), l.width() - 2 * l.margin(), l.line_height(), {palette::highlight, 255});
        std::uint32_t rgb = at ? palette::accent : rows[i].changed ? palette::text : palette::dim;
        int key_cols = (value_x - l.margin()) / (render::builtin_font().width() * l.scale()) - 1;
        l.text(l.margin(), y, layout::fit(rows[i].key, key_cols), rgb);
        l.text(value_x, y, rows[i].value + (rows[i].changed ? " *" : ""), rgb);
    }
    if (rows.empty()) return;
    const auto& r = rows[m.cursor()];
    int hy = l.height() - (help_lines + 1) * l.line_height();
    std::vector<std::string> help = layout::wrap_with_tail(r.help, "default " + r.default_value + ", range " + r.range, l.columns(0), help_lines);
    for (std::size_t i = 0; i < help.size(); ++i, hy += l.line_height())
        l.text(l.margin(), hy, help[i], i + 1 == help.size() ? palette::dim : palette::text);
    l.footer("left/right change, ok default, back saves");
}

void name_screen(const layout& l, const shell::name_picker& n, const shell::score_entry& e)
{
    int y = l.heading("A new high score");
    l.centred(y, "score " + score_text(e.scores), palette::text);
    y += l.line_height() * 2;
    l.centred(y, "enter your name", palette::dim);
    y += l.line_height() * 2;
    int big = l.scale() * 2;
    const render::font& f = render::builtin_font();
    int cell = f.width() * big + l.scale() * 4;
    int slots = static_cast<int>(n.max_length());
    while (slots * cell > l.width() - 2 * l.margin() && big > 1) cell = f.width() * --big + l.scale() * 4;
    int x0 = (l.width() - slots * cell) / 2;
    std::string name = n.name();
    for (int i = 0; i < slots; ++i) {
        int x = x0 + i * cell;
        bool at = static_cast<std::size_t>(i) == n.cursor();
        std::string glyph(1, at ? n.glyph() : i < static_cast<int>(name.size()) ? name[i] : ' ');
        if (at) l.painter().fill_rect(x, y - l.scale(), cell - l.scale() * 2, f.height() * big + l.scale() * 2, {palette::highlight, 255});
        render::draw_text(l.painter(), f, x + l.scale(), y, glyph, {at ? palette::accent : palette::text, 255}, big);
        l.painter().fill_rect(x, y + f.height() * big + l.scale() * 2, cell - l.scale() * 2, std::max(1, l.scale()), {palette::dim, 255});
    }
    l.footer("up/down letter, fire next, back previous, > ends, < deletes");
}

void game_over_screen(const layout& l, const shell::flow& f, const shell::score_entry& e, int rate)
{
    dim(l.painter());
    int h = 6 * l.line_height();
    int y = (l.height() - h) / 2;
    panel(l, l.margin(), y, l.width() - 2 * l.margin(), h);
    y += l.line_height() / 2;
    l.centred(y, "GAME OVER", palette::warning, l.scale() * 2);
    y += l.line_height() * 2;
    l.centred(y, e.reason.empty() ? "the game has ended" : e.reason, palette::text);
    y += l.line_height();
    l.centred(y, "score " + score_text(e.scores) + "   time " + duration(e.ticks, rate), palette::accent);
    y += l.line_height();
    l.menu(y, f.items(), f.cursor());
}

void pause_screen(const layout& l, const shell::flow& f)
{
    dim(l.painter());
    int h = static_cast<int>(f.items().size() + 3) * l.line_height();
    int y = (l.height() - h) / 2;
    panel(l, l.margin(), y, l.width() - 2 * l.margin(), h);
    l.centred(y + l.line_height() / 2, "Paused", palette::accent);
    l.menu(y + 2 * l.line_height(), f.items(), f.cursor());
}

}  // namespace

text_block help_body(const layout& l, std::size_t page)
{
    const auto& pages = shell::help_pages();
    const shell::help_page& hp = pages[page % pages.size()];
    return {layout::wrap(hp.text, l.columns(0)), l.body_top(hp.title), l.body_bottom()};
}

void draw_game_frame(render::painter& p, const shell::game& g, bool cleared)
{
    if (!cleared) p.clear(palette::background);
    layout l(p);
    draw_game(l, g);
}

std::uint32_t application::frame_background() { return palette::background; }

void application::draw(render::painter& p, bool cleared) const
{
    if (!cleared) p.clear(palette::background);
    layout l(p);
    int rate = tick_rate_;
    bool attract = kiosk_ && kiosk_->screen() == shell::kiosk_screen::attract;
    auto table_for = [&](std::string_view id) {
        std::size_t index = id == "ads" ? static_cast<std::size_t>(settings_.find("scores.sort_by") ? settings_.integer("scores.sort_by") : 3) : 0;
        return std::pair{&scores(id), index};
    };
    switch (current_view()) {
    case view::service:
        if (settings_menu_) settings_screen(l, *settings_menu_);
        else {
            l.menu(l.heading("Service"), service_menu_items(), service_cursor_);
            l.footer("credits: " + std::to_string(kiosk_->credits()));
        }
        break;
    case view::demo:
        draw_replay(l);
        break;
    case view::playing: draw_game(l, *game_); break;
    case view::tour: tour_->draw(p); break;
    case view::menu:
        if (attract) {
            std::string id = kiosk_->item() == shell::attract_item::scores_ads ? "ads" : "ds";
            auto [t, index] = table_for(id);
            scores_table(l, *t, "", index, rate, l.heading(std::string("High scores: ") + game_title(id)));
            l.footer("press any button");
            break;
        }
        switch (flow_.current()) {
        case shell::screen::title: title_screen(l, flow_, kiosk_ ? kiosk_->credits() : 0, kiosk_.has_value()); break;
        case shell::screen::choose_game: {
            int y = l.heading("Choose a spacetime");
            std::vector<std::string> items;
            std::size_t cursor = 0;
            for (std::size_t i = 0; i < flow_.items().size(); ++i) {
                if (!available(flow_.items()[i].starts_with("Anti-de Sitter") ? "ads" : "ds")) continue;
                if (i == flow_.cursor()) cursor = items.size();
                items.push_back(flow_.items()[i]);
            }
            for (std::string& item : items) item = layout::fit(item, l.columns(0) - 3);
            l.menu(y, items, cursor);
            l.footer("fire starts, back returns");
            break;
        }
        case shell::screen::replays:
            l.menu(l.heading("Replays"), flow_.items(), flow_.cursor());
            l.footer("fire watches, back returns");
            break;
        case shell::screen::help: help_screen(l, flow_.help_page()); break;
        case shell::screen::credits: credits_screen(l); break;
        case shell::screen::scores: {
            int y = l.heading("High scores");
            std::vector<std::string> ids = options_.games;
            if (ids.empty()) l.centred(y, "no game is built into this program", palette::dim);
            for (const std::string& id : ids) {
                l.text(l.margin(), y, game_title(id), palette::accent);
                auto [t, index] = table_for(id);
                std::string variant = settings_.variant(id);
                if (!variant.empty()) l.text(l.width() / 2, y, "changed settings", palette::warning);
                scores_table(l, *t, variant, index, rate, y + l.line_height());
                y += l.line_height() * static_cast<int>(std::min<std::size_t>(t->ranking(variant, index).size(), 4) + 2);
            }
            l.footer("back returns");
            break;
        }
        case shell::screen::settings:
            if (settings_menu_) settings_screen(l, *settings_menu_);
            break;
        case shell::screen::playing:
            if (game_) draw_game(l, *game_);
            break;
        case shell::screen::tour: break;  // drawn by the tour while it runs (view::tour)
        case shell::screen::pause_menu:
            if (game_) draw_game(l, *game_);
            if (!camera_) pause_screen(l, flow_);
            break;
        case shell::screen::game_over:
            if (game_) draw_game(l, *game_);
            game_over_screen(l, flow_, last_entry_, rate);
            break;
        case shell::screen::name_entry:
            if (picker_) name_screen(l, *picker_, last_entry_);
            break;
        }
        break;
    }
    if (!notice_.empty()) notice_box(l, layout::wrap(notice_, l.columns(0) - 2), palette::text);
    if (!hold_notice_.empty()) {
        std::vector<std::string> lines = layout::wrap(hold_notice_, l.columns(0) - 2);
        lines.push_back("press a button on the pad, or enter to go on");
        notice_box(l, lines, palette::warning);
    }
}

}  // namespace app

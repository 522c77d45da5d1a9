// dS background texture: closed-form positions (exact at large star-time offsets), the
// reference's schedule and fade, and the picture drawn under the game.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../platform/ds_texture.h"
#include "../platform/png.h"
#include "ds/game.h"
#include "ds/texture.h"
#include "shell/config.h"
#include "shell/game_settings.h"

using namespace ds;

// The closed form is the point R(n) L^t O seen from the star at star time s (the matrix
// L^{-s} R(n)), met with the star's slice: equal to the matrix computation where that is
// exact (small s), and still a unit point of the slice, beside the horizon, where L^{-s}
// would be 10^17 (s = 40).
TEST(DsTexture, ClosedFormMatchesTheMatrixAndStaysExactFarAway)
{
    for (double theta : {0.3, 1.2, 2.0, 2.9})
        for (double phi : {0.0, 1.0, 4.0})
            for (double s : {0.0, 0.5, 2.0, 4.0}) {
                math::mat4 frame = math::rotation(0, 1, -phi) * math::rotation(0, 2, theta);
                auto m = math::ds_slice_crossing(math::ds_time(-s) * frame);
                ASSERT_TRUE(m);
                worldline w = texture_point(theta, phi, s);
                math::mat4 direct = math::ds_time(-s) * frame * math::ds_time(m->t);
                for (int i = 0; i < 4; ++i) {
                    EXPECT_NEAR(w.p[i], m->event[i], 1e-11) << theta << " " << phi << " " << s;
                    EXPECT_NEAR(w.q[i], direct[i][3], 1e-9 * (1 + std::fabs(direct[i][3])));
                }
            }
    worldline far = texture_point(0.4, 1, 40);
    double norm = far.p[0] * far.p[0] + far.p[1] * far.p[1] + far.p[2] * far.p[2];
    EXPECT_NEAR(norm, 1, 1e-12);
    EXPECT_EQ(far.p[3], 0);
    EXPECT_LT(far.p[2], 1e-15);   // at the star's horizon
    EXPECT_NEAR(std::atan2(far.p[1], far.p[0]), 1, 1e-12);  // along its own meridian
    // Near the horizon the point recedes at rapidity about s: its velocity is huge but exact
    // in each component, and an observer at the star still meets it at the closed-form point.
    auto seen = meet(far, slice::present);
    ASSERT_TRUE(seen);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(seen->event[i], far.p[i], 1e-12);
    worldline mid = texture_point(0.4, 1, 10);
    double g = mid.q[0] * mid.q[0] + mid.q[1] * mid.q[1] + mid.q[2] * mid.q[2] - mid.q[3] * mid.q[3];
    EXPECT_NEAR(g, -1, 1e-6);  // a unit timelike velocity
}

// Windows [c - L, c + L], L = pi aspect + 6, the first centred at 0, each next at the last end
// + U[1, 3] + L; the opacity is 1 inside, 0 between windows, smooth at the edges.
TEST(DsTexture, ScheduleAndFadeAreTheReferences)
{
    const double pi = std::acos(-1.0);
    auto w = texture_schedule(2, 5, 500);
    ASSERT_GT(w.size(), 10u);
    EXPECT_EQ(w[0].centre, 0);
    EXPECT_NEAR(w[0].length, 2 * pi + 6, 1e-12);
    for (std::size_t i = 1; i < w.size(); ++i) {
        double gap = w[i].centre - (w[i - 1].centre + w[i - 1].length) - w[i].length;
        EXPECT_GE(gap, 1);
        EXPECT_LE(gap, 3);
    }
    std::size_t k = 99;
    EXPECT_EQ(texture_fade(w, w[3].centre, &k), 1);
    EXPECT_EQ(k, 3u);
    double end = w[3].centre + w[3].length;
    EXPECT_EQ(texture_fade(w, end + 0.5, nullptr), 0);  // between windows
    EXPECT_NEAR(texture_fade(w, end - 1, nullptr), 0.5, 1e-12);
    EXPECT_LT(texture_fade(w, end - 0.2, nullptr), texture_fade(w, end - 0.5, nullptr));
}

// The game draws the generated picture behind everything with view.ds_texture on, nothing with
// it off; the picture never changes the simulation.
TEST(DsTexture, DrawnWhenOnNotWhenOff)
{
    shell::settings s;
    shell::define_game_settings(s);
    ASSERT_EQ(s.set("ds.waves", "off"), "");
    game on, off;
    on.reset(s, 4);
    ASSERT_EQ(s.set("view.ds_texture", "off"), "");
    off.reset(s, 4);
    EXPECT_TRUE(on.background().image);
    EXPECT_FALSE(off.background().image);
    for (int t = 0; t < 120; ++t) on.step({}), off.step({});
    EXPECT_EQ(on.state_hash(), off.state_hash());
    render::canvas a(320, 240), b(320, 240);
    render::painter pa(a.view()), pb(b.view());
    on.draw(pa);
    off.draw(pb);
    int lit_on = 0, lit_off = 0;
    for (int y = 100; y < 200; ++y)
        for (int x = 20; x < 300; ++x) lit_on += a.row(y)[x] != 0, lit_off += b.row(y)[x] != 0;
    EXPECT_GT(lit_on, lit_off + 5000);
}

// view.ds_texture_file, a path setting: empty by default (the built-in planet), set from the
// configuration file or --set, checked there (a .png name in any case, no control characters)
// with the file and line of a bad value, and written back by the saved configuration.
TEST(DsTexture, FileSettingIsAPathCheckedWhereItIsWritten)
{
    shell::settings s;
    shell::define_game_settings(s);
    EXPECT_EQ(s.path("view.ds_texture_file"), "");
    EXPECT_TRUE(s.is_default("view.ds_texture_file"));
    auto said = shell::apply_ini(s,
                                 "[view]\n"
                                 "ds_texture_file = pictures/Earth.PNG\n"
                                 "ds_texture_file = earth.jpg\n"
                                 "ds_texture_file = a\tb.png\n",
                                 "my.conf");
    ASSERT_EQ(said.size(), 2u);
    EXPECT_EQ(said[0], "my.conf:3: view.ds_texture_file: 'earth.jpg' is not a .png file; keeping pictures/Earth.PNG");
    EXPECT_EQ(said[1], "my.conf:4: view.ds_texture_file: 'a\tb.png' has a control character; keeping pictures/Earth.PNG");
    EXPECT_EQ(s.path("view.ds_texture_file"), "pictures/Earth.PNG");
    EXPECT_EQ(s.text("view.ds_texture_file"), "pictures/Earth.PNG");
    EXPECT_FALSE(s.is_default("view.ds_texture_file"));
    EXPECT_EQ(s.variant("ds"), "");  // a view setting: scores stay comparable

    shell::settings back;
    shell::define_game_settings(back);
    EXPECT_TRUE(shell::apply_ini(back, shell::format_ini(s), "saved").empty());
    EXPECT_EQ(back.path("view.ds_texture_file"), "pictures/Earth.PNG");
    EXPECT_EQ(shell::apply_override(back, "view.ds_texture_file=/srv/sky.png"), "");
    EXPECT_EQ(back.path("view.ds_texture_file"), "/srv/sky.png");
    EXPECT_NE(shell::apply_override(back, "view.ds_texture_file=sky"), "");
    back.reset("view.ds_texture_file");
    EXPECT_EQ(back.path("view.ds_texture_file"), "");
}

// The file the setting names becomes the background of every dS game the factory builds;
// RELHELL_DS_TEXTURE overrides it; a file that cannot be read is a one-line error naming the
// setting and the file.
TEST(DsTexture, FileSettingGivesThePictureAndTheVariableOverridesIt)
{
    char dir[] = "/tmp/relhell-ds-texture-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    auto write = [&](const char* name, int w, int h, std::uint32_t rgb) {
        render::canvas c(w, h);
        render::painter(c.view()).clear(rgb);
        std::string path = std::string(dir) + "/" + name, error;
        EXPECT_TRUE(platform::write_png(path, c.view(), error)) << error;
        return path;
    };
    std::string red = write("red.png", 8, 4, 0xFF0000), blue = write("blue.png", 6, 3, 0x0000FF);
    auto picture_of = [](const std::string& setting, std::string& error) -> std::shared_ptr<const texture_image> {
        shell::settings s;
        shell::define_game_settings(s);
        if (!setting.empty()) {
            EXPECT_EQ(s.set("view.ds_texture_file", setting), "");
        }
        shell::game_factory games = [](std::string_view) -> std::unique_ptr<shell::game> { return make_game(); };
        if (!platform::with_ds_texture(games, s, error)) return nullptr;
        auto g = games("ds");
        g->reset(s, 4);
        return dynamic_cast<game&>(*g).background().image;
    };
    unsetenv("RELHELL_DS_TEXTURE");
    std::string error;
    auto built_in = picture_of("", error);
    ASSERT_TRUE(built_in);
    EXPECT_EQ(built_in->width, 256);  // the generated planet
    auto from_setting = picture_of(red, error);
    ASSERT_TRUE(from_setting);
    EXPECT_EQ(from_setting->width, 8);
    EXPECT_EQ(from_setting->at(0.5, 0.5), 0xFF0000u);
    setenv("RELHELL_DS_TEXTURE", blue.c_str(), 1);
    auto from_variable = picture_of(red, error);
    unsetenv("RELHELL_DS_TEXTURE");
    ASSERT_TRUE(from_variable);
    EXPECT_EQ(from_variable->width, 6);
    EXPECT_EQ(from_variable->at(0.5, 0.5), 0x0000FFu);
    std::string missing = std::string(dir) + "/none.png";
    EXPECT_FALSE(picture_of(missing, error));
    EXPECT_EQ(error.rfind("view.ds_texture_file: " + missing + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
    std::remove(red.c_str());
    std::remove(blue.c_str());
    rmdir(dir);
}

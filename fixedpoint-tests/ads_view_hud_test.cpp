// The HUD's bottom lines: the view's name says who looks (the ship, a turret, the camera), and
// a status line takes its own row only where that row is clear of the bars and treasures.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "ads/hud.h"
#include "ads/world.h"
#include "ads_support.h"
#include "render/canvas.h"
#include "render/font.h"

namespace {

TEST(AdsViewHud, TheViewsNameSaysWhoLooks)
{
    ads::view_options v;
    v.mode = ads::view_mode::past_cone;
    EXPECT_EQ(ads::view_name(v, "", false), "Poincare, past light cone: what the ship sees");
    EXPECT_EQ(ads::view_name(v, "turret 0", false), "Poincare, past light cone: what turret 0 sees");
    EXPECT_EQ(ads::view_name(v, "turret 0", true), "Poincare, past: turret 0");
    v.model = ads::projection::klein;
    v.mode = ads::view_mode::present;
    EXPECT_EQ(ads::view_name(v, "", false), "Klein, present");
    EXPECT_EQ(ads::view_name(v, "rock 4", false), "Klein, present slice of rock 4");
    EXPECT_EQ(ads::view_name(v, "", true), "Klein");
    v.mode = ads::view_mode::future_cone;
    EXPECT_EQ(ads::view_name(v, "", false), "Klein, future light cone");
    EXPECT_EQ(ads::view_name(v, "the camera", true), "Klein, future: the camera");
}

// The rows holding pixels of one colour, first and last (-1 when none).
std::pair<int, int> rows_of(const render::canvas& c, std::uint32_t rgb)
{
    int first = -1, last = -1;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x)
            if (c.row(y)[x] == rgb) {
                if (first < 0) first = y;
                last = y;
            }
    return {first, last};
}

TEST(AdsViewHud, TheStatusKeepsClearOfTheTreasures)
{
    ads::world w;
    ads_test::start(w);
    ads::view_options v;
    const std::uint32_t status_white = 0xFFFFFF, name_grey = 0xA0A0A0, platinum = 0xFFD500;
    // A tall view: the status (white) on its own row, between the treasures and the name.
    render::canvas tall(640, 480);
    render::painter pt(tall.view());
    ads::draw_hud(pt, w, v, "camera: paused", "the camera");
    auto [white0, white1] = rows_of(tall, status_white);
    auto [grey0, grey1] = rows_of(tall, name_grey);
    auto [gold0, gold1] = rows_of(tall, platinum);
    ASSERT_GE(white0, 0);
    EXPECT_GT(white0, gold1);
    EXPECT_LT(white1, grey0);
    // A low one (a tour page's scene above its caption, 120 rows at 320 columns): no room for a
    // row of its own, so the status follows the name, on the name's rows.
    render::canvas low(320, 120);
    render::painter pl(low.view());
    ads::draw_hud(pl, w, v, "camera: paused", "the camera");
    EXPECT_EQ(rows_of(low, status_white).first, -1);
    auto [lgold0, lgold1] = rows_of(low, platinum);
    auto [lgrey0, lgrey1] = rows_of(low, name_grey);
    ASSERT_GE(lgrey0, 0);
    EXPECT_GT(lgrey0, lgold1);
    (void)gold0, (void)grey1, (void)lgold0, (void)lgrey1;
}

}  // namespace

// The guided tour's pages and the scripted flights of their ships.
#include <cmath>

#include "app/tour.h"

namespace app {

namespace {

using input::action;

input::tick_command hold(std::initializer_list<action> actions)
{
    input::tick_command c;
    for (action a : actions) c.buttons |= input::bit(a);
    return c;
}

}  // namespace

input::tick_command tour_command(tour_script script, std::int64_t t, int tick_rate)
{
    const std::int64_t second = tick_rate;
    switch (script) {
    case tour_script::coast: return {};
    case tour_script::fire_around: {
        // Eight taps of thrust, each turning the heading by an eighth, each followed by a shot.
        static constexpr action dirs[8][2] = {
            {action::thrust_up, action::thrust_up},      {action::thrust_up, action::thrust_right},
            {action::thrust_right, action::thrust_right}, {action::thrust_down, action::thrust_right},
            {action::thrust_down, action::thrust_down},  {action::thrust_down, action::thrust_left},
            {action::thrust_left, action::thrust_left},  {action::thrust_up, action::thrust_left}};
        std::int64_t gap = std::max<std::int64_t>(4, second / 8), k = t / gap, phase = t % gap;
        if (k >= 8) return {};
        if (phase == 0) return hold({dirs[k][0], dirs[k][1]});
        if (phase == 1) return hold({action::fire});
        return {};
    }
    case tour_script::thrust_pulses: {
        static constexpr action dirs[4] = {action::thrust_right, action::thrust_up, action::thrust_left,
                                           action::thrust_down};
        std::int64_t k = t / (3 * second), phase = t % (3 * second);
        if (phase < second / 3) return hold({dirs[k % 4]});
        return {};
    }
    case tour_script::drift_away: return t < second * 4 / 5 ? hold({action::thrust_right}) : input::tick_command{};
    case tour_script::dodge: {
        double a = 0.4 * static_cast<double>(t) / static_cast<double>(second);
        input::tick_command c;
        c.stick_x = static_cast<std::int16_t>(std::lround(9000 * std::cos(a)));
        c.stick_y = static_cast<std::int16_t>(std::lround(9000 * std::sin(a)));
        return c;
    }
    }
    return {};
}

const std::vector<tour_page>& tour_pages()
{
    static const std::vector<tour_page> pages = {
        {"1. Anti-de Sitter space",
         "A spaceship in the universal cover of anti-de Sitter spacetime. What you see is the ship's present: "
         "every tile corner and every rock is drawn where its worldline crosses the ship's simultaneity slice, "
         "in the Poincare disk. Turn the pages with left and right.",
         "ads", 5, {{"ads.rock_density", "1"}}, 0, false, tour_script::coast, 0},
        {"2. The map seems to rotate",
         "The tiles stand still, yet they move along the geodesics M^t, while the ship's clock is R^t_34. Seen from "
         "the ship everything circles it: a timelike geodesic cannot stay at one place off the centre, it is pulled "
         "inwards. Rocks orbit in circles and ellipses.",
         "ads", 5, {{"ads.rock_density", "1"}}, 0, false, tour_script::thrust_pulses, 0},
        {"3. Lorentz contraction of the map",
         "All tiles are regular heptagons and the Poincare disk is conformal, yet far tiles look narrow: the map "
         "co-moves with the rotation of spacetime, so far tiles move fast relative to the ship and are contracted "
         "along their motion.",
         "ads", 7, {}, 0, false, tour_script::coast, 0},
        {"4. The Klein disk undoes the contraction",
         "Distances in the slice are half those of the hyperbolic plane the map tiles. In the Beltrami-Klein disk of "
         "the slice (the Poincare disk of that plane) the contraction is exactly undone: the heptagons are regular "
         "again. In the game the projection key switches.",
         "ads", 7, {}, 0, true, tour_script::coast, 0},
        {"5. Geodesics refocus",
         "The ship fires eight missiles in eight directions. Every timelike geodesic from one event meets again "
         "after proper time pi: the missiles fly out, turn, and all come back to the ship at once, where their "
         "lives end.",
         "ads", 9, {{"ads.rock_density", "0"}, {"ads.max_ammo", "20"}}, 0, false, tour_script::fire_around, 0},
        {"6. The spacetime view",
         "The 2+1 dimensional spacetime around the ship, time pointing up. Each event is placed at the geodesic "
         "from the ship that reaches it, scaled by proper time or distance (the log map). Rocks are stacks of "
         "outlines along their worldlines, helices round the ship; blue and orange rings are its light cone.",
         "ads", 5, {{"ads.rock_density", "1"}}, 1, true, tour_script::coast, 0},
        {"7. The light cone in spacetime",
         "Light travels on the cone: the ship sees now exactly the events on the lower, blue cone, and can reach "
         "those inside the upper one. A rock crossing the blue cone is what the ship's eyes receive from it; the "
         "outline at the ship's height is where the rock is now.",
         "ads", 5, {{"ads.rock_density", "1"}}, 1, true, tour_script::thrust_pulses, 0},
        {"8. What the ship sees: the past light cone",
         "Instead of the present slice, this view shows where every worldline crosses the ship's past light cone: "
         "the light that reaches the ship now. Far things are seen as they were long ago, and the map appears "
         "turned by the time the light took.",
         "ads", 5, {{"ads.rock_density", "1"}}, 0, false, tour_script::coast, 0, 1},
        {"9. The future light cone",
         "The future light cone: where the ship's light will reach each worldline. Missiles fired a moment ago are "
         "stretched along their flight, since their front and back meet the cone at different times.",
         "ads", 9, {{"ads.rock_density", "0"}, {"ads.max_ammo", "20"}}, 0, false, tour_script::fire_around, 30, 2},
        {"10. Turrets see the past",
         "Riding a turret, looking along its past light cone: all it knows of the ship is the light reaching it "
         "now, so it sees the ship (grey) where it was a while ago. It fires where that ship would be if it "
         "coasted on: this ship coasts and is hit; one that thrusts in time is missed.",
         "ads", 11, {{"ads.rock_density", "0"}}, 0, false, tour_script::coast,
         0, 1, {0.9, 1.0, true}},
        {"11. Where a turret aims",
         "The same turret seen from the ship, at the upper left. Its barrel and its red missiles do not point at "
         "the ship now but at where the ship it saw, coasting on, will meet them. Light and missiles take time: "
         "the turret lives in the ship's past.",
         "ads", 11, {{"ads.rock_density", "0"}}, 0, false, tour_script::coast,
         240, 0, {0.9, 1.0, false}},
        {"12. The ship's eye: a Klein disk of velocities",
         "Looking along its own time axis the ship sees a circle of radius 1: inside are the events it could "
         "reach. That disk is the hyperbolic plane of velocities in the Beltrami-Klein model; the green grid is "
         "the map's rest frame. Each thrust moves it by an isometry of the disk.",
         "ads", 5, {{"ads.rock_density", "1"}}, 1, false, tour_script::thrust_pulses, 0},
        {"13. Dual spacetime",
         "Anti-de Sitter spacetime is the group SL(2,R), which acts on itself from the left and from the right. "
         "Exchanging the two actions (swapping x1, x2 with x3, x4) gives another, equally valid picture of the same "
         "motions; the map, built from left actions, is not shown.",
         "ads", 5, {{"ads.rock_density", "1"}}, 2, true, tour_script::coast, 0},
        {"14. de Sitter space: expansion and the horizon",
         "In de Sitter space, space expands. The ship thrusts away from the yellow main star and coasts: the star "
         "recedes towards the ship's horizon (the thin circle), and the star time it shows slows down and freezes.",
         "ds", 3, {{"ds.waves", "false"}, {"ds.lost_after", "100"}}, 0, false, tour_script::drift_away, 0},
        {"15. Equators of bullets",
         "Every geodesic of the sphere comes close to the star once and then escapes towards an equator. The "
         "bullets already avoided lie along one great circle, those still to come along another: the equators of "
         "the star's frame and of the ship's.",
         "ds", 7, {{"ds.invincibility", "6"}}, 0, false, tour_script::dodge, 600},
        {"16. Time dilation versus score",
         "The score is the main star's proper time as the ship sees it; the ship's own time is shown beside it. "
         "The star moves on a geodesic and the ship does not, so the score falls behind: that is time dilation, "
         "read off the two clocks.",
         "ds", 7, {{"ds.invincibility", "6"}}, 0, false, tour_script::dodge, 240},
        {"17. de Sitter spacetime",
         "The same spacetime view in de Sitter space: the main star's worldline in yellow, the bullets' in white, "
         "each as a stack of outlines, spread apart by the expansion. Time points up; the ship is at the centre.",
         "ds", 7, {{"ds.invincibility", "6"}}, 1, true, tour_script::dodge, 240},
        {"18. The H3 dual view",
         "de Sitter space and hyperbolic 3-space have the same isometries. Applied to H3, the ship's view moves a "
         "camera through the {4,3,5} honeycomb of cubes: time carries it forward, thrust sideways. Objects sit at "
         "H3 points; their positions on the slice are ghosts at infinity, in purple.",
         "ds", 7, {{"ds.invincibility", "6"}}, 2, false, tour_script::dodge, 240},
        {"19. The Klein ball",
         "The same dual picture as a Klein ball seen from outside: the honeycomb near the ship inside the ball, the "
         "ghosts at the ideal points in their directions. Straight lines in the ball are the geodesics of H3.",
         "ds", 7, {{"ds.invincibility", "6"}}, 2, true, tour_script::dodge, 240},
    };
    return pages;
}

}  // namespace app

// The rhcalc tile commands: ball, walk, locate, and their errors.
#include <gtest/gtest.h>

#include <sstream>

#include "tiling/calc.h"

using tiling::calculator;

namespace {

std::vector<std::string> fields(const std::string& s)
{
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

}  // namespace

TEST(TilingCalc, BallCountsTilesAtEachDistance)
{
    calculator calc;
    EXPECT_EQ(calc.run("tile ball 0"), "1");
    EXPECT_EQ(calc.run("tile ball 4"), "1 7 21 56 147");
    EXPECT_EQ(calc.run("tile ball 10"), "1 7 21 56 147 385 1008 2639 6909 18088 47355");
}

TEST(TilingCalc, WalksNameTheirLastTile)
{
    calculator calc;
    EXPECT_EQ(calc.run("tile walk"), "0 o");
    EXPECT_EQ(calc.run("tile walk 5"), "1 o.0");  // the first step always crosses edge 0
    EXPECT_EQ(calc.run("tile walk 0 0"), "0 o");
    EXPECT_EQ(calc.run("tile walk 0 3"), "2 o.0.3");
    // Edge 1 of o.0 is the next tile counter-clockwise around the origin's vertex 0, which is
    // the tile across the origin's edge 6; edge 6 of o.0 is the one across its edge 1.
    EXPECT_EQ(calc.run("tile walk 0 1"), "1 o.6");
    EXPECT_EQ(calc.run("tile walk 0 6"), "1 o.1");
    // A different walk to the same tile gives the same token.
    EXPECT_EQ(calc.run("tile walk 0 2 1"), "1 o.6");
    EXPECT_EQ(calc.run("tile walk 0 3 4 3 4 3 4"), "7 o.0.3.4.3.4.3.4");
}

TEST(TilingCalc, LocateFindsTheTileAndThePointInItsFrame)
{
    calculator calc;
    auto f = fields(calc.run("tile locate"));
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(f[0] + " " + f[1], "0 o");
    EXPECT_EQ(std::stod(f[5]), 1);
    // The centre of the tile across edge 1: direction 2 pi / 7 (R12 turns by minus its value),
    // slice distance d / 2.
    f = fields(calc.run("tile locate R12:-0.89759790102565521 L14:0.54527483175350"));
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(f[0] + " " + f[1], "1 o.1");
    EXPECT_NEAR(std::stod(f[2]), 0, 1e-12);
    EXPECT_NEAR(std::stod(f[3]), 0, 1e-12);
    EXPECT_EQ(std::stod(f[4]), 0);
    EXPECT_NEAR(std::stod(f[5]), 1, 1e-12);
    EXPECT_NEAR(std::stod(f[6]), 0, 1e-12);
    // Later along the same tube: same tile, same point, shift grown by the time.
    auto g = fields(calc.run("tile locate M:100 R12:-0.89759790102565521 L14:0.54527483175350"));
    ASSERT_EQ(g.size(), 7u);
    EXPECT_EQ(g[1], "o.1");
    EXPECT_NEAR(std::stod(g[6]), 100, 1e-9);
    // Far out along +y1 (H^2 distance 16), the point small in its tile.
    f = fields(calc.run("tile locate L14:8"));
    ASSERT_EQ(f.size(), 7u);
    EXPECT_GE(std::stoi(f[0]), 10);
    EXPECT_LT(std::stod(f[5]), 1.06);
    // Farther, F(O) itself is only a direction in double precision: refused, not guessed.
    EXPECT_EQ(calc.run("tile locate L14:150").rfind("error: tile locate: F(O) is too far out", 0), 0u);
}

TEST(TilingCalc, BadLinesGiveOneLineErrors)
{
    calculator calc;
    for (const char* line : {"tile", "tile ball", "tile ball 13", "tile ball -1", "tile ball x", "tile ball 2 3",
                             "tile walk 7", "tile walk 1 x", "tile locate L14", "tile locate Q12:1",
                             "tile locate L14:zz", "tile locate L14:1e6", "tile locate R13:1", "tile fly"}) {
        std::string out = calc.run(line);
        EXPECT_EQ(out.rfind("error: ", 0), 0u) << line << " -> " << out;
        EXPECT_EQ(out.find('\n'), std::string::npos);
    }
    EXPECT_TRUE(calculator::handles("tile ball 2"));
    EXPECT_TRUE(calculator::handles("  tile walk"));
    EXPECT_FALSE(calculator::handles("ads point L14:1"));
    EXPECT_FALSE(calculator::handles("tiles"));
}

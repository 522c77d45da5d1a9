// tiling::tessellation::known_neighbour: the const look-up of neighbours already made, which the
// AdS views use to reach tiles without growing the graph.
#include <gtest/gtest.h>

#include <vector>

#include "tiling/explore.h"
#include "tiling/tessellation.h"

using namespace tiling;

namespace {

// Every link known_neighbour reports equals what neighbour, back_edge and level give, and the
// look-ups themselves never make a tile.
TEST(AdsTilingKnown, KnownNeighboursMatchTheGeneratingLookUps)
{
    tessellation tiles;
    ring_sizes(tiles, 4);
    const tessellation& view = tiles;
    std::size_t made = tiles.size();
    int known = 0, unknown = 0;
    std::vector<tessellation::link_info> seen;
    for (tile_id t = 0; t < static_cast<tile_id>(made); ++t)
        for (int e = 0; e < sides; ++e) {
            tessellation::link_info k = view.known_neighbour(t, e);
            seen.push_back(k);
            k.tile >= 0 ? ++known : ++unknown;
        }
    EXPECT_EQ(tiles.size(), made);  // nothing made by the const look-ups
    EXPECT_GT(known, 0);
    EXPECT_GT(unknown, 0);  // the outer ring has edges to tiles not made yet
    std::size_t i = 0;
    for (tile_id t = 0; t < static_cast<tile_id>(made); ++t)
        for (int e = 0; e < sides; ++e, ++i) {
            if (seen[i].tile < 0) continue;
            EXPECT_EQ(seen[i].tile, tiles.neighbour(t, e)) << t << " " << e;
            EXPECT_EQ(seen[i].back, tiles.back_edge(t, e)) << t << " " << e;
            EXPECT_EQ(seen[i].level, tiles.level(t, e)) << t << " " << e;
            EXPECT_EQ(view.known_neighbour(seen[i].tile, seen[i].back).tile, t);
        }
    EXPECT_EQ(tiles.size(), made);  // known links were known: asking again made nothing
}

// An edge that was not known becomes known, with the same answer, once looked up by neighbour; links to
// forgotten tiles are no longer known; bad tiles and edges give nothing.
TEST(AdsTilingKnown, UnknownUntilMadeAndAfterForgetting)
{
    tessellation tiles;
    ring_sizes(tiles, 2);
    const tessellation& view = tiles;
    tile_id outer = -1;
    int edge = -1;
    for (tile_id t = 0; t < static_cast<tile_id>(tiles.size()) && outer < 0; ++t)
        for (int e = 0; e < sides; ++e)
            if (view.known_neighbour(t, e).tile < 0) {
                outer = t;
                edge = e;
                break;
            }
    ASSERT_GE(outer, 0);
    // (The tile across may exist already, not yet linked to `outer`: linking it is generating.)
    tile_id made = tiles.neighbour(outer, edge);
    tessellation::link_info k = view.known_neighbour(outer, edge);
    EXPECT_EQ(k.tile, made);
    EXPECT_EQ(k.back, tiles.back_edge(outer, edge));
    EXPECT_EQ(k.level, tiles.level(outer, edge));

    // Keeping only the origin forgets ring 1 too: the origin's links to it are no longer known.
    tiles.retain({origin_tile});
    int forgotten_links = 0;
    for (int e = 0; e < sides; ++e) {
        tessellation::link_info o = view.known_neighbour(origin_tile, e);
        if (o.tile < 0) ++forgotten_links;
        else EXPECT_TRUE(tiles.alive(o.tile));
    }
    EXPECT_EQ(forgotten_links, sides);
    tile_id again = tiles.neighbour(origin_tile, 3);
    EXPECT_EQ(view.known_neighbour(origin_tile, 3).tile, again);
    EXPECT_LT(view.known_neighbour(-1, 0).tile, 0);
    EXPECT_LT(view.known_neighbour(origin_tile, sides).tile, 0);
    EXPECT_LT(view.known_neighbour(static_cast<tile_id>(tiles.size()) + 1000, 0).tile, 0);
}

}  // namespace

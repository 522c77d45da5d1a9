// tiling::tessellation::known_neighbour: the const look-up of neighbours already made, which the
// AdS views use to reach tiles without growing the graph.
#include <gtest/gtest.h>

#include <string>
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

// A forgotten tile's id is given to the next tile made, which is another tile: a ref taken
// before the retain no longer names it, while refs of kept tiles still do, and the same tile
// made again (same address, same key) is named by a fresh ref. Without the key check the old id
// would silently name the new tile.
TEST(AdsTilingKnown, ARefTellsWhenAForgottenIdNamesAnotherTile)
{
    tessellation tiles;
    walker far;
    for (int k : {0, 3, 3, 3, 3}) far = step(tiles, far, k);
    tile_id kept = tiles.neighbour(origin_tile, 5);
    tessellation::tile_ref far_ref = tiles.ref(far.tile), kept_ref = tiles.ref(kept);
    std::string far_address = tiles.address(far.tile);
    EXPECT_TRUE(tiles.names(far_ref));
    tiles.retain({kept});
    EXPECT_FALSE(tiles.names(far_ref)) << "forgotten";
    EXPECT_TRUE(tiles.names(kept_ref));
    ring_sizes(tiles, 3);  // new tiles take the forgotten ids, lowest first
    ASSERT_TRUE(tiles.alive(far_ref.id)) << "the id was reused";
    EXPECT_NE(tiles.address(far_ref.id), far_address) << "by another tile";
    EXPECT_FALSE(tiles.names(far_ref));
    EXPECT_TRUE(tiles.names(kept_ref));
    // The same tile made again: its address and key, under an id that a fresh ref names.
    walker back;
    for (int k : {0, 3, 3, 3, 3}) back = step(tiles, back, k);
    EXPECT_EQ(tiles.address(back.tile), far_address);
    EXPECT_EQ(tiles.key(back.tile), far_ref.key);
    EXPECT_TRUE(tiles.names(tiles.ref(back.tile)));
    EXPECT_EQ(tiles.names(far_ref), back.tile == far_ref.id);
}

}  // namespace

// The {7,3} tessellation as a lazily grown graph of heptagons, built by exact combinatorial rules.
//
// Tiles are numbered in the order they are generated; which tile is which is decided only by
// the rules below, never by coordinates. Every tile numbers its seven edges 0..6 in the same
// rotational direction (counter-clockwise: from +y1 towards +y2 at the origin tile). Edge 0 of a
// tile other than the origin leads to its parent, one step nearer the origin tile.
//
// The rings of tiles at equal distance n from the origin (n >= 1) are cycles, and each tile in a
// ring has one or two neighbours in ring n-1. With "+" the next edge counter-clockwise:
//
//   edge  one parent (kind A)     two parents (kind B)
//   0     parent                  first parent (the one it hangs from in the tree)
//   1     sibling +               second parent
//   2     child B shared with +   sibling +
//   3     child A                 child B shared with +
//   4     child A                 child A
//   5     child B shared with -   child B shared with -
//   6     sibling -               sibling -
//
// A child B shared with + hangs from this tile (edge 0) and has the + sibling as its second
// parent (edge 1). Ring sizes are 1, 7, 21, 56, ... = 7 F(2n) (F the Fibonacci numbers).
//
// Around every vertex the three tiles X, Y = nb(X, i), Z close up: with j the edge of Y that
// leads back to X, nb(X, i - 1) = nb(Y, j + 1) and nb(X, i + 1) = nb(Y, j - 1) (indices mod 7).
// Every neighbour that is not a new child is found by this rule from a tile one ring nearer the
// origin, so generation terminates and every tile is generated once.
//
// Each directed edge also carries an integer level: the number of holonomy units (see frames.h)
// that the lifted frame of the far tile differs from the near frame times the plain edge
// transform. Levels are 0 on tree edges (child to parent) and fixed around every vertex by
// level(X->Y) + level(Y->Z) + level(Z->X) = -vertex_holonomy for the loop that crosses edges
// i, j + 1, k + 1 (each next edge one after the edge just entered by).
//
// Tiles far from everything that matters can be forgotten (retain): their slots are reused, and
// a forgotten tile met again is made afresh by the same rules, with the same address, key, links
// and levels but possibly another id. Ids are therefore names for the tiles alive now; what must
// outlive a tile is kept under its key.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tiling {

inline constexpr int sides = 7;

using tile_id = std::int32_t;
inline constexpr tile_id origin_tile = 0;

// The product of the plain lifted edge transforms around any vertex, crossing edges i, j + 1,
// k + 1 as above, is M^(vertex_holonomy * pi / 14) (derived in frames.h, checked in the tests).
inline constexpr int vertex_holonomy = 1;

enum class tile_kind : std::uint8_t { origin, one_parent, two_parents };

class tessellation {
public:
    tessellation();
    // Copies are deep (a snapshot of the world, for rewinding replays).
    tessellation(const tessellation& other);
    tessellation& operator=(const tessellation& other);
    tessellation(tessellation&&) = default;
    tessellation& operator=(tessellation&&) = default;

    // The tile across edge e of t (generated if new), the edge of it that leads back to t, and
    // the level of the directed edge t -> neighbour.
    tile_id neighbour(tile_id t, int e);
    int back_edge(tile_id t, int e);
    std::int32_t level(tile_id t, int e);

    // The tile across edge e of t if it is known already (made and linked to t), with the edge
    // of it that leads back to t and the level of t -> it; never generates (tile -1 when the
    // neighbour is not known). For readers that must not grow the graph, such as a view.
    struct link_info {
        tile_id tile = -1;
        int back = -1;
        std::int32_t level = 0;
    };
    link_info known_neighbour(tile_id t, int e) const;

    int distance(tile_id t) const { return at(t).distance; }
    tile_kind kind(tile_id t) const { return at(t).kind; }
    // A token naming the tile by its tree path from the origin ("o", "o.0", "o.0.3", ...): equal
    // exactly for equal tiles, and independent of the order in which tiles were generated.
    std::string address(tile_id t) const;
    // A 64-bit hash of the address, made in O(1) when the tile is made: the splitmix64 mix of
    // the parent's key and the parent's edge towards the tile (the origin's key is fixed). Equal
    // tiles have equal keys in any exploration order and after being forgotten and made again.
    std::uint64_t key(tile_id t) const { return at(t).key; }
    // A name for a tile that outlives forgetting: its id and key. Ids of forgotten tiles are
    // reused, so an id kept across a retain (a replay camera's tile, say) may name another tile
    // later; names(r) tells whether r.id still names the tile r was taken from (alive, same key;
    // keys of different tiles collide with probability 2^-64). The same tile made again under
    // another id is not found by its old ref: look it up again from something kept.
    struct tile_ref {
        tile_id id = -1;
        std::uint64_t key = 0;
    };
    tile_ref ref(tile_id t) const { return {t, key(t)}; }
    bool names(const tile_ref& r) const { return alive(r.id) && key(r.id) == r.key; }
    // The tiles alive now (all tiles ever made, unless some were forgotten).
    std::size_t size() const { return live_; }
    // Whether t names a tile alive now.
    bool alive(tile_id t) const { return t >= 0 && static_cast<std::size_t>(t) < count_ && at(t).distance >= 0; }

    // Forgets every tile but the roots, the origin and the tiles the rules need to make their
    // neighbours again (every tile one ring nearer the origin that a kept tile hangs from, to the
    // origin). Links of kept tiles to forgotten ones are undone; they are remade on demand.
    // Returns the forgotten tiles with their keys; their ids are reused by tiles made later.
    struct forgotten {
        tile_id id;
        std::uint64_t key;
    };
    std::vector<forgotten> retain(const std::vector<tile_id>& roots);
    // Memory per generated tile: fixed, whatever the size of the world.
    static std::size_t bytes_per_tile() { return sizeof(tile); }

private:
    struct tile {
        std::uint64_t key;
        std::array<tile_id, sides> nb;          // -1 while not generated
        std::array<std::int16_t, sides> level;  // level of the edge towards nb (|level| is
                                                // about twice the distance at most)
        std::array<std::uint8_t, sides> back;   // edge of nb that leads back here
        tile_kind kind;
        std::int32_t distance;  // -1: a forgotten slot
    };

    void resolve(tile_id t, int e);
    tile_id new_child(tile_id parent, int e, tile_kind kind);
    void link(tile_id a, int ea, tile_id b, int eb, std::int32_t level_ab);
    void close_before(tile_id x, int i);
    void close_after(tile_id x, int i);

    // Tiles live in fixed blocks so that growing never moves (or copies) the ones made before.
    static constexpr int block_bits = 12;
    tile& at(tile_id t) { return blocks_[t >> block_bits][t & ((1 << block_bits) - 1)]; }
    const tile& at(tile_id t) const { return blocks_[t >> block_bits][t & ((1 << block_bits) - 1)]; }
    tile_id add(const tile& t);

    std::vector<std::unique_ptr<tile[]>> blocks_;
    std::size_t count_ = 0;          // slots used so far
    std::size_t live_ = 0;           // tiles alive
    std::vector<tile_id> free_;      // forgotten slots, reused first
};

// Edge index arithmetic mod 7.
inline int edge_add(int e, int k) { return ((e + k) % sides + sides) % sides; }

}  // namespace tiling

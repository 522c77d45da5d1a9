// Lazy generation of the {7,3} heptagon graph by the ring rules of tessellation.h.
#include "tiling/tessellation.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace tiling {

namespace {

// What an edge of a tile of a given kind leads to (the table in tessellation.h).
enum class role { parent, sibling_plus, sibling_minus, child_a, own_child_b, shared_child_b };

role role_of(tile_kind kind, int e)
{
    if (kind == tile_kind::origin) return role::child_a;
    if (e == 0) return role::parent;
    if (e == 6) return role::sibling_minus;
    if (e == 5) return role::shared_child_b;
    if (kind == tile_kind::one_parent) {
        static constexpr role a[] = {role::parent, role::sibling_plus, role::own_child_b, role::child_a, role::child_a};
        return a[e];
    }
    static constexpr role b[] = {role::parent, role::parent, role::sibling_plus, role::own_child_b, role::child_a};
    return b[e];
}

// splitmix64's finaliser: every input bit spread over the result.
std::uint64_t mix(std::uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

constexpr std::uint64_t origin_key = 0x6f726967696e2e37ull;  // "origin.7"

}  // namespace

tessellation::tessellation()
{
    tile o{};
    o.key = origin_key;
    o.nb.fill(-1);
    o.distance = 0;
    o.kind = tile_kind::origin;
    add(o);
}

tessellation::tessellation(const tessellation& other) : count_(other.count_), live_(other.live_), free_(other.free_)
{
    constexpr std::size_t block = std::size_t{1} << block_bits;
    std::size_t left = count_;  // only the tiles made: the rest of a block is never read
    for (const auto& b : other.blocks_) {
        const std::size_t used = std::min(left, block);
        blocks_.push_back(std::make_unique_for_overwrite<tile[]>(block));
        std::copy(b.get(), b.get() + used, blocks_.back().get());
        left -= used;
    }
}

tessellation& tessellation::operator=(const tessellation& other)
{
    if (this != &other) *this = tessellation(other);
    return *this;
}

tile_id tessellation::add(const tile& t)
{
    ++live_;
    if (!free_.empty()) {
        tile_id id = free_.back();
        free_.pop_back();
        at(id) = t;
        return id;
    }
    std::size_t slot = count_ & ((1u << block_bits) - 1);
    // Not zeroed: a block is about 300 KB, of which a new world uses a few
    // pages, and every slot is written here before it is read.
    if (slot == 0) blocks_.push_back(std::make_unique_for_overwrite<tile[]>(std::size_t{1} << block_bits));
    blocks_.back()[slot] = t;
    return static_cast<tile_id>(count_++);
}

tile_id tessellation::neighbour(tile_id t, int e)
{
    if (at(t).nb[e] < 0) resolve(t, e);
    return at(t).nb[e];
}

int tessellation::back_edge(tile_id t, int e)
{
    neighbour(t, e);
    return at(t).back[e];
}

std::int32_t tessellation::level(tile_id t, int e)
{
    neighbour(t, e);
    return at(t).level[e];
}

tessellation::link_info tessellation::known_neighbour(tile_id t, int e) const
{
    if (!alive(t) || e < 0 || e >= sides) return {};
    const tile& x = at(t);
    if (x.nb[e] < 0) return {};
    return {x.nb[e], x.back[e], x.level[e]};
}

std::string tessellation::address(tile_id t) const
{
    std::vector<int> path;
    while (t != origin_tile) {
        path.push_back(at(t).back[0]);
        t = at(t).nb[0];
    }
    std::string s = "o";
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        s += '.';
        s += static_cast<char>('0' + *it);
    }
    return s;
}

void tessellation::resolve(tile_id t, int e)
{
    tile_kind kind = at(t).kind;
    switch (role_of(kind, e)) {
    case role::parent:
        break;  // parents are linked when a tile is made
    case role::child_a:
        new_child(t, e, tile_kind::one_parent);
        break;
    case role::own_child_b: {
        neighbour(t, e - 1);  // the + sibling, its second parent
        tile_id c = new_child(t, e, tile_kind::two_parents);
        close_after(c, 0);
        break;
    }
    case role::sibling_plus:
        close_after(t, e - 1);
        break;
    case role::sibling_minus:
        close_before(t, 0);
        break;
    case role::shared_child_b:
        close_before(t, 6);
        break;
    }
    assert(at(t).nb[e] >= 0);
}

tile_id tessellation::new_child(tile_id parent, int e, tile_kind kind)
{
    tile c{};
    c.nb.fill(-1);
    c.distance = at(parent).distance + 1;
    c.kind = kind;
    // The child's address is the parent's and the edge e: its key mixes the parent's with e.
    c.key = mix(at(parent).key + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(e + 1));
    tile_id id = add(c);
    link(parent, e, id, 0, 0);
    return id;
}

void tessellation::link(tile_id a, int ea, tile_id b, int eb, std::int32_t level_ab)
{
    tile& ta = at(a);
    tile& tb = at(b);
    if (ta.nb[ea] >= 0 || tb.nb[eb] >= 0) {
        // Already closed from the other side of the vertex: the rules must agree.
        assert(ta.nb[ea] == b && ta.back[ea] == eb && ta.level[ea] == level_ab);
        assert(tb.nb[eb] == a && tb.back[eb] == ea && tb.level[eb] == -level_ab);
        return;
    }
    ta.nb[ea] = b;
    ta.back[ea] = static_cast<std::uint8_t>(eb);
    assert(level_ab > std::numeric_limits<std::int16_t>::min() && level_ab < std::numeric_limits<std::int16_t>::max());
    ta.level[ea] = static_cast<std::int16_t>(level_ab);
    tb.nb[eb] = a;
    tb.back[eb] = static_cast<std::uint8_t>(ea);
    tb.level[eb] = static_cast<std::int16_t>(-level_ab);
}

// nb(X, i-1) = nb(Y, j+1), Y = nb(X, i), j its edge back to X. The loop X -> Y -> Z -> X crosses
// i, j + 1, k + 1 (k = edge of Z back to Y), so level(X->Z) = H + level(X->Y) + level(Y->Z).
void tessellation::close_before(tile_id x, int i)
{
    tile_id y = neighbour(x, i);
    int j = at(x).back[i];
    std::int32_t lxy = at(x).level[i];
    int jn = edge_add(j, 1);
    tile_id z = neighbour(y, jn);
    int k = at(y).back[jn];
    std::int32_t lyz = at(y).level[jn];
    link(x, edge_add(i, -1), z, edge_add(k, 1), vertex_holonomy + lxy + lyz);
}

// nb(X, i+1) = nb(Y, j-1). The loop X -> Z -> Y -> X crosses i + 1, k, j (k = edge of Z back to
// Y), so level(X->Z) = -H + level(X->Y) + level(Y->Z).
void tessellation::close_after(tile_id x, int i)
{
    tile_id y = neighbour(x, i);
    int j = at(x).back[i];
    std::int32_t lxy = at(x).level[i];
    int jp = edge_add(j, -1);
    tile_id z = neighbour(y, jp);
    int k = at(y).back[jp];
    std::int32_t lyz = at(y).level[jp];
    link(x, edge_add(i, 1), z, edge_add(k, -1), -vertex_holonomy + lxy + lyz);
}

std::vector<tessellation::forgotten> tessellation::retain(const std::vector<tile_id>& roots)
{
    // Mark the roots and, down to the origin, every tile a kept tile hangs from: its parent
    // (edge 0) and, for a tile of two parents, the second (edge 1). The rules make every other
    // neighbour again from these, so the kept set stays consistent.
    std::vector<bool> keep(count_, false);
    std::vector<tile_id> todo(roots);
    todo.push_back(origin_tile);
    while (!todo.empty()) {
        tile_id t = todo.back();
        todo.pop_back();
        if (!alive(t) || keep[t]) continue;
        keep[t] = true;
        if (at(t).kind == tile_kind::origin) continue;
        todo.push_back(at(t).nb[0]);
        if (at(t).kind == tile_kind::two_parents) todo.push_back(at(t).nb[1]);
    }
    std::vector<forgotten> gone;
    for (std::size_t i = 0; i < count_; ++i) {
        auto t = static_cast<tile_id>(i);
        if (!alive(t) || keep[i]) continue;
        gone.push_back({t, at(t).key});
        at(t).distance = -1;
        --live_;
    }
    // Every slot below count_ that holds no tile is free; listed highest first, so the lowest is
    // reused first (the list is popped from the back). One pass, not a sort of the list.
    free_.clear();
    for (std::size_t i = count_; i-- > 0;)
        if (!alive(static_cast<tile_id>(i))) free_.push_back(static_cast<tile_id>(i));
    for (std::size_t i = 0; i < count_; ++i) {
        if (!keep[i]) continue;
        tile& k = at(static_cast<tile_id>(i));
        for (tile_id& n : k.nb)
            if (n >= 0 && !keep[n]) n = -1;
    }
    return gone;
}

}  // namespace tiling

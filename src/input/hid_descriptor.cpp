// HID report descriptor parser (HID 1.11, section 6.2.2): short items only,
// global state with push/pop, local usages, input main items.
#include "input/hid_descriptor.h"

#include <array>
#include <cstdio>

namespace input {

namespace {

constexpr std::size_t max_descriptor = 4096;
constexpr std::size_t max_fields = 1024;
constexpr int max_push = 8;
constexpr int max_collections = 16;
constexpr std::uint32_t max_report_bits = 8192;
constexpr std::size_t max_usages = 256;

struct globals {
    std::uint16_t usage_page = 0;
    std::int32_t logical_min = 0;
    std::int32_t logical_max = 0;
    std::uint32_t report_size = 0;
    std::uint32_t report_count = 0;
    std::uint8_t report_id = 0;
};

struct locals {
    std::vector<std::uint32_t> usages;  // page << 16 | usage when the item gave a page
    std::uint32_t usage_min = 0;
    std::uint32_t usage_max = 0;
    bool has_range = false;
    void clear() { *this = locals{}; }
};

struct parser {
    std::span<const std::uint8_t> bytes;
    hid_layout& out;
    std::string& error;
    globals g;
    locals l;
    std::array<globals, max_push> stack{};
    int pushed = 0;
    int depth = 0;
    std::size_t at = 0;  // offset of the current item

    bool fail(const char* what)
    {
        char line[120];
        std::snprintf(line, sizeof line, "HID descriptor: %s at byte %zu", what, at);
        error = line;
        return false;
    }

    // Usage number n of the current main item, extended to page<<16|usage.
    std::uint32_t usage_at(std::uint32_t n) const
    {
        std::uint32_t u = 0;
        if (l.has_range) {
            std::uint32_t span = l.usage_max >= l.usage_min ? l.usage_max - l.usage_min : 0;
            u = l.usage_min + (n < span ? n : span);
        } else if (!l.usages.empty()) {
            u = l.usages[n < l.usages.size() ? n : l.usages.size() - 1];
        }
        if (u <= 0xffff) u |= std::uint32_t{g.usage_page} << 16;
        return u;
    }

    bool input_item(std::uint32_t flags)
    {
        bool constant = flags & 1u, variable = flags & 2u;
        std::uint32_t& bits = out.input_bits[g.report_id];
        if (g.report_size > 32) return fail("report size above 32 bits");
        std::uint64_t total = std::uint64_t{g.report_size} * g.report_count;
        if (bits + total > max_report_bits) return fail("input report longer than 8192 bits");
        if (!constant && variable && g.report_size > 0) {
            for (std::uint32_t i = 0; i < g.report_count; ++i) {
                if (out.inputs.size() >= max_fields) return fail("more than 1024 input fields");
                std::uint32_t u = usage_at(i);
                hid_field f;
                f.report_id = g.report_id;
                f.usage_page = static_cast<std::uint16_t>(u >> 16);
                f.usage = static_cast<std::uint16_t>(u);
                f.bit_offset = bits + i * g.report_size;
                f.bit_size = static_cast<std::uint8_t>(g.report_size);
                f.logical_min = g.logical_min;
                f.logical_max = g.logical_max;
                f.null_state = (flags & 0x40u) != 0;
                out.inputs.push_back(f);
            }
        }
        bits += static_cast<std::uint32_t>(total);
        return true;
    }

    bool main_item(std::uint8_t tag, std::uint32_t data)
    {
        switch (tag) {
        case 0x8:  // Input
            if (!input_item(data)) return false;
            break;
        case 0x9: case 0xB:  // Output, Feature: not read
            break;
        case 0xA:  // Collection
            if (++depth > max_collections) return fail("collections nested deeper than 16");
            if (data == 1 && depth == 1 && g.usage_page == usage_page_desktop) {
                std::uint32_t u = usage_at(0) & 0xffff;
                if (u == usage_gamepad || u == usage_joystick) out.gamepad = true;
            }
            break;
        case 0xC:  // End Collection
            if (depth == 0) return fail("End Collection without Collection");
            --depth;
            break;
        default:
            return fail("unknown main item");
        }
        l.clear();
        return true;
    }

    bool global_item(std::uint8_t tag, std::uint32_t data, std::int32_t sdata)
    {
        switch (tag) {
        case 0x0: g.usage_page = static_cast<std::uint16_t>(data); break;
        case 0x1: g.logical_min = sdata; break;
        case 0x2:
            // Many devices write 255 as the one byte 0xFF; with a non-negative
            // minimum the maximum is read unsigned, as the kernel does.
            g.logical_max = g.logical_min >= 0 && sdata < 0 ? static_cast<std::int32_t>(data & 0x7fffffffu) : sdata;
            break;
        case 0x3: case 0x4: case 0x5: case 0x6: break;  // physical range, unit exponent, unit
        case 0x7: g.report_size = data; break;
        case 0x8:
            if (data == 0 || data > 255) return fail("report ID outside 1..255");
            g.report_id = static_cast<std::uint8_t>(data);
            out.uses_report_ids = true;
            break;
        case 0x9: g.report_count = data; break;
        case 0xA:
            if (pushed >= max_push) return fail("Push nested deeper than 8");
            stack[pushed++] = g;
            break;
        case 0xB:
            if (pushed == 0) return fail("Pop without Push");
            g = stack[--pushed];
            break;
        default:
            return fail("unknown global item");
        }
        if (g.report_count > max_report_bits) return fail("report count above 8192");
        return true;
    }

    bool local_item(std::uint8_t tag, std::uint32_t data, int size)
    {
        // A 4-byte usage carries its own page in the high half.
        std::uint32_t usage = size == 4 ? data : (data & 0xffff);
        switch (tag) {
        case 0x0:
            if (l.usages.size() >= max_usages) return fail("more than 256 usages in one item");
            l.usages.push_back(usage);
            break;
        case 0x1: l.usage_min = usage; l.has_range = true; break;
        case 0x2: l.usage_max = usage; l.has_range = true; break;
        default: break;  // designators, strings, delimiters: not needed
        }
        return true;
    }

    bool run()
    {
        if (bytes.size() > max_descriptor) return fail("descriptor longer than 4096 bytes");
        while (at < bytes.size()) {
            std::uint8_t prefix = bytes[at];
            if (prefix == 0xFE) return fail("long item (not used by gamepads)");
            int size = prefix & 3;
            if (size == 3) size = 4;
            if (bytes.size() - at - 1 < static_cast<std::size_t>(size)) return fail("item runs past the end");
            std::uint32_t data = 0;
            for (int i = 0; i < size; ++i) data |= std::uint32_t{bytes[at + 1 + i]} << (8 * i);
            std::int32_t sdata = static_cast<std::int32_t>(data);
            if (size == 1) sdata = static_cast<std::int8_t>(data);
            if (size == 2) sdata = static_cast<std::int16_t>(data);
            std::uint8_t tag = prefix >> 4;
            bool ok = true;
            switch ((prefix >> 2) & 3) {
            case 0: ok = main_item(tag, data); break;
            case 1: ok = global_item(tag, data, sdata); break;
            case 2: ok = local_item(tag, data, size); break;
            default: ok = fail("reserved item type");
            }
            if (!ok) return false;
            at += 1 + static_cast<std::size_t>(size);
        }
        if (depth != 0) return fail("collection left open at the end");
        if (out.inputs.empty()) return fail("no input fields");
        return true;
    }
};

}  // namespace

bool parse_hid_descriptor(std::span<const std::uint8_t> bytes, hid_layout& out, std::string& error)
{
    out = hid_layout{};
    parser p{bytes, out, error, {}, {}, {}, 0, 0, 0};
    return p.run();
}

bool read_hid_field(std::span<const std::uint8_t> report, const hid_layout& layout, const hid_field& f,
                    std::int32_t& value)
{
    std::size_t skip = layout.uses_report_ids ? 1 : 0;
    std::uint64_t end_bit = std::uint64_t{f.bit_offset} + f.bit_size;
    if (f.bit_size == 0 || f.bit_size > 32 || report.size() < skip || (report.size() - skip) * 8 < end_bit)
        return false;
    std::uint64_t raw = 0;
    for (std::uint32_t i = 0; i < f.bit_size; ++i) {
        std::uint32_t bit = f.bit_offset + i;
        raw |= std::uint64_t{(report[skip + bit / 8] >> (bit % 8)) & 1u} << i;
    }
    // Signed when the logical minimum is negative (HID 1.11, 5.8).
    if (f.logical_min < 0 && f.bit_size < 64 && (raw >> (f.bit_size - 1) & 1u)) raw |= ~std::uint64_t{0} << f.bit_size;
    value = static_cast<std::int32_t>(static_cast<std::int64_t>(raw));
    return true;
}

}  // namespace input

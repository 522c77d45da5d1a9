// HID report descriptors of the gamepads the hidraw tests impersonate.
#include "hid_descriptors.h"

#include <initializer_list>

namespace guest {

namespace {

// Short items: prefix byte (tag, type, size) followed by the little-endian data.
enum : std::uint8_t {
    usage_page = 0x05,
    usage_page16 = 0x06,
    usage = 0x09,
    usage_min = 0x19,
    usage_max = 0x29,
    logical_min = 0x15,
    logical_max = 0x25,
    logical_max16 = 0x26,
    physical_min = 0x35,
    physical_max16 = 0x46,
    unit = 0x65,
    report_size = 0x75,
    report_count = 0x95,
    report_id = 0x85,
    collection = 0xa1,
    end_collection = 0xc0,
    input = 0x81,
    output = 0x91,
    feature = 0xb1,
};
constexpr std::uint8_t data_var_abs = 0x02;
constexpr std::uint8_t data_var_abs_null = 0x42;

void add(std::vector<std::uint8_t>& d, std::initializer_list<std::uint8_t> bytes) {
    d.insert(d.end(), bytes.begin(), bytes.end());
}

// The DualShock 4's feature reports: id, vendor usage, byte count. A vendor usage page
// (0xff00 + page) starts before the entries marked so.
struct feature_report {
    std::uint8_t id, usage, count, page_before_id, page_after_id;
};
constexpr feature_report ds4_features[] = {
    {0x04, 0x23, 0x24, 0, 0}, {0x02, 0x24, 0x24, 0, 0},    {0x08, 0x25, 0x03, 0, 0}, {0x10, 0x26, 0x04, 0, 0},
    {0x11, 0x27, 0x02, 0, 0}, {0x12, 0x21, 0x0f, 0, 0x02}, {0x13, 0x22, 0x16, 0, 0}, {0x14, 0x20, 0x10, 0, 0x05},
    {0x15, 0x21, 0x2c, 0, 0}, {0x80, 0x20, 0x06, 0x80, 0}, {0x81, 0x21, 0x06, 0, 0}, {0x82, 0x22, 0x05, 0, 0},
    {0x83, 0x23, 0x01, 0, 0}, {0x84, 0x24, 0x04, 0, 0},    {0x85, 0x25, 0x06, 0, 0}, {0x86, 0x26, 0x06, 0, 0},
    {0x87, 0x27, 0x23, 0, 0}, {0x88, 0x28, 0x22, 0, 0},    {0x89, 0x29, 0x02, 0, 0}, {0x90, 0x30, 0x05, 0, 0},
    {0x91, 0x31, 0x03, 0, 0}, {0x92, 0x32, 0x03, 0, 0},    {0x93, 0x33, 0x0c, 0, 0}, {0xa0, 0x40, 0x06, 0, 0},
    {0xa1, 0x41, 0x01, 0, 0}, {0xa2, 0x42, 0x01, 0, 0},    {0xa3, 0x43, 0x30, 0, 0}, {0xa4, 0x44, 0x0d, 0, 0},
    {0xa5, 0x45, 0x15, 0, 0}, {0xa6, 0x46, 0x15, 0, 0},    {0xf0, 0x47, 0x3f, 0, 0}, {0xf1, 0x48, 0x3f, 0, 0},
    {0xf2, 0x49, 0x0f, 0, 0}, {0xa7, 0x4a, 0x01, 0, 0},    {0xa8, 0x4b, 0x01, 0, 0}, {0xa9, 0x4c, 0x08, 0, 0},
    {0xaa, 0x4e, 0x01, 0, 0}, {0xab, 0x4f, 0x39, 0, 0},    {0xac, 0x50, 0x39, 0, 0}, {0xad, 0x51, 0x0b, 0, 0},
    {0xae, 0x52, 0x01, 0, 0}, {0xaf, 0x53, 0x02, 0, 0},    {0xb0, 0x54, 0x3f, 0, 0}, {0xb1, 0x55, 0x02, 0, 0},
    {0xb2, 0x56, 0x02, 0, 0}, {0xe0, 0x57, 0x02, 0, 0},    {0xb3, 0x55, 0x3f, 0, 0}, {0xb4, 0x55, 0x3f, 0, 0},
};

}  // namespace

std::vector<std::uint8_t> dualshock4_descriptor() {
    std::vector<std::uint8_t> d;
    add(d, {usage_page, 0x01, usage, 0x05, collection, 0x01, report_id, 0x01});  // gamepad, report 1
    // Sticks: X, Y, Z, Rz as unsigned bytes.
    add(d, {usage, 0x30, usage, 0x31, usage, 0x32, usage, 0x35, logical_min, 0x00, logical_max16, 0xff, 0x00,
            report_size, 0x08, report_count, 0x04, input, data_var_abs});
    // Hat: 0..7 clockwise from north, 8 = centred (null state), 0..315 degrees.
    add(d, {usage, 0x39, logical_min, 0x00, logical_max, 0x07, physical_min, 0x00, physical_max16, 0x3b, 0x01, unit,
            0x14, report_size, 0x04, report_count, 0x01, input, data_var_abs_null, unit, 0x00});
    // Buttons 1..14, one bit each.
    add(d, {usage_page, 0x09, usage_min, 0x01, usage_max, 0x0e, logical_min, 0x00, logical_max, 0x01, report_size,
            0x01, report_count, 0x0e, input, data_var_abs});
    // 6-bit report counter (vendor page).
    add(d, {usage_page16, 0x00, 0xff, usage, 0x20, report_size, 0x06, report_count, 0x01, logical_min, 0x00,
            logical_max, 0x7f, input, data_var_abs});
    // Analog triggers as Rx, Ry.
    add(d, {usage_page, 0x01, usage, 0x33, usage, 0x34, logical_min, 0x00, logical_max16, 0xff, 0x00, report_size,
            0x08, report_count, 0x02, input, data_var_abs});
    // Motion sensors, touchpad, battery: 54 vendor bytes.
    add(d, {usage_page16, 0x00, 0xff, usage, 0x21, report_count, 0x36, input, data_var_abs});
    // Output report 5: rumble and light bar, 31 bytes.
    add(d, {report_id, 0x05, usage, 0x22, report_count, 0x1f, output, data_var_abs});
    for (const auto& f : ds4_features) {
        if (f.page_before_id) add(d, {usage_page16, f.page_before_id, 0xff});
        add(d, {report_id, f.id});
        if (f.page_after_id) add(d, {usage_page16, f.page_after_id, 0xff});
        add(d, {usage, f.usage, report_count, f.count, feature, data_var_abs});
    }
    d.push_back(end_collection);
    return d;
}

std::vector<std::uint8_t> generic_gamepad_descriptor() {
    std::vector<std::uint8_t> d;
    add(d, {usage_page, 0x01, usage, 0x05, collection, 0x01});
    add(d, {usage_page, 0x09, usage_min, 0x01, usage_max, 0x08, logical_min, 0x00, logical_max, 0x01, report_size,
            0x01, report_count, 0x08, input, data_var_abs});
    add(d, {usage_page, 0x01, usage, 0x30, usage, 0x31, logical_min, 0x81, logical_max, 0x7f, report_size, 0x08,
            report_count, 0x02, input, data_var_abs});
    d.push_back(end_collection);
    return d;
}

}  // namespace guest

// A gpio-sim chip made through configfs: named lines whose input level the test sets by
// writing "pull-up"/"pull-down" to sysfs, as a button wired to the pin would.
#pragma once

#include <string>
#include <vector>

namespace guest {

class gpio_sim_chip {
public:
    // Makes chip NAME with one bank labelled `label`, lines named in order; false with why.
    bool create(const std::string& name, const std::string& label, const std::vector<std::string>& lines,
                std::string& why);
    ~gpio_sim_chip();

    const std::string& device_path() const { return dev_path_; }  // /dev/gpiochipN
    // Drives line `offset` high (pull-up) or low (pull-down) from outside.
    bool pull(int offset, bool high);
    // What an output line is driven to by its user: 0, 1, or -1 on error.
    int driven_value(int offset);

private:
    std::string sim_file(int offset, const char* what) const;
    // The lines' open `pull` files: a bounce burst is many writes in a row, and under TCG an
    // open and close per write would make the burst longer than a debounce time.
    std::vector<int> pull_fds_;

    std::string config_;    // /sys/kernel/config/gpio-sim/NAME
    std::string sysfs_;     // /sys/devices/platform/gpio-sim.N/gpiochipM
    std::string dev_path_;
    int lines_ = 0;
};

}  // namespace guest

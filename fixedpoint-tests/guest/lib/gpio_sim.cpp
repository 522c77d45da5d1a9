// A gpio-sim chip made through configfs.
#include "gpio_sim.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

#include "report.h"
#include "sysfs.h"

namespace guest {

bool gpio_sim_chip::create(const std::string& name, const std::string& label, const std::vector<std::string>& lines,
                           std::string& why) {
    config_ = "/sys/kernel/config/gpio-sim/" + name;
    const std::string bank = config_ + "/bank0";
    if (mkdir(config_.c_str(), 0755) != 0 || mkdir(bank.c_str(), 0755) != 0)
        return why = errno_text("mkdir " + bank), false;
    lines_ = static_cast<int>(lines.size());
    bool ok = write_file(bank + "/num_lines", std::to_string(lines.size())) && write_file(bank + "/label", label);
    for (std::size_t i = 0; ok && i < lines.size(); ++i) {
        const std::string line = bank + "/line" + std::to_string(i);
        ok = mkdir(line.c_str(), 0755) == 0 && write_file(line + "/name", lines[i]);
    }
    if (!ok || !write_file(config_ + "/live", "1")) return why = errno_text("configuring " + config_), false;
    const std::string dev = read_line(config_ + "/dev_name"), chip = read_line(bank + "/chip_name");
    if (dev.empty() || chip.empty()) return why = "no dev_name/chip_name after going live", false;
    sysfs_ = "/sys/devices/platform/" + dev + "/" + chip;
    dev_path_ = "/dev/" + chip;
    for (int tries = 0; tries < 300 && access(dev_path_.c_str(), R_OK) != 0; ++tries) usleep(10000);
    if (access(dev_path_.c_str(), R_OK) != 0) return why = dev_path_ + " did not appear", false;
    return true;
}

gpio_sim_chip::~gpio_sim_chip() {
    for (int fd : pull_fds_)
        if (fd >= 0) close(fd);
    if (config_.empty()) return;
    write_file(config_ + "/live", "0");
    for (int i = 0; i < lines_; ++i) rmdir((config_ + "/bank0/line" + std::to_string(i)).c_str());
    rmdir((config_ + "/bank0").c_str());
    rmdir(config_.c_str());
}

std::string gpio_sim_chip::sim_file(int offset, const char* what) const {
    return sysfs_ + "/sim_gpio" + std::to_string(offset) + "/" + what;
}

bool gpio_sim_chip::pull(int offset, bool high) {
    if (offset < 0) return false;
    if (pull_fds_.size() <= static_cast<std::size_t>(offset)) pull_fds_.resize(static_cast<std::size_t>(offset) + 1, -1);
    int& fd = pull_fds_[static_cast<std::size_t>(offset)];
    if (fd < 0) fd = open(sim_file(offset, "pull").c_str(), O_WRONLY | O_CLOEXEC);
    const char* text = high ? "pull-up" : "pull-down";
    const auto size = static_cast<ssize_t>(std::strlen(text));
    return fd >= 0 && pwrite(fd, text, static_cast<std::size_t>(size), 0) == size;
}

int gpio_sim_chip::driven_value(int offset) {
    const std::string v = read_line(sim_file(offset, "value"));
    return v == "1" ? 1 : v == "0" ? 0 : -1;
}

}  // namespace guest

// The virtual terminal around a graphics test.
#include "console.h"

#include <fcntl.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "report.h"

namespace guest {

int vt_mode(int fd) {
    int mode = -1;
    if (ioctl(fd, KDGETMODE, &mode) != 0) return -1;
    return mode;
}

graphics_mode::graphics_mode() {
    fd_ = open(test_vt, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) {
        error_ = errno_text(test_vt);
        return;
    }
    if (ioctl(fd_, KDSETMODE, KD_GRAPHICS) != 0) {
        error_ = errno_text("KDSETMODE KD_GRAPHICS");
        return;
    }
    active_ = vt_mode(fd_) == KD_GRAPHICS;
    if (!active_) error_ = "KDGETMODE does not report KD_GRAPHICS";
}

graphics_mode::~graphics_mode() {
    if (fd_ < 0) return;
    ioctl(fd_, KDSETMODE, KD_TEXT);
    close(fd_);
}

}  // namespace guest

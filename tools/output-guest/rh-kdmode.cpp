// rh-kdmode: prints the KD mode and keyboard mode of a VT as "kd=0 kb=3",
// for checks that a console was given back (tools/output-guest/checks).
#include <fcntl.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>

int main(int argc, char** argv)
{
    const char* device = argc > 1 ? argv[1] : "/dev/tty1";
    int fd = open(device, O_RDWR | O_NOCTTY);
    int kd = -1, kb = -1;
    if (fd < 0 || ioctl(fd, KDGETMODE, &kd) != 0 || ioctl(fd, KDGKBMODE, &kb) != 0) {
        std::printf("kd=? kb=? (%s is no virtual console)\n", device);
        return 1;
    }
    close(fd);
    std::printf("kd=%d kb=%d\n", kd, kb);
    return 0;
}

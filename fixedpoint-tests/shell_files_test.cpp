// The Linux file store (platform/files.cpp) in a temporary directory:
// whole-file reads, missing versus unreadable files, atomic replacement,
// nested directories, rename, and errors that name the path.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "host/files.h"

namespace {

struct temp_dir {
    temp_dir()
    {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/relhell-files-XXXXXX";
        path = mkdtemp(pattern.data()) ? pattern : std::string();
    }
    ~temp_dir()
    {
        if (!path.empty() && std::system(("rm -rf '" + path + "'").c_str()) != 0) std::abort();
    }
    std::string path;
};

TEST(ShellFiles, WriteReadReplaceAndRename)
{
    temp_dir dir;
    ASSERT_FALSE(dir.path.empty());
    host::file_store& f = host::system_files();
    std::string file = dir.path + "/a/b/c/table";
    EXPECT_EQ(f.make_dirs(dir.path + "/a/b/c"), "");
    EXPECT_EQ(f.make_dirs(dir.path + "/a/b/c"), "");  // already there
    std::string big(200000, 'x');
    big[12345] = '\0';  // binary data survives
    EXPECT_EQ(f.write_atomic(file, big), "");
    host::read_result r = f.read(file);
    ASSERT_EQ(r.status, host::read_status::ok);
    EXPECT_EQ(r.data, big);
    EXPECT_EQ(f.write_atomic(file, "new"), "");
    EXPECT_EQ(f.read(file).data, "new");
    EXPECT_FALSE(f.exists(file + ".tmp." + std::to_string(getpid())));  // the temporary is gone
    EXPECT_EQ(f.rename(file, file + ".bad-1"), "");
    EXPECT_FALSE(f.exists(file));
    EXPECT_TRUE(f.exists(file + ".bad-1"));
}

TEST(ShellFiles, MissingAndFailedReadsAreTold)
{
    temp_dir dir;
    host::file_store& f = host::system_files();
    host::read_result missing = f.read(dir.path + "/nothing");
    EXPECT_EQ(missing.status, host::read_status::missing);
    EXPECT_EQ(missing.error, dir.path + "/nothing: open: No such file or directory");
    host::read_result directory = f.read(dir.path);  // opening works, reading a directory fails
    EXPECT_EQ(directory.status, host::read_status::failed);
    EXPECT_EQ(directory.error.rfind(dir.path + ": read: ", 0), 0u);
}

TEST(ShellFiles, WriteErrorsNameThePath)
{
    temp_dir dir;
    host::file_store& f = host::system_files();
    std::string plain = dir.path + "/plain";
    ASSERT_EQ(f.write_atomic(plain, "x"), "");
    EXPECT_EQ(f.make_dirs(plain), plain + ": not a directory");
    std::string inside = plain + "/table";
    EXPECT_EQ(f.write_atomic(inside, "x").rfind(inside + ".tmp.", 0), 0u);  // cannot create under a file
    EXPECT_EQ(f.rename(dir.path + "/none", dir.path + "/other").rfind(dir.path + "/none: rename: ", 0), 0u);
}

}  // namespace

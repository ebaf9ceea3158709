// Crash-safe writes (core/atomic_file.h): the destination always holds the old complete file or
// the new complete file, also when the writing process is killed with SIGKILL at any moment,
// when the disk fills up, or when the writer fails.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;
using test::folder_listing;

int count_temp_files(const std::string& dir, const std::string& file) {
  int n = 0;
  for (const std::string& name : folder_listing(dir))
    if (name.rfind("." + file + ".sktmp-", 0) == 0) ++n;
  return n;
}

unsigned permissions(const std::string& path) {
  struct stat s {};
  EXPECT_EQ(::stat(path.c_str(), &s), 0) << path;
  return s.st_mode & 07777;
}

// A self-checking file: header with version and size, payload derived from the version, trailer.
std::string versioned_content(int version, size_t payload_size) {
  std::string text = "sculptkit-atomic version " + std::to_string(version) + " size " +
                     std::to_string(payload_size) + "\n";
  const size_t header = text.size();
  text.resize(header + payload_size);
  for (size_t i = 0; i < payload_size; ++i)
    text[header + i] = static_cast<char>('a' + (i * 7 + static_cast<size_t>(version)) % 26);
  return text + "\nend of version " + std::to_string(version) + "\n";
}

// Version number of a complete versioned file, or -1 when the bytes are not one.
int complete_version(const std::string& bytes) {
  int version = -1;
  size_t payload = 0;
  if (std::sscanf(bytes.c_str(), "sculptkit-atomic version %d size %zu", &version, &payload) != 2)
    return -1;
  return bytes == versioned_content(version, payload) ? version : -1;
}

TEST(AtomicFile, CreatesAndReplacesWithFullContent) {
  const std::string dir = test::make_temp_dir("atomic-basic");
  const std::string path = dir + "/out.bin";
  write_file_atomic(path, std::string("first"));
  EXPECT_EQ(read_file_bytes(path), "first");
  EXPECT_EQ(permissions(path), 0644u);
  write_file_atomic(path, [](std::ostream& out) { out << "second, longer content"; });
  EXPECT_EQ(read_file_bytes(path), "second, longer content");
  EXPECT_EQ(folder_listing(dir), std::set<std::string>{"out.bin"});
  write_file_atomic(path, std::string());
  EXPECT_EQ(read_file_bytes(path), "");
}

TEST(AtomicFile, PiecesAreWrittenOneAfterAnother) {
  const std::string dir = test::make_temp_dir("atomic-pieces");
  const std::string path = dir + "/out.bin";
  write_file_atomic(path, std::string("old"));
  const std::string big(1 << 20, 'x');
  const std::vector<std::string_view> pieces = {"head", "", big, std::string_view("\0\0", 2)};
  write_file_atomic(path, pieces);
  EXPECT_EQ(read_file_bytes(path), "head" + big + std::string(2, '\0'));
  EXPECT_EQ(folder_listing(dir), std::set<std::string>{"out.bin"});
  EXPECT_THROW(write_file_atomic(dir + "/missing/out.bin", pieces), Error);
}

TEST(AtomicFile, ReplacingKeepsThePermissions) {
  const std::string dir = test::make_temp_dir("atomic-mode");
  const std::string path = dir + "/private.txt";
  write_file_atomic(path, std::string("secret"));
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  write_file_atomic(path, std::string("new secret"));
  EXPECT_EQ(permissions(path), 0600u);
}

TEST(AtomicFile, FailingWriterLeavesTheOldFileAndNoTemporary) {
  const std::string dir = test::make_temp_dir("atomic-writer-throws");
  const std::string path = dir + "/keep.txt";
  write_file_atomic(path, std::string("old"));
  EXPECT_THROW(write_file_atomic(path,
                                 [](std::ostream& out) {
                                   out << "half";
                                   throw std::runtime_error("formatter failed");
                                 }),
               std::runtime_error);
  EXPECT_EQ(read_file_bytes(path), "old");
  EXPECT_EQ(folder_listing(dir), std::set<std::string>{"keep.txt"});
}

TEST(AtomicFile, ErrorsNameTheDestination) {
  const std::string dir = test::make_temp_dir("atomic-errors");
  const std::string missing_folder = dir + "/no/such/folder/out.txt";
  try {
    write_file_atomic(missing_folder, std::string("x"));
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), missing_folder);
  }
  // Destination is a folder: rename fails, the temporary is removed, the folder is untouched.
  const std::string folder = dir + "/a_folder";
  fs::create_directories(folder + "/inside");
  try {
    write_file_atomic(folder, std::string("x"));
    ADD_FAILURE() << "replaced a folder";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), folder);
  }
  EXPECT_TRUE(fs::is_directory(folder + "/inside"));
  EXPECT_EQ(folder_listing(dir), std::set<std::string>{"a_folder"});
  try {
    read_file_bytes(dir + "/absent.txt");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), dir + "/absent.txt");
  }
  EXPECT_THROW(read_file_bytes(folder), Error);
}

// Disk full (simulated with RLIMIT_FSIZE in a child process): the write fails with an error, the
// old file is intact and the temporary is gone.
TEST(AtomicFile, DiskFullLeavesTheOldFile) {
  const std::string dir = test::make_temp_dir("atomic-full");
  const std::string path = dir + "/big.bin";
  const std::string old_content = versioned_content(1, 1000);
  write_file_atomic(path, old_content);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // get EFBIG from write() instead of being killed
    const rlimit limit{256 * 1024, 256 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomic(path, versioned_content(2, 4 << 20));
      ::_exit(0);  // not expected: the limit should have stopped it
    } catch (const Error& e) {
      ::_exit(std::string(e.what()).rfind(path, 0) == 0 ? 7 : 8);
    } catch (...) {
      ::_exit(9);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7) << "7 = sk::Error naming the file";
  EXPECT_EQ(read_file_bytes(path), old_content);
  EXPECT_EQ(folder_listing(dir), std::set<std::string>{"big.bin"});
}

// The child rewrites `path` with ever newer versions until it is killed.
[[noreturn]] void rewrite_forever(const std::string& path, int first_version, size_t size) {
  for (int version = first_version;; ++version) write_file_atomic(path, versioned_content(version, size));
}

// SIGKILL at random moments of a loop of 2 MB atomic writes: every time, the path holds one
// complete version, never older than the last one seen. Kills that land mid-write leave a hidden
// temporary next to the file, which proves the interesting moments were hit; the next write
// (the next child, and finally this process) removes it, so none is left to trip over.
TEST(AtomicFile, SigkillDuringWritesNeverLeavesAPartialFile) {
  const std::string dir = test::make_temp_dir("atomic-sigkill");
  const std::string path = dir + "/large.bin";
  const size_t size = 2 << 20;
  write_file_atomic(path, versioned_content(0, size));

  // One write's duration sets the range of kill delays.
  const auto start = std::chrono::steady_clock::now();
  write_file_atomic(path, versioned_content(1, size));
  const auto one_write = std::chrono::steady_clock::now() - start;
  const int max_delay_us = static_cast<int>(
      std::clamp<long long>(std::chrono::duration_cast<std::chrono::microseconds>(one_write).count() * 3,
                            2000, 400000));

  std::mt19937 random(7);
  int last_version = 1, version_changes = 0, mid_write_kills = 0;
  const int kills = 40;
  for (int k = 0; k < kills; ++k) {
    const int first = last_version + 1;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) rewrite_forever(path, first, size);
    std::this_thread::sleep_for(std::chrono::microseconds(random() % max_delay_us));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child ended on its own";
    const int version = complete_version(read_file_bytes(path));
    ASSERT_GE(version, 0) << "kill " << k << ": the path holds a partial or mixed file";
    ASSERT_GE(version, last_version) << "kill " << k << ": an older version came back";
    if (version != last_version) ++version_changes;
    last_version = version;
    const int temps = count_temp_files(dir, "large.bin");
    ASSERT_LE(temps, 1) << "kill " << k << ": an earlier killed write's temporary file is still there";
    mid_write_kills += temps;
  }
  EXPECT_GT(version_changes, 0) << "no kill happened after a completed write";
  EXPECT_GT(mid_write_kills, 0) << "no kill happened in the middle of a write";
  write_file_atomic(path, versioned_content(last_version + 1, size));
  EXPECT_EQ(count_temp_files(dir, "large.bin"), 0);
  EXPECT_EQ(complete_version(read_file_bytes(path)), last_version + 1);
}

// A temporary of a process that still runs is never touched (it may be about to rename), nor a
// hidden file that only looks similar.
TEST(AtomicFile, StaleTemporariesOfLiveWritersAndOtherFilesStay) {
  const std::string dir = test::make_temp_dir("atomic-stale");
  const std::string live = dir + "/.out.bin.sktmp-" + std::to_string(::getppid()) + "-abcdef";
  const std::string other = dir + "/.out.bin.sktmp-notapid";
  const std::string other_file = dir + "/.other.bin.sktmp-999999999-abcdef";
  for (const std::string& p : {live, other, other_file}) std::ofstream(p) << "x";
  write_file_atomic(dir + "/out.bin", std::string("new"));
  for (const std::string& p : {live, other, other_file}) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_EQ(read_file_bytes(dir + "/out.bin"), "new");
}

// Runs sculptkit-cli with the arguments, killing it with SIGKILL after `delay` (or letting it
// finish when the delay is negative). Returns the wait status.
int run_cli_killed_after(const std::vector<std::string>& arguments,
                         std::chrono::microseconds delay) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    std::string cli = SK_CLI_PATH;
    argv.push_back(cli.data());
    std::vector<std::string> copies = arguments;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  if (delay.count() >= 0) {
    std::this_thread::sleep_for(delay);
    ::kill(child, SIGKILL);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

// The real CLI writing two ~1 MB glTF files (make-sample), killed at random moments while the
// output alternates between two different characters: each file is always byte-identical to one
// of the two complete versions.
TEST(AtomicFile, SigkilledCliLeavesOldOrNewCompleteOutputs) {
  const std::string dir = test::make_temp_dir("atomic-cli");
  const std::vector<std::string> rings = {"120", "121"};
  std::vector<std::string> reference_arm, reference_target;
  std::chrono::microseconds full_run{0};
  for (const std::string& r : rings) {
    const std::string ref = dir + "/ref" + r;
    const auto start = std::chrono::steady_clock::now();
    const int status = run_cli_killed_after({"make-sample", "--out-dir", ref, "--rings", r},
                                            std::chrono::microseconds(-1));
    full_run = std::max(full_run, std::chrono::duration_cast<std::chrono::microseconds>(
                                      std::chrono::steady_clock::now() - start));
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "make-sample failed";
    reference_arm.push_back(read_file_bytes(ref + "/sample_arm.glb"));
    reference_target.push_back(read_file_bytes(ref + "/sample_arm_target.glb"));
  }
  ASSERT_NE(reference_arm[0], reference_arm[1]);
  const std::string out = dir + "/out";
  fs::create_directories(out);
  fs::copy_file(dir + "/ref120/sample_arm.glb", out + "/sample_arm.glb");
  fs::copy_file(dir + "/ref120/sample_arm_target.glb", out + "/sample_arm_target.glb");

  std::mt19937 random(11);
  std::set<std::string> seen;
  for (int k = 0; k < 16; ++k) {
    // The files are written at the end of a run: kill between half and 1.2× a full run's time,
    // and let every fourth run finish so the output does get replaced.
    const auto delay = k % 4 == 3 ? std::chrono::microseconds(-1)
                                  : std::chrono::microseconds(full_run.count() / 2 +
                                                              random() % (full_run.count() * 7 / 10 + 1));
    const int status =
        run_cli_killed_after({"make-sample", "--out-dir", out, "--rings", rings[k % 2]}, delay);
    (void)status;  // killed or finished: both must leave complete files
    const std::string arm = read_file_bytes(out + "/sample_arm.glb");
    const std::string target = read_file_bytes(out + "/sample_arm_target.glb");
    ASSERT_TRUE(arm == reference_arm[0] || arm == reference_arm[1]) << "kill " << k;
    ASSERT_TRUE(target == reference_target[0] || target == reference_target[1]) << "kill " << k;
    seen.insert(arm);
  }
  EXPECT_EQ(seen.size(), 2u) << "the output was never replaced";
}

}  // namespace
}  // namespace sk

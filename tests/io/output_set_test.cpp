// io::OutputSet and io::CheckOutputTarget (docs/architecture.md "Outputs"): staged files appear only at Commit,
// all of them; an OutputSet destroyed without Commit leaves the previous outputs byte-identical and nothing new; a
// Commit that cannot move a file refuses before it changes anything (a wrong kind of destination) or undoes what it
// had moved (a failed rename); the probe of a target leaves nothing behind; non-regular files are never replaced.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::IoError;
using uuvsmc::io::CheckOutputTarget;
using uuvsmc::io::OutputKind;
using uuvsmc::io::OutputSet;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ScratchDir;

/// Every entry below dir (hidden ones too): relative path → content of a regular file, or a marker.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    s[rel] = e.is_directory() ? "<directory>" : e.is_regular_file() ? "file:" + ReadAll(e.path()) : "<other>";
  }
  return s;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace

BOOST_AUTO_TEST_SUITE(io_output_set)

BOOST_AUTO_TEST_CASE(a_new_directory_appears_whole_at_commit) {
  ScratchDir dir("io_set_new");
  const fs::path target = dir.path() / "a" / "b" / "out";
  {
    OutputSet set(target, OutputKind::kDirectory);
    set.Add("x.txt", "x1\n");
    set.Add(fs::path("sub") / "y.txt", "y1\n");
    BOOST_TEST(!fs::exists(target));  // staged beside it, not there yet
    set.Commit();
  }
  BOOST_TEST(ReadAll(target / "x.txt") == "x1\n");
  BOOST_TEST(ReadAll(target / "sub" / "y.txt") == "y1\n");
  BOOST_TEST(CountEntries(dir.path()) == 6);  // a, a/b, out, out/x.txt, out/sub, out/sub/y.txt: no staging left
}

BOOST_AUTO_TEST_CASE(a_target_written_with_a_trailing_separator_is_the_same_directory) {
  ScratchDir dir("io_set_slash");
  CheckOutputTarget(dir.path().string() + "/a/out/", OutputKind::kDirectory, "--out");
  BOOST_TEST(CountEntries(dir.path()) == 0);
  for (const char* text : {"first\n", "second\n"}) {  // new, then existing
    OutputSet set(dir.path().string() + "/a/out/", OutputKind::kDirectory);
    set.Add("x.txt", text);
    set.Commit();
    BOOST_TEST(ReadAll(dir.path() / "a" / "out" / "x.txt") == text);
    BOOST_TEST(CountEntries(dir.path()) == 3);  // a, a/out, a/out/x.txt
  }
}

BOOST_AUTO_TEST_CASE(without_commit_nothing_is_left_not_even_the_parents) {
  ScratchDir dir("io_set_discard_new");
  {
    OutputSet set(dir.path() / "a" / "b" / "out", OutputKind::kDirectory);
    set.Add("x.txt", "x1\n");
    BOOST_TEST(CountEntries(dir.path()) > 0);  // staged
  }
  BOOST_TEST(CountEntries(dir.path()) == 0);
}

BOOST_AUTO_TEST_CASE(into_an_existing_directory_old_files_are_kept_until_commit) {
  ScratchDir dir("io_set_existing");
  const fs::path target = dir.path() / "out";
  fs::create_directory(target);
  Write(target / "x.txt", "old x\n");
  Write(target / "keep.txt", "the user's\n");
  const auto before = Snapshot(dir.path());
  {
    OutputSet set(target, OutputKind::kDirectory);
    set.Add("x.txt", "new x\n");
    set.Add("y.txt", "new y\n");
    BOOST_TEST(ReadAll(target / "x.txt") == "old x\n");
  }  // destroyed without Commit
  BOOST_TEST((Snapshot(dir.path()) == before));
  {
    OutputSet set(target, OutputKind::kDirectory);
    set.Add("x.txt", "new x\n");
    set.Add("y.txt", "new y\n");
    set.Commit();
  }
  const auto after = Snapshot(dir.path());
  BOOST_TEST(after.size() == 4u);  // out, out/x.txt, out/y.txt, out/keep.txt
  BOOST_TEST(after.at("out/x.txt") == "file:new x\n");
  BOOST_TEST(after.at("out/y.txt") == "file:new y\n");
  BOOST_TEST(after.at("out/keep.txt") == "file:the user's\n");
}

BOOST_AUTO_TEST_CASE(a_destination_of_the_wrong_kind_is_refused_before_anything_moves) {
  ScratchDir dir("io_set_wrong_kind");
  const fs::path target = dir.path() / "out";
  fs::create_directory(target);
  Write(target / "a.txt", "old a\n");
  Write(target / "sub", "a file where a folder goes\n");
  fs::create_directory(target / "c.txt");  // a directory where a file goes
  const auto before = Snapshot(dir.path());
  for (const char* second : {"sub/b.txt", "c.txt"}) {
    OutputSet set(target, OutputKind::kDirectory);
    set.Add("a.txt", "new a\n");
    set.Add(second, "new\n");
    try {
      set.Commit();
      BOOST_FAIL("no IoError for " << second);
    } catch (const IoError& e) {
      BOOST_TEST(e.path() == (target / second).string());
      BOOST_TEST(e.reason() == (std::string(second) == "c.txt" ? "Is a directory" : "Not a directory"));
    }
    BOOST_TEST(ReadAll(target / "a.txt") == "old a\n");  // the first file was not moved
  }
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_failed_rename_puts_back_what_was_moved) {
  // target/sub is a symbolic link to a folder on another file system (/dev/shm, a tmpfs): it passes the checks
  // (a directory), and the rename into it fails with EXDEV after a.txt (replacing an old file) and new.txt (new)
  // were moved. Both are undone: a.txt is the old one again, new.txt is gone, nothing is left in the other folder.
  ScratchDir dir("io_set_undo");
  const fs::path other = fs::path("/dev/shm") / ("uuvsmc_test_undo_" + std::to_string(::getpid()));
  struct stat here{};
  struct stat there{};
  BOOST_REQUIRE(::stat(dir.path().c_str(), &here) == 0);
  BOOST_REQUIRE_MESSAGE(::stat("/dev/shm", &there) == 0 && here.st_dev != there.st_dev,
                        "needs /dev/shm on another file system than " << dir.path());
  fs::remove_all(other);
  fs::create_directory(other);
  const fs::path target = dir.path() / "out";
  fs::create_directory(target);
  Write(target / "a.txt", "old a\n");
  fs::create_directory_symlink(other, target / "sub");
  const auto before = Snapshot(dir.path());
  {
    OutputSet set(target, OutputKind::kDirectory);
    set.Add("a.txt", "new a\n");
    set.Add("new.txt", "new\n");
    set.Add(fs::path("sub") / "b.txt", "b\n");
    try {
      set.Commit();
      BOOST_FAIL("no IoError");
    } catch (const IoError& e) {
      BOOST_TEST(e.path() == (target / "sub" / "b.txt").string());
      BOOST_TEST(e.reason() == "Invalid cross-device link");
    }
  }
  BOOST_TEST((Snapshot(dir.path()) == before));
  BOOST_TEST(ReadAll(target / "a.txt") == "old a\n");
  BOOST_TEST(!fs::exists(target / "new.txt"));
  BOOST_TEST(fs::is_empty(other));
  fs::remove_all(other);
}

BOOST_AUTO_TEST_CASE(a_file_target_is_replaced_whole_and_the_relative_path_must_fit_the_kind) {
  ScratchDir dir("io_set_file");
  const fs::path target = dir.path() / "g.yaml";
  Write(target, "old\n");
  {
    OutputSet set(target, OutputKind::kFile);
    BOOST_CHECK_THROW(set.Add("g.yaml", "x"), std::invalid_argument);
    set.Add({}, "new\n");
    BOOST_TEST(ReadAll(target) == "old\n");
    set.Commit();
  }
  BOOST_TEST(ReadAll(target) == "new\n");
  BOOST_TEST(CountEntries(dir.path()) == 1);
  OutputSet set(dir.path() / "out", OutputKind::kDirectory);
  BOOST_CHECK_THROW(set.Add({}, "x"), std::invalid_argument);
  BOOST_CHECK_THROW(set.Add(fs::path("..") / "x", "x"), std::invalid_argument);
  BOOST_CHECK_THROW(set.Add("/etc/x", "x"), std::invalid_argument);
  set.Add("x", "x");
  BOOST_CHECK_THROW(set.Add("x", "again"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_probe_of_a_missing_target_creates_and_removes_it) {
  ScratchDir dir("io_check_missing");
  CheckOutputTarget(dir.path() / "a" / "b" / "out", OutputKind::kDirectory, "--out");
  CheckOutputTarget(dir.path() / "g.yaml", OutputKind::kFile, "--out");
  BOOST_TEST(CountEntries(dir.path()) == 0);
  fs::create_directory(dir.path() / "out");
  Write(dir.path() / "out" / "trajectory.csv", "old\n");
  const auto before = Snapshot(dir.path());
  CheckOutputTarget(dir.path() / "out", OutputKind::kDirectory, "--out", {"trajectory.csv", "metrics.json"});
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(targets_of_the_wrong_kind_are_bad_input_naming_the_field) {
  ScratchDir dir("io_check_kinds");
  const fs::path fifo = dir.path() / "fifo";
  BOOST_REQUIRE(::mkfifo(fifo.c_str(), 0666) == 0);
  const fs::path node = dir.path() / "null";
  BOOST_REQUIRE_MESSAGE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0, "mknod needs root");
  Write(dir.path() / "file", "x");
  const auto message = [](const fs::path& target, OutputKind kind) -> std::string {
    try {
      CheckOutputTarget(target, kind, "--out");
    } catch (const uuvsmc::InputError& e) {
      BOOST_TEST(e.field() == "--out");
      BOOST_TEST(e.value() == target.string());
      return e.allowed();
    }
    return "no InputError";
  };
  BOOST_TEST(message(fifo, OutputKind::kFile) == "a regular file (it is a FIFO, which is never replaced)");
  BOOST_TEST(message(node, OutputKind::kFile) == "a regular file (it is a character device, which is never replaced)");
  BOOST_TEST(message(dir.path(), OutputKind::kFile) == "a file name (it is a directory)");
  BOOST_TEST(message(dir.path() / "file", OutputKind::kDirectory) == "a directory (it is a regular file)");
  BOOST_TEST(message(node, OutputKind::kDirectory) == "a directory (it is a character device)");
  BOOST_TEST(message(dir.path() / "file" / "g.yaml", OutputKind::kFile) == "a file name in an existing directory");
  try {
    CheckOutputTarget(dir.path() / "file" / "out", OutputKind::kDirectory, "--out");
    BOOST_FAIL("no IoError");
  } catch (const IoError& e) {
    BOOST_TEST(e.path() == (dir.path() / "file" / "out").string());
    BOOST_TEST(e.operation() == "create directory");
    BOOST_TEST(e.reason() == "Not a directory");
  }
  BOOST_TEST(CountEntries(dir.path()) == 3);
}

BOOST_AUTO_TEST_CASE(the_atomic_writer_never_replaces_a_device_node) {
  ScratchDir dir("io_write_node");
  const fs::path node = dir.path() / "null";
  BOOST_REQUIRE_MESSAGE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0, "mknod needs root");
  try {
    uuvsmc::io::WriteFileAtomically(node, "content\n");
    BOOST_FAIL("no IoError");
  } catch (const IoError& e) {
    BOOST_TEST(e.path() == node.string());
    BOOST_TEST(e.reason() == "not a regular file (a character device, never replaced)");
  }
  struct stat st{};
  BOOST_REQUIRE(::lstat(node.c_str(), &st) == 0);
  BOOST_TEST(S_ISCHR(st.st_mode));
  BOOST_TEST(st.st_rdev == makedev(1, 3));
  BOOST_TEST(CountEntries(dir.path()) == 1);
}

BOOST_AUTO_TEST_SUITE_END()

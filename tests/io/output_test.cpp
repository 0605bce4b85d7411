// io::WriteFileAtomically: what it writes reads back byte for byte with no temporary left behind; a failure of the
// system is an IoError that names the user's path (never the temporary path.tmp.PID) and the system's reason,
// removes the temporary, and leaves an existing file untouched.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/io/output.hpp"

namespace {

using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ScratchDir;

/// The IoError that writing content to path throws; fails the test if none is thrown.
uuvsmc::IoError WriteError(const std::filesystem::path& path) {
  try {
    uuvsmc::io::WriteFileAtomically(path, "content\n");
  } catch (const uuvsmc::IoError& e) {
    return e;
  }
  BOOST_FAIL("no IoError for " << path);
  return uuvsmc::IoError("", "", "");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(io_output)

BOOST_AUTO_TEST_CASE(a_write_reads_back_and_leaves_no_temporary) {
  ScratchDir dir("io_write_ok");
  std::string content(100000, 'a');
  content[1234] = '\0';  // binary-safe
  content.back() = '\n';
  uuvsmc::io::WriteFileAtomically(dir.path() / "f.bin", content);
  uuvsmc::io::WriteFileAtomically(dir.path() / "f.bin", content + "more");  // replaces
  BOOST_TEST(ReadAll(dir.path() / "f.bin") == content + "more");
  BOOST_TEST(CountEntries(dir.path()) == 1);
}

BOOST_AUTO_TEST_CASE(a_path_below_a_regular_file_is_an_io_error_naming_the_path) {
  ScratchDir dir("io_write_notdir");
  { std::ofstream(dir.path() / "file") << "x"; }
  const std::filesystem::path path = dir.path() / "file" / "metrics.json";
  const uuvsmc::IoError e = WriteError(path);
  BOOST_TEST(e.path() == path.string());
  BOOST_TEST(e.operation() == "write");
  BOOST_TEST(e.reason() == "Not a directory");
  BOOST_TEST(std::string(e.what()) == "cannot write " + path.string() + ": Not a directory");
  BOOST_TEST(std::string(e.what()).find(".tmp.") == std::string::npos);
  BOOST_TEST(ReadAll(dir.path() / "file") == "x");
}

BOOST_AUTO_TEST_CASE(a_failed_rename_removes_the_temporary_and_keeps_the_target) {
  // The target is a non-empty directory: the temporary is written beside it, the rename fails (EISDIR), the
  // temporary is removed and the directory with its file is left as it was.
  ScratchDir dir("io_write_rename");
  std::filesystem::create_directories(dir.path() / "target");
  { std::ofstream(dir.path() / "target" / "keep") << "kept"; }
  const uuvsmc::IoError e = WriteError(dir.path() / "target");
  BOOST_TEST(e.path() == (dir.path() / "target").string());
  BOOST_TEST(e.reason() == "Is a directory");
  BOOST_TEST(CountEntries(dir.path()) == 2);  // target/ and target/keep: no temporary left
  BOOST_TEST(ReadAll(dir.path() / "target" / "keep") == "kept");
}

BOOST_AUTO_TEST_SUITE_END()

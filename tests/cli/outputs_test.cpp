// Outputs are one transaction (docs/architecture.md "Outputs"): --out is checked before any work (a wrong kind of
// target is bad input, exit 2; a target the system cannot create or write is an I/O failure, exit 4, naming the
// user's path and the system's reason); a failure at any point leaves the previous outputs byte-identical and
// nothing new (no staging directory, no empty folder); a device node is never replaced. Each case asserts the exit
// code, the one stderr line and a snapshot of the output tree taken before the command.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>

#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::test::CliResult;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

using uuvsmc::test::Snapshot;

using uuvsmc::test::CountLines;

/// A short paper-s1 run (1 s, two CSV rows) into dir/o: the "previous outputs" each test keeps.
void WritePreviousOutputs(const fs::path& dir) {
  const CliResult r = RunCli("simulate paper-s1 --t-end 1 --csv-every 1000 --out o", dir);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, "stderr: " << r.err);
  BOOST_REQUIRE(fs::is_regular_file(dir / "o" / "trajectory.csv"));
  BOOST_REQUIRE(fs::is_regular_file(dir / "o" / "metrics.json"));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_outputs)

BOOST_AUTO_TEST_CASE(a_second_run_replaces_both_files_and_leaves_nothing_else) {
  ScratchDir dir("cli_tx_replace");
  WritePreviousOutputs(dir.path());
  { std::ofstream(dir.path() / "o" / "notes.txt") << "mine"; }  // the user's own file in the folder is kept
  const CliResult r = RunCli("simulate paper-s1 --t-end 2 --csv-every 1000 --out o", dir.path());
  BOOST_TEST(r.exit_code == 0, "stderr: " << r.err);
  const auto after = Snapshot(dir.path() / "o");
  BOOST_TEST(after.size() == 3u);  // trajectory.csv, metrics.json, notes.txt: no staging directory left
  BOOST_TEST(after.at("notes.txt") == "file:mine");
  BOOST_TEST(after.at("metrics.json").find("\"t_end\": 2.0") != std::string::npos);
  BOOST_TEST(CountLines(after.at("trajectory.csv")) == 4);  // header, t = 0, 1, 2
}

BOOST_AUTO_TEST_CASE(log_sliding_adds_six_columns_to_every_line_and_nothing_else) {
  // The same run with and without --log-sliding (docs/outputs.md): each line of the second file is the line of the
  // first plus six fields; the header names them s_1 … s_6_deg_s.
  ScratchDir dir("cli_log_sliding");
  const CliResult plain = RunCli("simulate paper-s1 --t-end 0.05 --csv-every 10 --out a", dir.path());
  const CliResult sliding = RunCli("simulate paper-s1 --t-end 0.05 --csv-every 10 --log-sliding --out b", dir.path());
  BOOST_TEST_REQUIRE(plain.exit_code == 0, "stderr: " << plain.err);
  BOOST_TEST_REQUIRE(sliding.exit_code == 0, "stderr: " << sliding.err);
  std::istringstream a(ReadAll(dir.path() / "a" / "trajectory.csv"));
  std::istringstream b(ReadAll(dir.path() / "b" / "trajectory.csv"));
  std::string la, lb;
  int lines = 0;
  while (std::getline(a, la)) {
    BOOST_TEST_REQUIRE(static_cast<bool>(std::getline(b, lb)));
    if (lines == 0) {
      BOOST_TEST(lb == la + ",s_1,s_2,s_3,s_4_deg_s,s_5_deg_s,s_6_deg_s");
    } else {
      BOOST_TEST(lb.starts_with(la + ","));
      BOOST_TEST(std::count(lb.begin(), lb.end(), ',') == std::count(la.begin(), la.end(), ',') + 6);
    }
    ++lines;
  }
  BOOST_TEST(!std::getline(b, lb));
  BOOST_TEST(lines == 7);  // header, k = 0, 10, …, 40, and the last sample k = 49
}

BOOST_AUTO_TEST_CASE(a_failed_run_leaves_no_empty_output_directory) {
  // --out is created to probe it and removed again; the run then diverges (a 1 s control period, RK4: exit 1 at
  // t = 11 s): nothing is left, not even a/.
  ScratchDir dir("cli_tx_failed_run");
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("simulate paper-s1 --dt 1 --t-end 50 --integrator rk4 --out a/b/c", dir.path());
  BOOST_TEST(r.exit_code == 1, "stderr: " << r.err);
  BOOST_TEST(r.err.find("uuvsmc: run failed (diverged)") == 0u, "stderr: " << r.err);
  BOOST_TEST(CountLines(r.err) == 1, "stderr: " << r.err);
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_file_name_taken_by_a_directory_is_refused_before_the_run) {
  ScratchDir dir("cli_tx_name_dir");
  WritePreviousOutputs(dir.path());
  fs::remove(dir.path() / "o" / "metrics.json");
  fs::create_directory(dir.path() / "o" / "metrics.json");
  { std::ofstream(dir.path() / "o" / "metrics.json" / "keep") << "kept"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("simulate paper-s1 --t-end 1 --out o", dir.path());
  BOOST_TEST(r.exit_code == 2, "stderr: " << r.err);
  BOOST_TEST(r.err ==
             "uuvsmc: --out = o: a directory whose metrics.json is a regular file or missing (it is a directory, "
             "which is never replaced)\n");
  BOOST_TEST(r.out.empty());  // refused before the run: no summary line
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_regular_file_given_as_the_output_directory_is_bad_input) {
  ScratchDir dir("cli_tx_file_as_dir");
  { std::ofstream(dir.path() / "o") << "not a folder"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("simulate paper-s1 --t-end 1 --out o", dir.path());
  BOOST_TEST(r.exit_code == 2, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: --out = o: a directory (it is a regular file)\n");
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(tune_refuses_a_directory_where_its_file_goes) {
  ScratchDir dir("cli_tx_tune_dir");
  fs::create_directory(dir.path() / "g.yaml");
  { std::ofstream(dir.path() / "g.yaml" / "keep") << "kept"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("tune --objective bound --quiet --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 2, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: --out = g.yaml: a file name (it is a directory)\n");
  BOOST_TEST(r.out.empty());  // refused before the solve: no header
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(tune_never_replaces_a_device_node) {
  // A node made here (the same device as /dev/null: char 1:3), not a system one.
  ScratchDir dir("cli_tx_tune_node");
  const fs::path node = dir.path() / "null";
  BOOST_REQUIRE_MESSAGE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0, "mknod needs root");
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("tune --objective bound --quiet --out null", dir.path());
  BOOST_TEST(r.exit_code == 2, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: --out = null: a regular file (it is a character device, which is never replaced)\n");
  BOOST_TEST(r.out.empty());
  struct stat st{};
  BOOST_REQUIRE(::lstat(node.c_str(), &st) == 0);
  BOOST_TEST(S_ISCHR(st.st_mode));
  BOOST_TEST(st.st_rdev == makedev(1, 3));
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(tune_into_a_path_below_a_regular_file_is_bad_input_before_the_solve) {
  ScratchDir dir("cli_tx_tune_below_file");
  { std::ofstream(dir.path() / "somefile") << "x"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("tune --objective bound --quiet --out somefile/g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 2, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: --out = somefile/g.yaml: a file name in an existing directory\n");
  BOOST_TEST(r.out.empty());
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(reproduce_checks_its_output_directory_before_running_any_scenario) {
  // A path below a regular file: exit 4 at once (no table printed, so no scenario ran), the user's path named.
  ScratchDir dir("cli_tx_reproduce_check");
  { std::ofstream(dir.path() / "somefile") << "x"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("reproduce --quick --out somefile/r", dir.path());
  BOOST_TEST(r.exit_code == 4, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: cannot create directory somefile/r: Not a directory\n");
  BOOST_TEST(r.out.empty());
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(reproduce_is_one_transaction_over_all_its_folders_and_tables, *boost::unit_test::label("slow")) {
  // A first reproduction; then a run folder's name is taken by a regular file. The second reproduction runs, and
  // fails moving its outputs into place (exit 4, the user's path named): every earlier table and run folder is
  // byte-identical and nothing new is left.
  ScratchDir dir("cli_tx_reproduce");
  const CliResult first = RunCli("reproduce --quick --out r", dir.path());
  BOOST_REQUIRE_MESSAGE(first.exit_code == 0, "stderr: " << first.err);
  BOOST_REQUIRE(fs::is_directory(dir.path() / "r" / "s2-ffteso"));
  fs::remove_all(dir.path() / "r" / "s2-ffteso");
  { std::ofstream(dir.path() / "r" / "s2-ffteso") << "taken"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("reproduce --quick --out r", dir.path());
  BOOST_TEST(r.exit_code == 4, "stderr: " << r.err);
  // The progress lines (one per run and the total, docs/report.md), then the one failure line.
  const std::string failure = "uuvsmc: cannot write r/s2-ffteso/trajectory.csv: Not a directory\n";
  BOOST_TEST(CountLines(r.err) == 7 + 1 + 1, "stderr: " << r.err);
  BOOST_TEST(r.err.rfind("uuvsmc: reproduce: run 1/7 s1-fstsmc (paper-s1, fstsmc + none, 20 s horizon), elapsed ", 0) ==
             0U);
  BOOST_TEST(r.err.find("uuvsmc: reproduce: run 7/7 pool-station-keeping ") != std::string::npos);
  BOOST_TEST(r.err.find("uuvsmc: reproduce: 7 runs done, elapsed ") != std::string::npos);
  BOOST_TEST((r.err.size() >= failure.size() && r.err.compare(r.err.size() - failure.size(), failure.size(), failure) == 0),
             "stderr: " << r.err);
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_non_utf8_scenario_name_leaves_the_previous_outputs_as_they_were) {
  // The name's byte 0xFF is not UTF-8: the file is refused when it is read (bad input, before any run), and nothing
  // is half-written: both earlier files stay byte-identical.
  ScratchDir dir("cli_tx_utf8");
  WritePreviousOutputs(dir.path());
  { std::ofstream(dir.path() / "s.yaml", std::ios::binary) << "name: bad\xffname\nbase: paper-s1\nt_end: 0.5\n"; }
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("simulate s.yaml --out o", dir.path());
  BOOST_TEST(r.exit_code == 2, "exit " << r.exit_code << ", stderr: " << r.err);
  BOOST_TEST(CountLines(r.err) == 1, "stderr: " << r.err);
  BOOST_TEST(r.err.find("UTF-8") != std::string::npos, "stderr: " << r.err);
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_full_disk_is_exit_4_naming_the_path_and_keeps_the_previous_outputs) {
  // A 64 KiB tmpfs in a private mount namespace (unshare -rm: works for root and for an unprivileged user with
  // user namespaces). Inside it: a small first run (about 4 KiB of output), then a run whose trajectory.csv
  // (1 001 rows, about 1.2 MB) cannot fit: exit 4 with the user's path and ENOSPC's text, the first run's files
  // byte-identical, no staging directory left; then the file system filled to the last byte, so that even the
  // probe of --out fails before the run.
  ScratchDir dir("cli_tx_full");
  const fs::path m = dir.path() / "m";
  fs::create_directory(m);
  const std::string cli = UUVSMC_CLI_PATH;
  const std::string d = dir.path().string();
  const std::string script =
      "set -u; cd '" + d + "'; mount -t tmpfs -o size=64k tmpfs m || exit 90; "
      "'" + cli + "' simulate paper-s1 --t-end 1 --csv-every 1000 --out m/x >/dev/null 2>first.err || exit 91; "
      "cp -a m/x before; "
      "'" + cli + "' simulate paper-s1 --t-end 1 --csv-every 1 --out m/x >second.out 2>second.err; "
      "echo \\$? >second.rc; cp -a m/x after; ls -a m m/x >listing; "
      "cat /dev/zero >m/fill 2>/dev/null; "
      "'" + cli + "' simulate paper-s1 --t-end 1 --out m/y >third.out 2>third.err; echo \\$? >third.rc; "
      "ls -a m >listing3; exit 0";
  const std::string command = "unshare -rm sh -c \"" + script + "\"";
  const int status = std::system(command.c_str());
  BOOST_REQUIRE_MESSAGE(WIFEXITED(status) && WEXITSTATUS(status) == 0,
                        "the namespace script failed (status " << status << "): " << ReadAll(dir.path() / "first.err"));
  BOOST_TEST(ReadAll(dir.path() / "second.rc") == "4\n");
  BOOST_TEST(ReadAll(dir.path() / "second.err") ==
             "uuvsmc: cannot write m/x/trajectory.csv: No space left on device\n");
  BOOST_TEST(ReadAll(dir.path() / "second.out").empty());
  BOOST_TEST((Snapshot(dir.path() / "after") == Snapshot(dir.path() / "before")));
  BOOST_TEST(Snapshot(dir.path() / "before").size() == 2u);
  BOOST_TEST(ReadAll(dir.path() / "listing") == "m:\n.\n..\nx\n\nm/x:\n.\n..\nmetrics.json\ntrajectory.csv\n");
  BOOST_TEST(ReadAll(dir.path() / "third.rc") == "4\n");
  BOOST_TEST(ReadAll(dir.path() / "third.err") == "uuvsmc: cannot write in m/y: No space left on device\n");
  BOOST_TEST(ReadAll(dir.path() / "third.out").empty());  // found before the run
  BOOST_TEST(ReadAll(dir.path() / "listing3") == ".\n..\nfill\nx\n");  // no m/y left behind
}

BOOST_AUTO_TEST_SUITE_END()

// Every input answered (docs/architecture.md "Resource limits", docs/scenarios.md "Limits"): each bad input file,
// empty or missing option value, duplicate key, second YAML document, non-UTF-8 string and out-of-limit value is
// exit 2 with exactly the documented line on stderr, nothing on stdout, and the previous outputs in --out
// byte-identical afterwards. The lines are written out here by hand from the rules (a regular file of at most
// 1 048 576 bytes, |theta| < 89 deg in the unit written, dt in [1e-6, 1] s, …).
#include <sys/stat.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "run_cli.hpp"

namespace {

using uuvsmc::test::CliResult;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;

using uuvsmc::test::Snapshot;

struct Case {
  const char* args;
  const char* line;  // the whole stderr
};

/// A scratch directory with the input files of the cases and the outputs of one good run in o/ and g.yaml.
class Fixture {
 public:
  Fixture() : dir_("cli_inputs") {
    const auto& d = dir_.path();
    std::filesystem::create_directories(d / "dir.yaml");
    BOOST_REQUIRE(::mkfifo((d / "fifo.yaml").c_str(), 0600) == 0);
    std::filesystem::create_symlink("/dev/zero", d / "zero.yaml");
    Write(d / "big.yaml", "");
    std::filesystem::resize_file(d / "big.yaml", 50u * 1024u * 1024u);  // 50 MiB (sparse)
    Write(d / "empty.yaml", "");
    Write(d / "comment.yaml", "# only a comment\n");
    Write(d / "dup.yaml", "name: a\nt_end: 1\nname: b\n");
    Write(d / "dup_nested.yaml", "name: a\ncurrent: {offset: [0,0,0,0,0,0], offset: [1,0,0,0,0,0]}\n");
    Write(d / "two_docs.yaml", "name: a\n---\nname: b\n");
    Write(d / "gains_two_docs.yaml", "controller: {type: fstsmc}\n---\nobserver: {type: none}\n");
    Write(d / "key_list.yaml", "name: a\n[1, 2]: 3\n");
    Write(d / "value_list.yaml", "name: [a, b]\n");
    Write(d / "not_utf8.yaml", "name: \"a\xff\"\n");
    Write(d / "dt_tiny.yaml", "name: a\ndt: 5e-324\n");
    Write(d / "pitch89.yaml", "name: a\neta0: [0, 0, 0, 0, 89, 0]\n");
    Write(d / "pitch_m89.yaml", "name: a\neta0: [0, 0, 0, 0, -89, 0]\n");
    Write(d / "pitch_ok.yaml", "name: a\nbase: paper-s1\neta0: [0, 0, 0, 0, 88.999999, 0]\nt_end: 0.01\n");
    Write(d / "center89.yaml", "name: a\nreference: {center: [0, 0, 0, 0, 89, 0]}\n");
    // DegToRad(89) = 89 pi / 180 = 1.5533430342749535 (rounded once); 89 * DegToRad(1) = 1.5533430342749532 is
    // the rounding step below it that once let 89 deg through.
    Write(d / "pitch_rad.yaml", "name: a\nangle_unit: rad\neta0: [0, 0, 0, 0, 1.5533430342749535, 0]\n");
    Write(d / "pitch_rad_ok.yaml",
          "name: a\nbase: paper-s1\nangle_unit: rad\neta0: [0, 0, 0, 0, 1.5533430342749532, 0]\nt_end: 0.01\n");
    Write(d / "controller.yaml", "name: a\ncontroller: lqr\n");
    Write(d / "short.yaml", "name: short\nbase: paper-s1\nt_end: 0.1\n");
    const CliResult good = RunCli("simulate paper-s1 --integrator rk4 --t-end 0.01 --out o", d);
    BOOST_REQUIRE_MESSAGE(good.exit_code == 0, good.err);
    Write(d / "g.yaml", "controller: {type: fstsmc}\n");
    before_ = Snapshot(d / "o");
    before_[(d / "g.yaml").string()] = ReadAll(d / "g.yaml");
    entries_ = CountEntries(d);
  }

  void Check(const Case& c) {
    BOOST_TEST_CONTEXT(c.args) {
      const CliResult r = RunCli(c.args, dir_.path());
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(r.err == std::string(c.line) + "\n");
      BOOST_TEST(r.out.empty());
      auto after = Snapshot(dir_.path() / "o");
      after[(dir_.path() / "g.yaml").string()] = ReadAll(dir_.path() / "g.yaml");
      BOOST_TEST((after == before_));
      BOOST_TEST(CountEntries(dir_.path()) == entries_);
    }
  }

  [[nodiscard]] const std::filesystem::path& path() const { return dir_.path(); }

 private:
  ScratchDir dir_;
  std::map<std::string, std::string> before_;
  int entries_{0};
};

constexpr const char* kGainsFile = "a regular YAML gains file of at most 1048576 bytes (1 MiB)";
constexpr const char* kScenarioFile = "a regular YAML scenario file of at most 1048576 bytes (1 MiB)";

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_inputs)

BOOST_AUTO_TEST_CASE(input_files_must_be_regular_nonempty_and_at_most_1_mib) {
  Fixture f;
  const std::string g = kGainsFile;
  const std::string s = kScenarioFile;
  const std::string lines[] = {
      "uuvsmc: --gains = dir.yaml: " + g + "; this is a directory",
      "uuvsmc: --gains = fifo.yaml: " + g + "; this is a FIFO",
      "uuvsmc: --gains = /dev/zero: " + g + "; this is a character device",
      "uuvsmc: --gains = zero.yaml: " + g + "; this is a character device",
      "uuvsmc: --gains = big.yaml: " + g + "; this one has 52428800 bytes",
      "uuvsmc: --gains = empty.yaml: a non-empty YAML gains file (the file is empty)",
      "uuvsmc: SCENARIO = dir.yaml: " + s + "; this is a directory",
      "uuvsmc: SCENARIO = fifo.yaml: " + s + "; this is a FIFO",
      "uuvsmc: SCENARIO = zero.yaml: " + s + "; this is a character device",
      "uuvsmc: SCENARIO = big.yaml: " + s + "; this one has 52428800 bytes",
      "uuvsmc: SCENARIO = empty.yaml: a non-empty YAML scenario file (the file is empty)",
      "uuvsmc: --gains = fifo.yaml: " + g + "; this is a FIFO",
      "uuvsmc: --gains = zero.yaml: " + g + "; this is a character device",
      "uuvsmc: --scenario = fifo.yaml: " + s + "; this is a FIFO",
      "uuvsmc: --scenario = big.yaml: " + s + "; this one has 52428800 bytes",
  };
  const char* args[] = {
      "simulate paper-s1 --gains dir.yaml --out o",  "simulate paper-s1 --gains fifo.yaml --out o",
      "simulate paper-s1 --gains /dev/zero --out o", "simulate paper-s1 --gains zero.yaml --out o",
      "simulate paper-s1 --gains big.yaml --out o",  "simulate paper-s1 --gains empty.yaml --out o",
      "simulate dir.yaml --out o",                   "simulate fifo.yaml --out o",
      "simulate zero.yaml --out o",                  "simulate big.yaml --out o",
      "simulate empty.yaml --out o",                 "verify --gains fifo.yaml",
      "verify --gains zero.yaml",                    "tune --scenario fifo.yaml --out g.yaml",
      "tune --scenario big.yaml --out g.yaml",
  };
  static_assert(std::size(lines) == std::size(args));
  for (std::size_t i = 0; i < std::size(args); ++i) f.Check({args[i], lines[i].c_str()});
}

BOOST_AUTO_TEST_CASE(an_empty_value_is_bad_input_for_every_option) {
  Fixture f;
  constexpr const char* kLeaveOut = ": a value; leave the option out for its default";
  for (const char* option : {"--t-end", "--seed", "--controller", "--gains", "--out", "--integrator", "--dt"}) {
    const std::string args = std::string("simulate paper-s1 ") + option + " ''" +
                             (std::string(option) == "--out" ? "" : " --out o");
    const std::string line = std::string("uuvsmc: ") + option + " = (empty)" + kLeaveOut;
    f.Check({args.c_str(), line.c_str()});
  }
  f.Check({"verify --gains ''", "uuvsmc: --gains = (empty): a value; leave the option out for its default"});
  f.Check({"tune --out ''", "uuvsmc: --out = (empty): a value; leave the option out for its default"});
  f.Check({"tune --scenario '' --out g.yaml",
           "uuvsmc: --scenario = (empty): a value; leave the option out for its default"});
  f.Check({"simulate '' --out o", "uuvsmc: SCENARIO = (empty): a built-in scenario name or a YAML file"});
  // An empty or comment-only file is not "the defaults" either.
  f.Check({"simulate comment.yaml --out o", "uuvsmc: comment.yaml = null: a YAML mapping of scenario keys"});
  f.Check({"verify --gains comment.yaml", "uuvsmc: gains = (empty): a YAML mapping with the keys controller, observer"});
}

BOOST_AUTO_TEST_CASE(an_option_missing_its_value_is_named_itself) {
  Fixture f;
  f.Check({"simulate paper-s1 --gains --out o",
           "uuvsmc: --gains = (missing): a value after --gains; it is followed by the option --out"});
  f.Check({"simulate paper-s1 --out o --t-end", "uuvsmc: --t-end = (missing): a value after --t-end; nothing follows it"});
  f.Check({"verify --gains --json", "uuvsmc: --gains = (missing): a value after --gains; it is followed by the option --json"});
  // A negative number is a value, not an option: it reaches the range check.
  f.Check({"simulate paper-s1 --t-end -5 --out o", "uuvsmc: --t-end = -5: a horizon in (0, 1e5] s"});
}

BOOST_AUTO_TEST_CASE(duplicate_keys_extra_documents_and_non_scalars_name_the_field) {
  Fixture f;
  f.Check({"simulate dup.yaml --out o", "uuvsmc: name = b: each key at most once"});
  f.Check({"simulate dup_nested.yaml --out o", "uuvsmc: current.offset = a list of 6: each key at most once"});
  f.Check({"simulate two_docs.yaml --out o",
           "uuvsmc: two_docs.yaml = a second YAML document at line 3: a YAML mapping of scenario keys (one YAML "
           "document, no second ---)"});
  f.Check({"verify --gains gains_two_docs.yaml",
           "uuvsmc: gains = a second YAML document at line 3: a YAML mapping with the keys controller, observer (one "
           "YAML document, no second ---)"});
  f.Check({"simulate key_list.yaml --out o", "uuvsmc: (top level) = a list of 2 (a key): keys must be plain names"});
  f.Check({"simulate value_list.yaml --out o", "uuvsmc: name = a list of 2: a string"});
  f.Check({"simulate controller.yaml --out o", "uuvsmc: controller = lqr: one of fstsmc, stismc, pid, open_loop"});
}

BOOST_AUTO_TEST_CASE(limits_are_those_of_the_cli_and_the_pitch_is_compared_as_written) {
  Fixture f;
  f.Check({"simulate dt_tiny.yaml --out o", "uuvsmc: scenario.dt = 5e-324: a control period in [1e-6, 1] s"});
  f.Check({"simulate paper-s1 --dt 5e-324 --out o", "uuvsmc: --dt = 5e-324: a control period in [1e-6, 1] s"});
  constexpr const char* kPitch = "a pitch with |theta| < 89 deg (ZYX Euler angles are singular at +-90 deg)";
  f.Check({"simulate pitch89.yaml --out o", (std::string("uuvsmc: eta0[4] = 89: ") + kPitch).c_str()});
  f.Check({"simulate pitch_m89.yaml --out o", (std::string("uuvsmc: eta0[4] = -89: ") + kPitch).c_str()});
  f.Check({"simulate center89.yaml --out o", (std::string("uuvsmc: reference.center[4] = 89: ") + kPitch).c_str()});
  f.Check({"simulate pitch_rad.yaml --out o",
           "uuvsmc: eta0[4] = 1.5533430342749535: a pitch with |theta| < 89 deg = 1.5533430342749535 rad (angle_unit "
           "rad; ZYX Euler angles are singular at +-90 deg)"});
  // Just inside the limit runs (metrics on stdout).
  const CliResult ok = RunCli("simulate pitch_ok.yaml --integrator rk4", f.path());
  BOOST_TEST(ok.exit_code == 0, ok.err);
  const CliResult ok_rad = RunCli("simulate pitch_rad_ok.yaml --integrator rk4", f.path());
  BOOST_TEST(ok_rad.exit_code == 0, ok_rad.err);
  // Only --dt was passed: the message names --dt, never --t-end.
  f.Check({"simulate short.yaml --dt 0.5 --out o",
           "uuvsmc: --dt = 0.5: a control period of at most the horizon (t_end = 0.1 s of scenario short)"});
}

BOOST_AUTO_TEST_CASE(text_that_is_not_utf8_is_rejected_up_front) {
  Fixture f;
  f.Check({"simulate not_utf8.yaml --out o",
           "uuvsmc: SCENARIO = not_utf8.yaml: a YAML scenario file in UTF-8 (it holds bytes that are not)"});
  f.Check({"simulate paper-s1 --out \"$(printf 'o\\377')\"", "uuvsmc: --out = o\\xff: valid UTF-8 text"});
  f.Check({"verify --gains \"$(printf 'g\\377.yaml')\"", "uuvsmc: --gains = g\\xff.yaml: valid UTF-8 text"});
}

BOOST_AUTO_TEST_SUITE_END()

// The main()-level mapping of exceptions to exit codes (src/cli/exit_codes.hpp, docs/architecture.md "Exit codes"):
// each tier its code and exactly one stderr line; an exception that is neither InputError nor IoError is an
// internal error (5) whose line says so and asks for a report.
#include <boost/test/unit_test.hpp>

#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/exit_codes.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"

namespace {

struct Mapped {
  int code;
  std::string line;
};

template <typename E>
Mapped Map(const E& error) {
  std::ostringstream err;
  const int code = uuvsmc::cli::ExitCodeFor(std::make_exception_ptr(error), err);
  return {code, err.str()};
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_exit_codes)

BOOST_AUTO_TEST_CASE(each_tier_has_its_code_and_one_line) {
  const Mapped input = Map(uuvsmc::InputError("--dt", "0", "a period > 0"));
  BOOST_TEST(input.code == 2);
  BOOST_TEST(input.line == "uuvsmc: --dt = 0: a period > 0\n");

  const Mapped io = Map(uuvsmc::IoError::FromErrno("out/s1/metrics.json", "write", EACCES));
  BOOST_TEST(io.code == 4);
  BOOST_TEST(io.line == "uuvsmc: cannot write out/s1/metrics.json: Permission denied\n");

  const Mapped logic = Map(std::logic_error("index 7 out of range\nin Foo"));
  BOOST_TEST(logic.code == 5);
  BOOST_TEST(Lines(logic.line) == 1);
  BOOST_TEST(logic.line.find("internal error: index 7 out of range in Foo") != std::string::npos, logic.line);
  BOOST_TEST(logic.line.find("please report") != std::string::npos, logic.line);

  const Mapped runtime = Map(std::runtime_error("CVodeInit returned CV_MEM_FAIL (-20)"));
  BOOST_TEST(runtime.code == 5);
  BOOST_TEST(runtime.line.find("internal error") != std::string::npos);

  const Mapped unknown = Map(42);
  BOOST_TEST(unknown.code == 5);
  BOOST_TEST(Lines(unknown.line) == 1);
  BOOST_TEST(unknown.line.find("internal error") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_codes_are_the_documented_numbers) {
  using uuvsmc::ExitCode;
  BOOST_TEST(static_cast<int>(ExitCode::kSuccess) == 0);
  BOOST_TEST(static_cast<int>(ExitCode::kFailed) == 1);
  BOOST_TEST(static_cast<int>(ExitCode::kBadInput) == 2);
  BOOST_TEST(static_cast<int>(ExitCode::kInconclusive) == 3);
  BOOST_TEST(static_cast<int>(ExitCode::kIoFailure) == 4);
  BOOST_TEST(static_cast<int>(ExitCode::kInternalError) == 5);
  // An InputError is a logic_error (invalid_argument) by type; it must still map to 2, not to the internal 5.
  const std::logic_error& as_logic = uuvsmc::InputError("f", "v", "a");
  std::ostringstream err;
  BOOST_TEST(uuvsmc::cli::ExitCodeFor(std::make_exception_ptr(uuvsmc::InputError("f", "v", "a")), err) == 2);
  BOOST_TEST(std::string(as_logic.what()) == "f = v: a");
}

BOOST_AUTO_TEST_SUITE_END()

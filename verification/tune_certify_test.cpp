// `uuvsmc tune` constrained by certify mode (docs/tuning.md "Constraints"), end to end with two executables beside
// it: the gains file of `tune --objective bound` is proven by `uuvsmc verify` (certify mode, the default) and the
// certificate `verify` writes for it is accepted by the standalone checker `uuvsmc-check-certificate`.
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include "run_cli.hpp"

namespace {

using nlohmann::json;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

struct Outcome {
  int exit_code{-1};
  std::string line;
};

Outcome Check(const std::filesystem::path& path) {
  const std::filesystem::path out = path.string() + ".out";
  std::string command = "'";
  command.append(UUVSMC_CHECKER_PATH).append("' '").append(path.string()).append("' >'");
  command.append(out.string()).append("' 2>&1");
  const int status = std::system(command.c_str());
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, uuvsmc::test::ReadAll(out)};
  std::filesystem::remove(out);
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_tune_certify)

BOOST_AUTO_TEST_CASE(bound_tune_is_proven_by_verify_and_its_certificate_checks) {
  ScratchDir dir("tune_certify");
  const auto t = RunCli("tune --objective bound --quiet --out g.yaml", dir.path());
  BOOST_TEST_REQUIRE(t.exit_code == 0, t.out << t.err);
  BOOST_TEST(t.out.find("constraints certify") != std::string::npos, t.out);
  BOOST_TEST(t.out.find("verify (certify mode): Theorem 2 proven, 6 certificates; wrote g.yaml") != std::string::npos,
             t.out);
  const auto v = RunCli("verify --gains g.yaml --json --certificate c.json", dir.path());
  BOOST_TEST_REQUIRE(v.exit_code == 0, v.out << v.err);
  const json j = json::parse(v.out);
  BOOST_TEST(j.at("verdict") == "proven");
  const Outcome c = Check(dir.path() / "c.json");
  BOOST_TEST(c.exit_code == 0, c.line);
  BOOST_TEST(c.line == "valid: 6 certificates (6 decomposition-lmi)\n");
}

BOOST_AUTO_TEST_SUITE_END()

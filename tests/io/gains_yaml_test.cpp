// Gains YAML (io/gains_yaml.hpp): exact round trip of every controller and observer type, the architecture's
// example file, and each bad-input path throwing InputError that names the field.
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

namespace {

using uuvsmc::InputError;
using uuvsmc::Vector6;
using uuvsmc::control::StismcGains;
using uuvsmc::control::VfDotMode;
using uuvsmc::io::GainsFile;
using uuvsmc::io::GainsToYaml;
using uuvsmc::io::LoadGainsYaml;
using uuvsmc::io::ParseGainsYaml;

Vector6 V6(double a, double b, double c, double d, double e, double f) {
  Vector6 v;
  v << a, b, c, d, e, f;
  return v;
}

/// Parses `text` expecting an InputError; returns it (fails the test if none is thrown).
InputError ErrorOf(const std::string& text) {
  try {
    (void)ParseGainsYaml(text);
  } catch (const InputError& e) {
    return e;
  }
  BOOST_FAIL("no InputError for: " << text);
  return InputError("", "", "");
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(gains_yaml)

BOOST_AUTO_TEST_CASE(round_trip_fstsmc_eshsmo_is_exact) {
  GainsFile g;
  g.controller_type = "fstsmc";
  g.fstsmc.m = 3.5;
  g.fstsmc.C = V6(0.1 + 0.2, 1.0 / 3.0, 2.0, 1e-7, 123456.789, 0.5);  // values without short decimal forms
  g.fstsmc.K1 = V6(0.5, 0.6, 0.7, 0.8, 0.9, 1.1);
  g.fstsmc.K2 = V6(0.01, 0.02, 0.03, 100, 90, 80);
  g.fstsmc.K3 = V6(1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3);
  g.fstsmc.K4 = V6(7e-3, 8e-3, 9e-3, 1e-2, 2e-2, 3e-2);
  g.fstsmc.vf_dot_mode = VfDotMode::kOmit;
  g.fstsmc.vf_dot_filter_time_constant = 0.07;
  g.observer_type = "eshsmo";
  g.eshsmo = {11.0, 1.0 / 7.0, 2.5, 21.0, 9.5};
  const GainsFile back = ParseGainsYaml(GainsToYaml(g));
  BOOST_TEST(back.controller_type == "fstsmc");
  BOOST_TEST(back.fstsmc.m == g.fstsmc.m);
  BOOST_TEST((back.fstsmc.C == g.fstsmc.C));
  BOOST_TEST((back.fstsmc.K1 == g.fstsmc.K1));
  BOOST_TEST((back.fstsmc.K2 == g.fstsmc.K2));
  BOOST_TEST((back.fstsmc.K3 == g.fstsmc.K3));
  BOOST_TEST((back.fstsmc.K4 == g.fstsmc.K4));
  BOOST_TEST((back.fstsmc.vf_dot_mode == VfDotMode::kOmit));
  BOOST_TEST(back.fstsmc.vf_dot_filter_time_constant == 0.07);
  BOOST_TEST(back.observer_type == "eshsmo");
  BOOST_TEST(back.eshsmo.l1 == 11.0);
  BOOST_TEST(back.eshsmo.l2 == 1.0 / 7.0);
  BOOST_TEST(back.eshsmo.beta1 == 2.5);
  BOOST_TEST(back.eshsmo.beta2 == 21.0);
  BOOST_TEST(back.eshsmo.beta3 == 9.5);
  BOOST_TEST(back.controller_given);
  BOOST_TEST(back.observer_given);
}

BOOST_AUTO_TEST_CASE(round_trip_stismc_ffteso_and_pid_none) {
  GainsFile g;
  g.controller_type = "stismc";
  for (const auto variant :
       {StismcGains::Variant::kIsm, StismcGains::Variant::kReaching, StismcGains::Variant::kPaperLike}) {
    g.stismc.variant = variant;
    g.stismc.lambda = V6(0.9, 1.1, 1.3, 1.7, 2.0, 2.3);
    g.stismc.C = V6(0.8, 1.0, 1.2, 1.5, 2.0, 2.5);
    g.stismc.k1 = V6(0.5, 0.6, 0.7, 1.0, 1.1, 1.0 / 3.0);
    g.stismc.k2 = V6(0.05, 0.06, 0.07, 0.1, 0.2, 0.3);
    g.stismc.vf_dot_mode = VfDotMode::kLiteral;
    g.observer_type = "ffteso";
    g.ffteso = {12.0, 2.0, 3.0, 25.0, 0.8};
    const GainsFile back = ParseGainsYaml(GainsToYaml(g));
    BOOST_TEST(back.controller_type == "stismc");
    BOOST_TEST((back.stismc.variant == variant));
    BOOST_TEST((back.stismc.lambda == g.stismc.lambda));
    BOOST_TEST((back.stismc.C == g.stismc.C));
    BOOST_TEST((back.stismc.k1 == g.stismc.k1));
    BOOST_TEST((back.stismc.k2 == g.stismc.k2));
    BOOST_TEST((back.stismc.vf_dot_mode == VfDotMode::kLiteral));
    BOOST_TEST(back.observer_type == "ffteso");
    BOOST_TEST(back.ffteso.lambda1 == 12.0);
    BOOST_TEST(back.ffteso.lambda2 == 2.0);
    BOOST_TEST(back.ffteso.k1 == 3.0);
    BOOST_TEST(back.ffteso.k2 == 25.0);
    BOOST_TEST(back.ffteso.alpha == 0.8);
  }
  GainsFile p;
  p.controller_type = "pid";
  p.pid.kp = V6(1.5, 1.25, 1.0, 3.0, 2.5, 2.0);
  p.pid.ki = V6(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
  p.pid.kd = V6(2.0, 2.1, 2.2, 2.3, 2.4, 2.5);
  p.observer_type = "none";
  const GainsFile back = ParseGainsYaml(GainsToYaml(p));
  BOOST_TEST(back.controller_type == "pid");
  BOOST_TEST((back.pid.kp == p.pid.kp));
  BOOST_TEST((back.pid.ki == p.pid.ki));
  BOOST_TEST((back.pid.kd == p.pid.kd));
  BOOST_TEST(back.observer_type == "none");
}

BOOST_AUTO_TEST_CASE(architecture_example_reads_as_the_paper_defaults) {
  const GainsFile g = ParseGainsYaml(
      "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [0.5,0.5,0.5,0.5,0.5,0.5],\n"
      "              K2: [0.01,0.01,0.01,100,100,100], K3: [0.001,0.001,0.001,0.001,0.001,0.001],\n"
      "              K4: [0.001,0.001,0.001,0.001,0.001,0.001] }\n"
      "observer:   { type: eshsmo, l1: 10, l2: 1, beta1: 2, beta2: 20, beta3: 10 }\n");
  const uuvsmc::control::FstsmcGains d;
  BOOST_TEST((g.fstsmc.K2 == d.K2));
  BOOST_TEST((g.fstsmc.K3 == d.K3));
  BOOST_TEST(g.fstsmc.m == 3.0);
  BOOST_TEST(g.eshsmo.beta2 == 20.0);
}

BOOST_AUTO_TEST_CASE(missing_sections_and_keys_keep_defaults) {
  const GainsFile empty = ParseGainsYaml("{}");  // an empty mapping: every default
  BOOST_TEST(empty.controller_type == "fstsmc");
  BOOST_TEST(!empty.controller_given);
  BOOST_TEST(!empty.observer_given);
  const GainsFile partial = ParseGainsYaml("controller:\n  type: fstsmc\n  K1: [1, 2, 3, 4, 5, 6]\n");
  BOOST_TEST((partial.fstsmc.K1 == V6(1, 2, 3, 4, 5, 6)));
  BOOST_TEST((partial.fstsmc.K2 == uuvsmc::control::FstsmcGains{}.K2));
  BOOST_TEST(partial.controller_given);
  BOOST_TEST(!partial.observer_given);
}

BOOST_AUTO_TEST_CASE(k2_with_seven_entries_as_printed_is_rejected) {
  // The paper prints K₂ with 7 entries (docs/equations.md §6.1, register item 1).
  const InputError e = ErrorOf("controller: { type: fstsmc, K2: [0.01, 0.01, 0.01, 100, 100, 100, 100] }");
  BOOST_TEST(e.field() == "controller.K2");
  const std::string what = e.what();
  BOOST_TEST(Contains(what, "controller.K2"));
  BOOST_TEST(Contains(what, "7 entries given"), what);
  BOOST_TEST(Contains(what, "6 required"), what);
}

BOOST_AUTO_TEST_CASE(bad_inputs_name_the_field) {
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, m: 2 }").field() == "controller.m");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, m: abc }").field() == "controller.m");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, m: 3x }").field() == "controller.m");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, K1: [1, 2, x, 4, 5, 6] }").field() == "controller.K1[2]");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, K3: 0.5 }").field() == "controller.K3");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, K4: [1, 1, 1, 1, 1, -1] }").field() == "controller.K4[5]");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, K9: [1, 1, 1, 1, 1, 1] }").field() == "controller.K9");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, k1: [1, 1, 1, 1, 1, 1] }").field() == "controller.k1");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, vf_dot_mode: average }").field() == "controller.vf_dot_mode");
  BOOST_TEST(ErrorOf("controller: { type: lqr }").field() == "controller.type");
  BOOST_TEST(ErrorOf("controller: { m: 3 }").field() == "controller.type");
  BOOST_TEST(ErrorOf("controller: { type: stismc, variant: twisting }").field() == "controller.variant");
  BOOST_TEST(ErrorOf("controller: { type: stismc, K2: [1, 1, 1, 1, 1, 1] }").field() == "controller.K2");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, m: 3, m: 4 }").field() == "controller.m");  // duplicate
  BOOST_TEST(ErrorOf("observer: { type: eshsmo, beta2: -20 }").field() == "observer.beta2");
  BOOST_TEST(ErrorOf("observer: { type: eshsmo, beta1: two }").field() == "observer.beta1");
  BOOST_TEST(ErrorOf("observer: { type: eshsmo, gamma: 1 }").field() == "observer.gamma");
  BOOST_TEST(ErrorOf("observer: { type: ffteso, alpha: 1.5 }").field() == "observer.alpha");
  BOOST_TEST(ErrorOf("observer: { type: none, l1: 10 }").field() == "observer.l1");
  BOOST_TEST(ErrorOf("observer: { type: kalman }").field() == "observer.type");
  BOOST_TEST(ErrorOf("controllers: { type: fstsmc }").field() == "controllers");
  BOOST_TEST(ErrorOf("controller: [1, 2]").field() == "controller");
  BOOST_TEST(ErrorOf("- 1\n- 2\n").field() == "gains");
  BOOST_TEST(ErrorOf("controller: { type: fstsmc, m: [3\n").field() == "gains");  // YAML syntax error
}

BOOST_AUTO_TEST_CASE(messages_say_value_and_what_is_allowed) {
  const InputError unknown = ErrorOf("controller: { type: fstsmc, K9: 1 }");
  BOOST_TEST(Contains(unknown.what(), "unknown key"));
  BOOST_TEST(Contains(unknown.what(), "K4"));  // lists the allowed keys
  const InputError non_numeric = ErrorOf("observer: { type: eshsmo, beta1: two }");
  BOOST_TEST(non_numeric.value() == "'two'");
  BOOST_TEST(Contains(non_numeric.allowed(), "number"));
  const InputError negative = ErrorOf("observer: { type: eshsmo, beta2: -20 }");
  BOOST_TEST(negative.value() == "-20");
  BOOST_TEST(Contains(negative.allowed(), "> 0"));
  const InputError m2 = ErrorOf("controller: { type: fstsmc, m: 2 }");
  BOOST_TEST(Contains(m2.allowed(), "> 2"));
}

BOOST_AUTO_TEST_CASE(load_from_file_and_unreadable_file) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("uuvsmc_gains_yaml_test_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path);
    out << "observer:\n  type: ffteso\n  alpha: 0.6\n";
  }
  const GainsFile g = LoadGainsYaml(path.string());
  std::filesystem::remove(path);
  BOOST_TEST(g.observer_type == "ffteso");
  BOOST_TEST(g.ffteso.alpha == 0.6);
  try {
    (void)LoadGainsYaml(path.string());  // removed above
    BOOST_FAIL("no InputError for a missing file");
  } catch (const InputError& e) {
    BOOST_TEST(e.field() == "gains file");
    BOOST_TEST(e.value() == path.string());
  }
}

BOOST_AUTO_TEST_CASE(an_empty_document_a_second_document_and_a_list_key_are_bad_input) {
  // An empty or comment-only text is no longer "the paper's gains" (issue: silent defaults).
  for (const char* text : {"", "# nothing\n", "~\n"}) {
    try {
      (void)ParseGainsYaml(text);
      BOOST_FAIL("no InputError for an empty document");
    } catch (const InputError& e) {
      BOOST_TEST(std::string(e.what()) == "gains = (empty): a YAML mapping with the keys controller, observer");
    }
  }
  try {
    (void)ParseGainsYaml("controller: {type: fstsmc}\n---\ncontroller: {type: pid}\n");
    BOOST_FAIL("no InputError for a second document");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()) == "gains = a second YAML document at line 3: a YAML mapping with the keys "
                                        "controller, observer (one YAML document, no second ---)");
  }
  try {
    (void)ParseGainsYaml("controller: {type: fstsmc, [1, 2]: 3}\n");
    BOOST_FAIL("no InputError for a list as a key");
  } catch (const InputError& e) {
    BOOST_TEST(e.field() == "controller");
    BOOST_TEST(e.allowed() == "keys must be plain names");
  }
  // Keys once, by the helper the scenario parser uses: at the top level and in a section.
  BOOST_TEST(std::string(ErrorOf("controller: {type: fstsmc}\ncontroller: {type: pid}\n").what()) ==
             "controller = {type: pid}: each key at most once");
  BOOST_TEST(std::string(ErrorOf("observer: {type: eshsmo, type: ffteso}\n").what()) ==
             "observer.type = 'ffteso': each key at most once");
}

BOOST_AUTO_TEST_CASE(a_file_that_is_not_a_regular_file_is_named_under_the_callers_field) {
  BOOST_CHECK_EXCEPTION((void)LoadGainsYaml("/dev/null", "--gains"), InputError, [](const InputError& e) {
    return std::string(e.what()) == "--gains = /dev/null: a regular YAML gains file of at most 1048576 bytes "
                                    "(1 MiB); this is a character device";
  });
}

BOOST_AUTO_TEST_SUITE_END()

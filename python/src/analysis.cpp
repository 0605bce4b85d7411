// Python bindings of the analyses (docs/python.md): verify (the CLI's command, both modes), tune (tune::Tune with
// the CLI's option rules) and campaign (campaign::RunCampaign). Results go back as dicts of the JSON the CLI prints
// (verify) or of the result structs; the Python layer (uuvsmc/__init__.py) wraps them in small classes.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "common.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/tune_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::python {

namespace {

py::object JsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

/// A gains file for a Gains object without one: its YAML in a fresh file of the system's temporary directory,
/// removed when this goes out of scope.
class TemporaryGainsFile {
 public:
  explicit TemporaryGainsFile(const std::string& yaml) {
    std::random_device rd;
    for (int attempt = 0; attempt < 16 && path_.empty(); ++attempt) {
      const std::filesystem::path p =
          std::filesystem::temp_directory_path() / ("uuvsmc-py-gains-" + std::to_string(rd()) + ".yaml");
      if (std::filesystem::exists(p)) continue;
      std::ofstream out(p, std::ios::binary);
      out << yaml;
      out.close();
      if (!out) throw IoError(p.string(), "write", "cannot write the temporary gains file");
      path_ = p;
    }
    if (path_.empty()) throw IoError(std::filesystem::temp_directory_path().string(), "create", "no free temporary gains file name");
  }
  ~TemporaryGainsFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TemporaryGainsFile(const TemporaryGainsFile&) = delete;
  TemporaryGainsFile& operator=(const TemporaryGainsFile&) = delete;
  [[nodiscard]] std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

std::string PathText(const py::handle& p) {
  return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>();
}

/// verify(): `uuvsmc verify --json` for the same inputs; returns (exit code, the JSON text).
py::tuple Verify(const py::object& gains, const py::object& scenario, const py::object& vehicle, const std::string& mode,
                 const py::object& assume, const py::object& certificate) {
  cli::VerifyArgs args;
  args.json = true;
  args.mode = mode;
  std::optional<std::string> yaml;
  if (!gains.is_none()) {
    if (py::isinstance<PyGains>(gains)) {
      const auto& g = gains.cast<const PyGains&>();
      if (g.path.empty()) {
        yaml = io::GainsToYaml(g.gains);
      } else {
        args.gains = g.path;
      }
    } else if (py::isinstance<py::dict>(gains)) {
      yaml = io::GainsToYaml(io::ParseGainsYaml(DictToYaml(gains)));
    } else {
      args.gains = PathText(gains);
    }
  }
  if (!scenario.is_none()) args.scenario = PathText(scenario);
  if (!vehicle.is_none()) {
    args.vehicle = py::isinstance<PyVehicle>(vehicle) ? vehicle.cast<const PyVehicle&>().spec : PathText(vehicle);
    if (args.vehicle.empty()) {
      throw InputError("vehicle", "a Vehicle built from a dict",
                       "a built-in name or a vehicle file for verify (its constants are derived from the file)");
    }
  }
  if (!assume.is_none()) args.assume = PathText(assume);
  if (!certificate.is_none()) args.certificate = PathText(certificate);
  std::ostringstream out;
  std::ostringstream err;
  int code = 0;
  {
    py::gil_scoped_release release;
    std::optional<TemporaryGainsFile> file;
    if (yaml) {
      file.emplace(*yaml);
      args.gains = file->path();
    }
    code = cli::RunVerifyCommand(args, out, err);
  }
  return py::make_tuple(code, out.str(), yaml.has_value());
}

py::dict TermsDict(const tune::TrackingTerms& t) {
  py::dict d;
  d["rmse"] = py::array_t<double>(6, t.rmse.data());
  d["itse"] = py::array_t<double>(6, t.itse.data());
  d["total_variation"] = t.total_variation;
  d["smooth_saturation"] = t.smooth_saturation;
  d["saturation_fraction"] = t.saturation_fraction;
  return d;
}

PyGains ControllerOnly(const control::FstsmcGains& g) {
  PyGains out;
  out.gains.controller_type = "fstsmc";
  out.gains.fstsmc = g;
  out.gains.controller_given = true;
  return out;
}

/// tune(): `uuvsmc tune` without its files. `options` maps the CLI's option names (without "--", "-" as "_") to
/// values; each becomes the option's text and is resolved by cli::ResolveTuneOptions, the CLI's own code, so the
/// same values are accepted and refused with the same messages. Robust tuning and the PSO baseline run through the
/// CLI's cli::RunTuneVariant; the nominal solve through tune::Tune. `report` is what the CLI prints on stdout.
py::dict Tune(const py::object& scenario_arg, const py::object& vehicle, const py::dict& options, bool free_m,
              const py::object& progress) {
  cli::TuneArgs args;
  const std::pair<const char*, std::string*> fields[] = {
      {"objective", &args.objective},         {"constraints", &args.constraints},
      {"margin", &args.margin},               {"max_iter", &args.max_iter},
      {"threads", &args.threads},             {"thrust_fraction", &args.thrust_fraction},
      {"gradient", &args.gradient},           {"smoothing", &args.smoothing},
      {"smooth_clip", &args.smooth_clip},     {"smooth_tv", &args.smooth_tv},
      {"smooth_excess", &args.smooth_excess}, {"max_time", &args.max_time},
      {"robust", &args.robust},               {"robust_samples", &args.robust_samples},
      {"robust_holdout", &args.robust_holdout}, {"risk", &args.risk},
      {"method", &args.method},               {"evaluations", &args.evaluations},
      {"seed", &args.seed},                   {"fix", &args.fix},
      {"hessian", &args.hessian}};
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    std::string* field = nullptr;
    for (const auto& [n, f] : fields) {
      if (name == n) field = f;
    }
    if (field == nullptr) throw InputError("tune", name, "an option of uuvsmc tune");
    if (!value.is_none()) *field = name == "robust" ? PathText(value) : OptionText(value);
  }
  args.free_m = free_m;
  // A Scenario or Vehicle object is passed as itself; its name stands for it in the CLI's messages.
  std::optional<scenario::Scenario> scenario_object;
  if (py::isinstance<scenario::Scenario>(scenario_arg)) {
    scenario_object = scenario_arg.cast<scenario::Scenario>();
    args.scenario = scenario_object->name;
  } else if (!scenario_arg.is_none()) {
    args.scenario = PathText(scenario_arg);
  }
  std::optional<io::ResolvedVehicle> vehicle_object;
  if (py::isinstance<PyVehicle>(vehicle)) {
    const PyVehicle& v = vehicle.cast<const PyVehicle&>();
    args.vehicle = v.spec.empty() ? v.vehicle.vehicle.name : v.spec;
    if (v.spec.empty()) vehicle_object = v.vehicle;
  } else if (!vehicle.is_none()) {
    args.vehicle = PathText(vehicle);
  }
  const cli::ResolvedTune resolved = cli::ResolveTuneOptions(args, scenario_object ? &*scenario_object : nullptr,
                                                             vehicle_object ? &*vehicle_object : nullptr);
  const tune::TuneOptions& o = resolved.options;
  const std::string assumptions_text = io::TuneAssumptionsText(resolved.vehicle.vehicle.name, resolved.vehicle.source,
                                                               o, resolved.derived.provenance);
  std::exception_ptr callback_error;
  tune::ProgressCallback cb;
  if (!progress.is_none()) {
    cb = [&](const tune::IterationInfo& i) {
      if (callback_error) return;
      py::gil_scoped_acquire gil;
      try {
        py::dict d;
        d["iteration"] = i.iteration;
        d["objective"] = i.objective;
        d["constraint_violation"] = i.constraint_violation;
        d["dual_infeasibility"] = i.dual_infeasibility;
        d["evaluations"] = i.evaluations;
        d["projection"] = i.projection;
        progress(d);
      } catch (...) {
        callback_error = std::current_exception();
      }
    };
  }
  tune::TuneResult r;
  std::ostringstream report;
  {
    py::gil_scoped_release release;
    if (cli::IsTuneVariant(args)) {
      std::ostringstream variant_progress;  // the CLI's progress lines on stderr; `progress` is Ipopt's callback
      r = cli::RunTuneVariant(args, o, assumptions_text, report, variant_progress);
    } else {
      report << io::TuneHeaderText(o) << assumptions_text;
      r = tune::Tune(o, cb);
      report << io::TuneResultText(o, r);
    }
    report << io::TuneOutcomeText(r);
  }
  if (callback_error) std::rethrow_exception(callback_error);
  py::dict d;
  d["outcome"] = std::string(tune::ToString(r.outcome));
  d["outcome_reason"] = r.outcome_reason;
  d["accepted"] = r.accepted();
  d["passed"] = r.passed;
  d["failed"] = r.failed;
  d["time_limit_hit"] = r.time_limit_hit;
  d["objective_final_exact"] = r.objective_final_exact ? py::object(py::float_(*r.objective_final_exact)) : py::none();
  d["report"] = report.str();
  d["gains"] = ControllerOnly(r.gains);
  d["start"] = ControllerOnly(r.start);
  d["verified"] = r.verified;
  d["ipopt_status"] = r.ipopt_status;
  d["ipopt_status_text"] = r.ipopt_status_text;
  d["iterations"] = r.iterations;
  d["projection_iterations"] = r.projection_iterations;
  d["evaluations"] = r.evaluations;
  d["wall_time_s"] = r.wall_time_s;
  d["objective_start"] = r.objective_start;
  d["objective_final"] = r.objective_final;
  d["returned_best_feasible"] = r.returned_best_feasible;
  d["tracking_start"] = r.tracking_start ? py::object(TermsDict(*r.tracking_start)) : py::none();
  d["tracking_final"] = r.tracking_final ? py::object(TermsDict(*r.tracking_final)) : py::none();
  d["tracking_reference"] = r.tracking_reference ? py::object(TermsDict(*r.tracking_reference)) : py::none();
  d["constraint_min"] = r.constraints.min_value;
  py::list history;
  for (const tune::IterationInfo& i : r.history) {
    py::dict h;
    h["iteration"] = i.iteration;
    h["objective"] = i.objective;
    h["constraint_violation"] = i.constraint_violation;
    h["dual_infeasibility"] = i.dual_infeasibility;
    h["evaluations"] = i.evaluations;
    h["projection"] = i.projection;
    history.append(h);
  }
  d["history"] = history;
  d["certification_verdict"] = std::string(verify::ToString(r.certification.verdict));
  d["verification_all_hold"] = r.verification.all_hold;
  return d;
}

/// campaign(): `uuvsmc campaign FILE --out DIR --threads N [--resume]` without the signal handling.
py::dict Campaign(const py::object& file_arg, const py::object& out, const py::object& threads, bool resume) {
  const std::filesystem::path file = PathText(file_arg);
  campaign::CampaignOptions options;
  std::int64_t total = 0;
  campaign::CampaignOutcome o;
  {
    py::gil_scoped_release release;
    options.campaign_text = io::ReadInputFile(file, "CAMPAIGN", "YAML campaign file");
  }
  const campaign::CampaignSpec spec = campaign::ParseCampaignYaml(options.campaign_text, "CAMPAIGN", file.parent_path());
  if (!threads.is_none()) {
    options.threads =
        static_cast<int>(cli::ParseUnsigned("--threads", OptionText(threads), 1, 1024, "an integer in [1, 1024]"));
  }
  options.out = out.is_none() ? std::filesystem::path("out") / ("campaign-" + spec.name)
                              : std::filesystem::path(PathText(out));
  options.resume = resume;
  {
    py::gil_scoped_release release;
    o = campaign::RunCampaign(spec, options);
    total = o.total;
  }
  py::dict d;
  d["total"] = total;
  d["ran"] = o.ran;
  d["resumed"] = o.resumed;
  d["wall_s"] = o.wall_s;
  d["table"] = o.table;
  d["summary"] = JsonLoads(o.summary.dump());
  d["out"] = options.out.string();
  return d;
}

}  // namespace

void BindAnalysis(py::module_& m) {
  m.def("_verify", &Verify, py::arg("gains"), py::arg("scenario"), py::arg("vehicle"), py::arg("mode"),
        py::arg("assume"), py::arg("certificate"),
        "`uuvsmc verify --json` for the same inputs: (exit code, JSON text, gains given as an object).");
  m.def("_tune", &Tune, py::arg("scenario"), py::arg("vehicle"), py::arg("options"), py::arg("free_m"),
        py::arg("progress"), "`uuvsmc tune` (the CLI's option resolution and runs) without files; a dict of the result.");
  m.def("_campaign", &Campaign, py::arg("file"), py::arg("out"), py::arg("threads"), py::arg("resume"),
        "campaign::RunCampaign as `uuvsmc campaign`; a dict of the outcome.");
}

}  // namespace uuvsmc::python

/// @file
/// Writing results: trajectory.csv, metrics.json, and outputs as one transaction (docs/architecture.md
/// "Outputs"): the target is checked before any work starts (CheckOutputTarget), every file is written complete and
/// flushed into a staging directory beside the target (OutputSet), and moved into place only when all are, so a
/// failure at any point leaves the previous outputs byte-identical and nothing new.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::io {

/// Writes content to path atomically (a temporary path.tmp.PID in the same directory, flushed to disk with fsync,
/// renamed over path; removed on failure). Only a regular file (or nothing) is ever replaced.
/// @throws IoError naming path (not the temporary) with the system's reason when the directory cannot be written,
/// the disk is full, the rename fails, or path is something other than a regular file (a directory: "Is a
/// directory"; a device node, FIFO or socket: "not a regular file").
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

/// What an output target is: one file (`tune --out FILE`) or a directory of files (`simulate --out DIR`,
/// `reproduce --out DIR`).
enum class OutputKind { kFile, kDirectory };

/// Checks, before any work starts, that `target` can take the outputs, and leaves nothing behind: a directory
/// target that is missing is created (with its missing parents) to probe it and removed again; a probe file is
/// created, written and removed in the directory that will hold the outputs. `field` is what the user wrote
/// (e.g. "--out") and names the target in an InputError; `files` are the names (relative paths) a directory
/// target will hold, each of which must be a regular file or missing.
/// @throws InputError(field, target, …) when the target is there but of the wrong kind: a directory where a file
/// goes (also one of `files` taken by a directory), a file where a directory goes, a device node, FIFO or socket
/// (never replaced); for kFile also when the parent directory is missing.
/// @throws IoError naming target (never the probe's name) with the system's reason when a directory cannot be
/// created ("create directory") or the probe cannot be written ("write"): read-only, no permission, full disk.
void CheckOutputTarget(const std::filesystem::path& target, OutputKind kind, const std::string& field,
                       const std::vector<std::string>& files = {});

/// The outputs of one command, as one transaction. Each Add writes one file complete and flushed (fsync) into a
/// staging directory beside the target (on the same file system: inside the target directory when it exists,
/// else in its parent); Commit moves everything into place: a target directory that did not exist is the staging
/// directory renamed (atomic); into an existing directory each file is renamed over its old version only after
/// all are complete, and the old versions are restored if a rename fails. Destroyed without Commit (an exception,
/// a failed run), it removes the staging directory: nothing new is left and nothing old is changed.
/// Not thread-safe; one OutputSet per target.
class OutputSet {
 public:
  /// kFile: `target` is the file, and Add takes the empty relative path. kDirectory: `target` is the directory.
  OutputSet(std::filesystem::path target, OutputKind kind);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Stages `content` as target/relative (kFile: relative is empty). relative is a relative path without `..`;
  /// its folders are created in the staging directory. @throws IoError naming target/relative (the user's path)
  /// with the system's reason; std::invalid_argument for a relative path that is absolute, has `..`, is given
  /// twice, or does not match the kind.
  void Add(const std::filesystem::path& relative, const std::string& content);

  /// Stages a file that the caller writes itself while the work goes on (trajectory.csv streamed during a run):
  /// returns the staging path to create and write; FinishStaged(relative) then flushes it to disk and adds it to
  /// the set. A file begun but not finished is discarded with the set. @throws as Add.
  [[nodiscard]] std::filesystem::path BeginStaged(const std::filesystem::path& relative);
  /// @throws IoError naming target/relative when the staged file cannot be flushed; std::logic_error when it was
  ///         not begun.
  void FinishStaged(const std::filesystem::path& relative);

  /// Moves every staged file into place (see the class comment); at most once. @throws IoError naming the user's
  /// path that could not be replaced (an existing entry of the wrong kind: a directory where a file goes is "Is a
  /// directory", a file where a folder goes "Not a directory", a device node "not a regular file"), after undoing
  /// what it had moved.
  void Commit();

 private:
  void EnsureStaging();
  void Discard() noexcept;
  /// Checks `relative` against the kind and the files staged so far; the user's path of the file.
  std::filesystem::path CheckRelative(const std::filesystem::path& relative) const;
  /// The staging path of `relative`, its folders created. @throws IoError naming `user_path`.
  std::filesystem::path StagedPath(const std::filesystem::path& relative, const std::filesystem::path& user_path);

  std::filesystem::path target_;
  OutputKind kind_;
  std::filesystem::path staging_;                 ///< empty until the first Add
  std::vector<std::filesystem::path> created_;    ///< missing parents of target_ created for staging (to undo)
  std::vector<std::filesystem::path> files_;      ///< staged relative paths, in order
  std::vector<std::filesystem::path> begun_;      ///< begun by BeginStaged, not yet finished
  bool target_existed_{false};
  bool committed_{false};
};

/// CSV of the log, one row per `every` control samples (and always the last). Columns (every angular quantity in
/// degrees, with the suffix _deg, _deg_s or _deg_s2; everything else SI; docs/outputs.md): t, η, η_d, e, v_r, v_f,
/// v̂_f, τ_MD, τ̂_MD, τ_cmd, τ_applied, u1…un (one per thruster of the rows' layout; none for an empty log),
/// saturated_mask, and with `quaternion` (a run of sim::AttitudeKind::kQuaternion) q_w, q_x, q_y, q_z last. The
/// header row names every column.
[[nodiscard]] std::string TrajectoryCsv(const std::vector<sim::LogRow>& log, int every, bool quaternion = false);

/// Everything a report records besides the metrics: the run's identity and settings.
struct RunDescription {
  std::string scenario;
  std::string controller;
  std::string observer;
  std::string integrator;
  double dt{0.0};
  double t_end{0.0};
  double rtol{0.0};
  double atol{0.0};
  int observer_substeps{1};
  std::uint64_t seed{0};
  std::string attitude{"euler"};  ///< the plant's attitude coordinates: euler or quaternion (sim::AttitudeKind)
  std::string gains_yaml;    ///< the gains used, as YAML text
  std::string readings;      ///< the paper readings used (one line each)
  /// The resolved experiment, recorded in full in metrics.json's "experiment" member (ExperimentJson).
  scenario::Scenario resolved_scenario;  ///< every field as run (after --dt, --t-end, … were applied)
  registry::GainSet gains;               ///< controller_type / observer_type are the kinds that ran
  sim::SimOptions options;               ///< the integrator settings
  /// The nominal vehicle (the controller's and observer's model; also the plant's when plant_vehicle is empty),
  /// recorded in full as metrics.json "vehicle" (and by name in "experiment"); absent: no record.
  std::optional<ResolvedVehicle> vehicle;
  /// The plant's vehicle when it differs (model mismatch), as integrated (any perturbation applied), recorded as
  /// "plant_vehicle" with the perturbation's ratios.
  std::optional<ResolvedVehicle> plant_vehicle;
  model::VehiclePerturbation plant_perturbation;
};

/// The "experiment" member of metrics.json: {"scenario": every field of the resolved scenario as values (SI,
/// angles in rad), "vehicle": {"name"}, "gains": {"controller": {"type", every field of that kind's gains},
/// "observer": {…}} (the fields of the registry's tables, with their YAML keys), "integrator": every setting of
/// sim::SimOptions}. @throws InputError for a controller or observer kind that is not registered.
[[nodiscard]] std::string ExperimentJson(const RunDescription& run);

/// metrics.json in the documented schema (docs/architecture.md), plus "status", "build", "settings", "experiment",
/// "convergence_time_alt", "final_error" and "observer_error.disturbance_rmse_force". Convergence times that are
/// not defined are null.
[[nodiscard]] std::string MetricsJson(const RunDescription& run, const metrics::RunMetrics& m,
                                      const metrics::MetricsOptions& options, const sim::RunResult& result);

}  // namespace uuvsmc::io

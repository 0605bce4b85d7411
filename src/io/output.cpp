#include "uuvsmc/io/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/sim/log_sinks.hpp"

namespace uuvsmc::io {
namespace {

using nlohmann::json;

json ToJson(const Vector6& v) { return json(std::vector<double>(v.data(), v.data() + 6)); }

/// A matrix as its list of rows.
template <typename Derived>
json RowsJson(const Eigen::MatrixBase<Derived>& a) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(a.cols()));
    for (Eigen::Index c = 0; c < a.cols(); ++c) row[static_cast<std::size_t>(c)] = a(r, c);
    rows.push_back(row);
  }
  return rows;
}

/// A resolved vehicle in full (the keys of docs/vehicles.md; matrices as rows), with its source.
json VehicleJson(const ResolvedVehicle& r) {
  const model::VehicleParams& p = r.vehicle.params;
  json thrusters = json::array();
  for (const model::Thruster& t : r.vehicle.layout.thrusters()) {
    thrusters.push_back({{"position", RowsJson(t.position.transpose())[0]},
                         {"direction", RowsJson(t.direction.transpose())[0]},
                         {"min", t.min_thrust},
                         {"max", t.max_thrust},
                         {"weight", t.weight}});
  }
  return {{"name", r.vehicle.name},
          {"source", r.source},
          {"description", r.vehicle.description},
          {"mass", p.mass},
          {"inertia", RowsJson(p.inertia_cg)},
          {"r_g", RowsJson(p.r_g.transpose())[0]},
          {"r_b", RowsJson(p.r_b.transpose())[0]},
          {"g", p.gravity},
          {"weight", p.weight},
          {"buoyancy", p.buoyancy},
          {"added_mass", RowsJson(p.added_mass)},
          {"linear_damping", RowsJson(p.linear_damping)},
          {"quadratic_damping", ToJson(p.quadratic_damping)},
          {"thrusters", thrusters}};
}
json ToJson(const ThrusterVector& v) { return json(std::vector<double>(v.data(), v.data() + v.size())); }
json ToJson(const Vector12& v) { return json(std::vector<double>(v.data(), v.data() + 12)); }
json ToJson(const metrics::Array6& a) {
  json out = json::array();
  for (const auto& x : a) out.push_back(x ? json(*x) : json(nullptr));
  return out;
}

}  // namespace

namespace {

/// What a file-system entry of mode `mode` is, for messages ("a character device").
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Creates `path` (which must not exist), writes `content` and flushes it to disk; 0 or the errno of the call
/// that failed (the file is removed then).
int WriteNewFileSynced(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  const auto fail = [&](int error_number) {
    ::close(fd);
    ::unlink(path.c_str());
    return error_number;
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return fail(errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(path.c_str());
    return e;
  }
  return 0;
}

/// Flushes a directory's entries (a rename into it) to disk; best effort, as not every file system can.
void SyncDirectory(const std::filesystem::path& dir) noexcept {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

std::filesystem::path ParentOrDot(const std::filesystem::path& p) {
  return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}

std::string Suffix() { return std::to_string(::getpid()); }

/// `p` without trailing separators ("out/" → "out"), so that its parent and name are those of the directory.
std::filesystem::path WithoutTrailingSeparator(std::filesystem::path p) {
  while (p.has_parent_path() && p.filename().empty() && p.parent_path() != p) p = p.parent_path();
  return p;
}

/// Creates, writes and removes a probe file in the existing directory `dir`; 0 or the errno.
int ProbeDirectory(const std::filesystem::path& dir) {
  const std::string probe = (dir / (".uuvsmc-probe." + Suffix())).string();
  const int e = WriteNewFileSynced(probe, "p");
  if (e == 0) ::unlink(probe.c_str());
  return e;
}

/// The missing directories of `dir`, outermost first, up to its nearest existing ancestor, which must be a
/// directory. @throws IoError naming `user_path` ("create directory") otherwise.
std::vector<std::filesystem::path> MissingDirectories(const std::filesystem::path& dir,
                                                      const std::filesystem::path& user_path) {
  std::vector<std::filesystem::path> missing;
  std::filesystem::path p = dir;
  struct stat st{};
  while (!p.empty() && ::lstat(p.c_str(), &st) != 0) {
    if (errno != ENOENT) throw IoError::FromErrno(user_path.string(), "create directory", errno);
    missing.push_back(p);
    p = p.parent_path();
  }
  const std::filesystem::path ancestor = p.empty() ? std::filesystem::path(".") : p;
  if (::stat(ancestor.c_str(), &st) != 0) throw IoError::FromErrno(user_path.string(), "create directory", errno);
  if (!S_ISDIR(st.st_mode)) throw IoError::FromErrno(user_path.string(), "create directory", ENOTDIR);
  return {missing.rbegin(), missing.rend()};
}

/// Creates `dirs` in order (outermost first); on failure removes those it created and throws IoError naming
/// `user_path`. Returns the directories created.
std::vector<std::filesystem::path> CreateDirectories(const std::vector<std::filesystem::path>& dirs,
                                                     const std::filesystem::path& user_path) {
  std::vector<std::filesystem::path> created;
  for (const auto& d : dirs) {
    if (::mkdir(d.c_str(), 0777) != 0) {
      const int e = errno;
      for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
      throw IoError::FromErrno(user_path.string(), "create directory", e);
    }
    created.push_back(d);
  }
  return created;
}

void RemoveDirectories(const std::vector<std::filesystem::path>& created) noexcept {
  for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  // POSIX calls rather than a stream: each failure has its errno, which the error reports as the reason.
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw IoError::FromErrno(path.string(), "write", EISDIR);
    throw IoError(path.string(), "write", "not a regular file (" + KindOf(st.st_mode) + ", never replaced)");
  }
  const std::string tmp = path.string() + ".tmp." + Suffix();
  if (const int e = WriteNewFileSynced(tmp, content); e != 0) throw IoError::FromErrno(path.string(), "write", e);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw IoError::FromErrno(path.string(), "write", e);
  }
  SyncDirectory(ParentOrDot(path));
}

void CheckOutputTarget(const std::filesystem::path& target, OutputKind kind, const std::string& field,
                       const std::vector<std::string>& files) {
  struct stat st{};
  if (kind == OutputKind::kFile) {
    const std::filesystem::path dir = ParentOrDot(target);
    if (target.filename().empty() || ::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      throw InputError(field, target.string(), "a file name in an existing directory");
    }
    if (::stat(target.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) throw InputError(field, target.string(), "a file name (it is a directory)");
      if (!S_ISREG(st.st_mode)) {
        throw InputError(field, target.string(),
                         "a regular file (it is " + KindOf(st.st_mode) + ", which is never replaced)");
      }
    }
    if (const int e = ProbeDirectory(dir); e != 0) throw IoError::FromErrno(target.string(), "write", e);
    return;
  }
  const std::filesystem::path dir = WithoutTrailingSeparator(target);
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw InputError(field, target.string(), "a directory (it is " + KindOf(st.st_mode) + ")");
    }
    for (const std::string& name : files) {
      const std::filesystem::path path = dir / name;
      if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        throw InputError(field, target.string(),
                         "a directory whose " + name + " is a regular file or missing (it is " +
                             KindOf(st.st_mode) + ", which is never replaced)");
      }
    }
    if (const int e = ProbeDirectory(dir); e != 0) throw IoError::FromErrno(target.string(), "write in", e);
    return;
  }
  if (errno != ENOENT) throw IoError::FromErrno(target.string(), "create directory", errno);
  // Missing: create it (and its missing parents) to learn whether it can be, probe it, and remove it again, so
  // that a run that fails later leaves no empty directory behind.
  const std::vector<std::filesystem::path> created = CreateDirectories(MissingDirectories(dir, target), target);
  const int e = ProbeDirectory(dir);
  RemoveDirectories(created);
  if (e != 0) throw IoError::FromErrno(target.string(), "write in", e);
}

OutputSet::OutputSet(std::filesystem::path target, OutputKind kind)
    : target_(kind == OutputKind::kDirectory ? WithoutTrailingSeparator(std::move(target)) : std::move(target)),
      kind_(kind) {}

OutputSet::~OutputSet() {
  if (!committed_) Discard();
}

void OutputSet::Discard() noexcept {
  if (!staging_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
    staging_.clear();
  }
  RemoveDirectories(created_);
  created_.clear();
}

void OutputSet::EnsureStaging() {
  if (!staging_.empty()) return;
  struct stat st{};
  const std::string name = ".uuvsmc-staging." + Suffix();
  if (kind_ == OutputKind::kDirectory && ::stat(target_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    target_existed_ = true;
    staging_ = target_ / name;  // inside the target: the same file system as the files it replaces
  } else {
    // Beside the target, in its parent (created if missing, and removed again if nothing is committed).
    const std::filesystem::path parent = ParentOrDot(target_);
    created_ = CreateDirectories(MissingDirectories(parent, target_), target_);
    target_existed_ = false;
    std::string leaf(1, '.');  // built by appends: GCC 12's -Wrestrict misfires on "." + string
    leaf.append(target_.filename().string()).append(name);
    staging_ = parent / leaf;
  }
  if (::mkdir(staging_.c_str(), 0777) != 0) {
    const int e = errno;
    staging_.clear();
    RemoveDirectories(created_);
    created_.clear();
    throw IoError::FromErrno(target_.string(), kind_ == OutputKind::kFile ? "write" : "write in", e);
  }
}

std::filesystem::path OutputSet::CheckRelative(const std::filesystem::path& relative) const {
  if (committed_) throw std::logic_error("OutputSet::Add after Commit");
  if (kind_ == OutputKind::kFile ? !relative.empty() : relative.empty()) {
    throw std::invalid_argument("OutputSet::Add: relative path " + relative.string() + " does not fit the kind");
  }
  if (relative.is_absolute()) throw std::invalid_argument("OutputSet::Add: absolute path " + relative.string());
  for (const auto& part : relative) {
    if (part == "..") throw std::invalid_argument("OutputSet::Add: '..' in " + relative.string());
  }
  for (const auto* list : {&files_, &begun_}) {
    for (const auto& f : *list) {
      if (f == relative) throw std::invalid_argument("OutputSet::Add: " + relative.string() + " given twice");
    }
  }
  return kind_ == OutputKind::kFile ? target_ : target_ / relative;
}

std::filesystem::path OutputSet::StagedPath(const std::filesystem::path& relative,
                                            const std::filesystem::path& user_path) {
  EnsureStaging();
  const std::filesystem::path staged = kind_ == OutputKind::kFile ? staging_ / target_.filename() : staging_ / relative;
  std::error_code ec;
  std::filesystem::create_directories(staged.parent_path(), ec);
  if (ec) throw IoError(user_path.string(), "write", ec.message());
  return staged;
}

void OutputSet::Add(const std::filesystem::path& relative, const std::string& content) {
  const std::filesystem::path user_path = CheckRelative(relative);
  const std::filesystem::path staged = StagedPath(relative, user_path);
  if (const int e = WriteNewFileSynced(staged.string(), content); e != 0) {
    throw IoError::FromErrno(user_path.string(), "write", e);
  }
  files_.push_back(relative);
}

std::filesystem::path OutputSet::BeginStaged(const std::filesystem::path& relative) {
  const std::filesystem::path user_path = CheckRelative(relative);
  const std::filesystem::path staged = StagedPath(relative, user_path);
  begun_.push_back(relative);
  return staged;
}

void OutputSet::FinishStaged(const std::filesystem::path& relative) {
  const auto it = std::find(begun_.begin(), begun_.end(), relative);
  if (it == begun_.end()) throw std::logic_error("OutputSet::FinishStaged: " + relative.string() + " not begun");
  const std::filesystem::path user_path = kind_ == OutputKind::kFile ? target_ : target_ / relative;
  const std::filesystem::path staged = kind_ == OutputKind::kFile ? staging_ / target_.filename() : staging_ / relative;
  const int fd = ::open(staged.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError::FromErrno(user_path.string(), "write", errno);
  const int sync_error = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  if (sync_error != 0) throw IoError::FromErrno(user_path.string(), "write", sync_error);
  begun_.erase(it);
  files_.push_back(relative);
}

void OutputSet::Commit() {
  if (committed_) throw std::logic_error("OutputSet::Commit twice");
  if (files_.empty()) {
    committed_ = true;
    Discard();
    return;
  }
  if (kind_ == OutputKind::kDirectory && !target_existed_) {
    // The whole directory at once: the staging directory, complete, becomes the target.
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      throw IoError::FromErrno(target_.string(), "create directory", errno);  // the destructor cleans up
    }
    staging_.clear();
    created_.clear();
    committed_ = true;
    SyncDirectory(ParentOrDot(target_));
    return;
  }
  // File by file, each moved only after all are complete. First every destination is checked (nothing is changed
  // yet), then each old file is kept as a hard link in the staging directory before its replacement, so that a
  // failed rename can put back everything moved before it.
  const auto destination = [&](const std::filesystem::path& rel) {
    return kind_ == OutputKind::kFile ? target_ : target_ / rel;
  };
  const auto staged = [&](const std::filesystem::path& rel) {
    return kind_ == OutputKind::kFile ? staging_ / target_.filename() : staging_ / rel;
  };
  for (const auto& rel : files_) {
    const std::filesystem::path dest = destination(rel);
    // Every folder on the way must be a directory or missing.
    std::filesystem::path folder = target_;
    for (const auto& part : rel.parent_path()) {
      folder /= part;
      struct stat st{};
      if (::stat(folder.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) {
        throw IoError::FromErrno(dest.string(), "write", ENOTDIR);
      }
    }
    struct stat st{};  // followed, as the rename replaces a link to a regular file (and a dangling link)
    if (::stat(dest.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      if (S_ISDIR(st.st_mode)) throw IoError::FromErrno(dest.string(), "write", EISDIR);
      throw IoError(dest.string(), "write", "not a regular file (" + KindOf(st.st_mode) + ", never replaced)");
    }
  }
  struct Moved {
    std::filesystem::path dest;
    std::filesystem::path backup;  ///< empty: there was no old file
  };
  std::vector<Moved> moved;
  std::vector<std::filesystem::path> made;  // folders created in the target
  const std::filesystem::path backups = staging_ / ".uuvsmc-old";
  const auto undo = [&]() noexcept {
    for (auto it = moved.rbegin(); it != moved.rend(); ++it) {
      if (it->backup.empty()) {
        ::unlink(it->dest.c_str());
      } else {
        ::rename(it->backup.c_str(), it->dest.c_str());
      }
    }
    RemoveDirectories(made);
  };
  int index = 0;
  for (const auto& rel : files_) {
    const std::filesystem::path dest = destination(rel);
    try {
      const std::vector<std::filesystem::path> folders = CreateDirectories(MissingDirectories(dest.parent_path(), dest), dest);
      made.insert(made.end(), folders.begin(), folders.end());
    } catch (const IoError&) {
      undo();
      throw;
    }
    Moved m{dest, {}};
    struct stat st{};
    if (::lstat(dest.c_str(), &st) == 0) {
      std::error_code ec;
      std::filesystem::create_directories(backups, ec);
      m.backup = backups / std::to_string(index);
      if (ec || ::link(dest.c_str(), m.backup.c_str()) != 0) m.backup.clear();  // no hard links: no way back
    }
    if (::rename(staged(rel).c_str(), dest.c_str()) != 0) {
      const int e = errno;
      if (!m.backup.empty()) ::unlink(m.backup.c_str());
      undo();
      throw IoError::FromErrno(dest.string(), "write", e);
    }
    moved.push_back(m);
    ++index;
  }
  committed_ = true;
  created_.clear();  // they hold the outputs now
  for (const auto& m : moved) SyncDirectory(m.dest.parent_path());
  Discard();  // the staging directory with the old versions
}

std::string TrajectoryCsv(const std::vector<sim::LogRow>& log, int every, bool quaternion) {
  std::string out;
  out.reserve(log.size() / static_cast<std::size_t>(std::max(every, 1)) * 1200 + 4096);
  // The formatter is the sim's, shared with sim::StreamingCsvLog; one column u_i per thruster of the rows.
  sim::AppendCsvHeader(&out, log.empty() ? 0 : static_cast<int>(log.front().u.size()), quaternion);
  const std::size_t step = static_cast<std::size_t>(std::max(every, 1));
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (k % step != 0 && k + 1 != log.size()) continue;
    sim::AppendCsvRow(log[k], &out, quaternion);
  }
  return out;
}

namespace {

json SignalJson(const scenario::Signal6& s) {
  return {{"offset", ToJson(s.offset)},       {"amplitude", ToJson(s.amplitude)}, {"frequency", ToJson(s.frequency)},
          {"phase", ToJson(s.phase)},         {"phase2", ToJson(s.phase2)},       {"product", s.product}};
}

/// A YAML node as JSON: mappings and sequences as such, a scalar as a number when it reads as one (the paths write
/// numbers in shortest round-trip form), else as a string.
json YamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    json out = json::object();
    for (const auto& kv : node) out[kv.first.as<std::string>()] = YamlToJson(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    json out = json::array();
    for (const auto& item : node) out.push_back(YamlToJson(item));
    return out;
  }
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    double value = 0.0;
    if (YAML::convert<double>::decode(node, value) && text != "true" && text != "false") return value;
    return text;
  }
  return nullptr;
}

json ScenarioJson(const scenario::Scenario& s) {
  json out = {{"name", s.name},
              {"description", s.description},
              {"units", "SI; angles and angular rates in rad and rad/s; frequencies and omega in rad/s"},
              // The path's own parameters (scenario::ReferencePath::ToYaml, angles in rad), as JSON.
              {"reference", s.reference ? YamlToJson(YAML::Load(s.reference->ToYaml())) : json(nullptr)},
              {"current", SignalJson(s.current)},
              {"disturbance", SignalJson(s.disturbance)},
              {"noise_sigma", ToJson(s.noise_sigma)},
              {"eta0", ToJson(s.eta0)},
              {"v_r0", ToJson(s.v_r0)},
              {"t_end", s.t_end},
              {"dt", s.dt},
              {"observer_substeps", s.observer_substeps}};
  // An open-loop run records its schedule (signals::Schedule::ToYaml: the values, or the table's file).
  if (s.open_loop) out["open_loop"] = YamlToJson(YAML::Load(s.open_loop->ToYaml()));
  return out;
}

/// {"type": kind, key: value, …} over the registry's field table of `kind`.
json GainsSectionJson(const registry::GainsKind& kind, const registry::GainSet& g) {
  json out = {{"type", std::string(kind.name)}};
  for (const registry::GainField& f : kind.fields) {
    const std::string key(f.key);
    switch (f.shape) {
      case registry::FieldShape::kScalar: out[key] = f.get_scalar(g); break;
      case registry::FieldShape::kPerDof: out[key] = ToJson(f.get_per_dof(g)); break;
      case registry::FieldShape::kEnum: out[key] = std::string(f.choices[f.get_choice(g)]); break;
    }
  }
  return out;
}

json OptionsJson(const sim::SimOptions& o) {
  std::string integrator;
  for (const registry::IntegratorEntry& e : registry::Integrators()) {
    if (e.kind == o.integrator) integrator = std::string(e.name);
  }
  return {{"name", integrator},
          {"cvode_method", o.cvode_method == sim::CvodeMethod::kAdams ? "adams" : "bdf"},
          {"rtol", o.rtol},
          {"atol", o.atol},
          {"rk4_substeps", o.rk4_substeps},
          {"cvode_max_steps", o.cvode_max_steps},
          {"divergence",
           {{"position", o.divergence.position},
            {"angle", o.divergence.angle},
            {"linear_velocity", o.divergence.linear_velocity},
            {"angular_velocity", o.divergence.angular_velocity}}},
          {"log_every", o.log_every},
          {"seed", o.seed},
          {"vf_dot_feed", o.vf_dot_feed == sim::SimOptions::VfDotFeed::kPeriodAverage ? "period_average"
                                                                                      : "last_substep"}};
}

json ExperimentObject(const RunDescription& run) {
  const registry::GainsKind* controller = registry::FindController(run.gains.controller_type);
  if (controller == nullptr) {
    throw InputError("controller.type", run.gains.controller_type,
                     "one of " + registry::Names(registry::Controllers(), ", "));
  }
  const registry::GainsKind* observer = registry::FindObserver(run.gains.observer_type);
  if (observer == nullptr) {
    throw InputError("observer.type", run.gains.observer_type,
                     "one of " + registry::Names(registry::Observers(), ", "));
  }
  return {{"scenario", ScenarioJson(run.resolved_scenario)},
          {"vehicle", {{"name", run.vehicle ? run.vehicle->vehicle.name : std::string("paper")}}},
          {"gains", {{"controller", GainsSectionJson(*controller, run.gains)},
                     {"observer", GainsSectionJson(*observer, run.gains)}}},
          {"integrator", OptionsJson(run.options)}};
}

}  // namespace

std::string ExperimentJson(const RunDescription& run) { return ExperimentObject(run).dump(2) + "\n"; }

std::string MetricsJson(const RunDescription& run, const metrics::RunMetrics& m,
                        const metrics::MetricsOptions& options, const sim::RunResult& result) {
  json j;
  j["scenario"] = run.scenario;
  j["controller"] = run.controller;
  j["observer"] = run.observer;
  j["integrator"] = run.integrator;
  j["dt"] = run.dt;
  j["t_end"] = run.t_end;
  j["status"] = {{"code", sim::ToString(result.status.code)},
                 {"t", result.status.t},
                 {"message", result.status.message}};
  j["tracking"] = {{"rmse", ToJson(m.tracking.rmse)},
                   {"convergence_time", ToJson(m.tracking.convergence_time)},
                   {"convergence_time_alt", ToJson(m.tracking.convergence_time_alt)},
                   {"steady_state_error", ToJson(m.tracking.steady_state_error)},
                   {"final_error", ToJson(m.tracking.final_error)},
                   {"units", "m for x, y, z; deg for phi, theta, psi"},
                   {"settling_band", options.settling_band},
                   {"settling_band_alt", options.settling_band_alt},
                   {"steady_state_fraction", options.steady_state_fraction}};
  if (m.observer) {
    j["observer_error"] = {{"current_rmse", ToJson(m.observer->current_rmse)},
                           {"disturbance_rmse", ToJson(m.observer->disturbance_rmse)},
                           {"disturbance_rmse_force", ToJson(m.observer->disturbance_rmse_force)},
                           {"units", "current m/s, rad/s; disturbance m/s^2, rad/s^2 (force: N, N m)"}};
  }
  j["thrust"] = {{"saturation_fraction", m.thrust.saturation_fraction},
                 {"total_variation_per_s", ToJson(m.thrust.total_variation_per_s)},
                 {"energy", m.thrust.energy}};
  j["integrator_stats"] = {{"steps", result.stats.steps},
                           {"rhs_evals", result.stats.rhs_evals},
                           {"error_test_failures", result.stats.error_test_failures},
                           {"nonlinear_convergence_failures", result.stats.nonlinear_convergence_failures},
                           {"reinitialisations", result.stats.reinitialisations}};
  j["wall_time_s"] = result.wall_time_s;
  j["settings"] = {{"rtol", run.rtol},
                   {"atol", run.atol},
                   {"observer_substeps", run.observer_substeps},
                   {"seed", run.seed},
                   {"attitude", run.attitude},
                   {"gains_yaml", run.gains_yaml},
                   {"readings", run.readings}};
  j["experiment"] = ExperimentObject(run);
  if (run.vehicle) j["vehicle"] = VehicleJson(*run.vehicle);
  if (run.plant_vehicle) {
    j["plant_vehicle"] = VehicleJson(*run.plant_vehicle);
    const model::VehiclePerturbation& r = run.plant_perturbation;
    j["plant_vehicle"]["perturbation"] = {{"mass", r.mass},
                                          {"inertia", r.inertia},
                                          {"added_mass", r.added_mass},
                                          {"linear_damping", r.linear_damping},
                                          {"quadratic_damping", r.quadratic_damping}};
  }
  j["build"] = {{"version", build_info::kVersion},
                {"git", build_info::kGitDescribe},
                {"build_type", build_info::kBuildType},
                {"compiler", build_info::kCompiler}};
  return j.dump(2) + "\n";
}

}  // namespace uuvsmc::io

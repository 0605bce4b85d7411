// Runs the uuvsmc executable in a child process and captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace uuvsmc::test {

struct CliResult {
  int exit_code{-1};
  std::string out;
  std::string err;
};

inline std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to `p` as it is (binary), replacing the file.
inline void Write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

/// Runs `uuvsmc ARGS` (ARGS is shell text) with the working directory `cwd`; `env` (shell text, e.g.
/// "NAME=value ") is put before the command.
inline CliResult RunCli(const std::string& args, const std::filesystem::path& cwd, const std::string& env = "") {
  const std::filesystem::path out_file = cwd / ".cli_stdout";
  const std::filesystem::path err_file = cwd / ".cli_stderr";
  const std::string command = "cd '" + cwd.string() + "' && " + env + "'" + std::string(UUVSMC_CLI_PATH) + "' " + args +
                              " >'" + out_file.string() + "' 2>'" + err_file.string() + "'";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadAll(out_file);
  r.err = ReadAll(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return r;
}

/// A fresh, empty scratch directory under the system temp dir, removed on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("uuvsmc_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Number of entries (files and folders, recursively) below dir.
inline int CountEntries(const std::filesystem::path& dir) {
  int n = 0;
  for (auto it = std::filesystem::recursive_directory_iterator(dir); it != std::filesystem::recursive_directory_iterator();
       ++it) {
    ++n;
  }
  return n;
}

/// Number of lines (newline characters) in `text`.
inline int CountLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

/// Every entry below `dir` (hidden ones too), relative path → "file:" + content for a regular file, "<directory>"
/// or "<other>" otherwise; the CLI's own capture files (.cli_stdout, .cli_stderr) left out. Two equal snapshots
/// mean the tree is byte-identical.
inline std::map<std::string, std::string> Snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel == ".cli_stdout" || rel == ".cli_stderr") continue;
    if (e.is_directory()) {
      s[rel] = "<directory>";
    } else if (e.is_regular_file()) {
      s[rel] = "file:" + ReadAll(e.path());
    } else {
      s[rel] = "<other>";
    }
  }
  return s;
}

}  // namespace uuvsmc::test

#include "uuvsmc/io/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::io {
namespace {

/// Closes the descriptor on every way out.
class Fd {
 public:
  explicit Fd(int fd) noexcept : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_;
};

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string Reason(int error_number) { return std::generic_category().message(error_number); }

}  // namespace

std::string ReadInputFile(const std::filesystem::path& path, const std::string& field, const std::string& what) {
  const std::string shown = EscapeBytes(path.string());
  const std::string limit = "at most " + std::to_string(kMaxInputFileBytes) + " bytes (1 MiB)";
  const std::string allowed = "a regular " + what + " of " + limit;
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(field, shown, "a readable " + what + " (" + Reason(errno) + ")");
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(field, shown, "a readable " + what + " (" + Reason(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw InputError(field, shown, allowed + "; this is " + KindOf(st.st_mode));
  if (st.st_size > static_cast<off_t>(kMaxInputFileBytes)) {
    throw InputError(field, shown, allowed + "; this one has " + std::to_string(st.st_size) + " bytes");
  }
  // Read at most one byte past the limit: a file that grew after fstat is refused, not read without end.
  std::string text(static_cast<std::size_t>(st.st_size) + 1, '\0');
  std::size_t size = 0;
  while (size < kMaxInputFileBytes + 1) {
    if (size == text.size()) text.resize(kMaxInputFileBytes + 1);
    const ssize_t n = ::read(fd.get(), text.data() + size, text.size() - size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(field, shown, "a readable " + what + " (" + Reason(errno) + ")");
    if (n == 0) break;
    size += static_cast<std::size_t>(n);
  }
  if (size > kMaxInputFileBytes) throw InputError(field, shown, allowed + "; this one grew past the limit");
  text.resize(size);
  if (text.empty()) throw InputError(field, shown, "a non-empty " + what + " (the file is empty)");
  if (!IsValidUtf8(text)) throw InputError(field, shown, "a " + what + " in UTF-8 (it holds bytes that are not)");
  return text;
}

bool IsValidUtf8(std::string_view text) noexcept {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int extra = 0;
    unsigned lo = 0x80;
    unsigned hi = 0xBF;  // the allowed range of the second byte (RFC 3629, Table 3-7 of Unicode)
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
    } else if (c == 0xE0) {
      extra = 2, lo = 0xA0;
    } else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) {
      extra = 2;
    } else if (c == 0xED) {
      extra = 2, hi = 0x9F;  // no surrogates
    } else if (c == 0xF0) {
      extra = 3, lo = 0x90;
    } else if (c >= 0xF1 && c <= 0xF3) {
      extra = 3;
    } else if (c == 0xF4) {
      extra = 3, hi = 0x8F;  // nothing above U+10FFFF
    } else {
      return false;  // a continuation byte first, an overlong lead (C0, C1) or F5..FF
    }
    if (n - i <= static_cast<std::size_t>(extra)) return false;
    const auto second = static_cast<unsigned char>(text[i + 1]);
    if (second < lo || second > hi) return false;
    for (int k = 2; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if (b < 0x80 || b > 0xBF) return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

std::string EscapeBytes(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  const bool utf8 = IsValidUtf8(text);
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 0x20 && c < 0x7F) || (utf8 && c >= 0x80)) {
      out += ch;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    }
  }
  return out;
}

void RequireUtf8(const std::string& field, std::string_view value) {
  if (!IsValidUtf8(value)) throw InputError(field, EscapeBytes(value), "valid UTF-8 text");
}

}  // namespace uuvsmc::io

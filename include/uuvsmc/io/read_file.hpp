/// @file
/// The one way a user's input file (a gains file, a scenario YAML) is read, and the UTF-8 rule for the user's
/// strings (docs/architecture.md "Resource limits"). A file must be a regular file (a directory, FIFO, device node
/// or socket is refused, also through a symlink) of 1 to kMaxInputFileBytes bytes; it is opened with
/// O_RDONLY | O_NONBLOCK | O_CLOEXEC, so a FIFO with no writer never blocks, checked with fstat and read with
/// that limit, so /dev/zero or a file that grows while read never exhausts memory.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace uuvsmc::io {

/// The largest input file read: 1 MiB (1 048 576 bytes), for every YAML file the CLI accepts.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 20;

/// The whole content of the user's file `path`.
/// @throws InputError (field, path, what is allowed) when it cannot be opened (with the system's reason), is not
///         a regular file (naming what it is), is empty, holds more than kMaxInputFileBytes bytes, cannot be read,
///         or is not valid UTF-8. `field` is what the user wrote ("--gains", "SCENARIO", "--scenario"); `what`
///         names the file in the message ("YAML gains file").
[[nodiscard]] std::string ReadInputFile(const std::filesystem::path& path, const std::string& field,
                                        const std::string& what);

/// True when `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
[[nodiscard]] bool IsValidUtf8(std::string_view text) noexcept;

/// `text` for a one-line message: control characters written as \xHH, and, when `text` is not valid UTF-8, every
/// byte outside printable ASCII too (valid UTF-8 text keeps its characters).
[[nodiscard]] std::string EscapeBytes(std::string_view text);

/// @throws InputError (field, the escaped value, "valid UTF-8 text") when `value` is not valid UTF-8.
void RequireUtf8(const std::string& field, std::string_view value);

}  // namespace uuvsmc::io

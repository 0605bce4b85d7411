// io/read_file.hpp: the one reader of the user's input files (a regular file of 1 to 1 048 576 bytes, opened
// without blocking, read with that limit, in UTF-8) and the UTF-8 validator, checked against nlohmann::json's
// own UTF-8 decoder (a second implementation: dump() throws on every ill-formed sequence).
#include <sys/stat.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"

namespace {

using uuvsmc::InputError;
using uuvsmc::io::EscapeBytes;
using uuvsmc::io::IsValidUtf8;
using uuvsmc::io::kMaxInputFileBytes;
using uuvsmc::io::ReadInputFile;

/// nlohmann::json's verdict on `text` (strict error handler: type_error 316 for invalid UTF-8).
bool NlohmannAccepts(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

std::string ErrorText(const std::filesystem::path& p) {
  try {
    (void)ReadInputFile(p, "--gains", "YAML gains file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Scratch {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("uuvsmc_read_file_" + std::to_string(::getpid()));
  Scratch() { std::filesystem::create_directories(dir); }
  ~Scratch() { std::filesystem::remove_all(dir); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

}  // namespace

BOOST_AUTO_TEST_SUITE(read_file)

BOOST_AUTO_TEST_CASE(the_size_limit_is_1_mib_exactly) {
  BOOST_TEST(kMaxInputFileBytes == 1048576u);
  Scratch s;
  const auto at = s.dir / "at.yaml";
  const auto over = s.dir / "over.yaml";
  { std::ofstream(at) << std::string(kMaxInputFileBytes, 'a'); }
  { std::ofstream(over) << std::string(kMaxInputFileBytes + 1, 'a'); }
  BOOST_TEST(ReadInputFile(at, "--gains", "YAML gains file").size() == kMaxInputFileBytes);
  BOOST_TEST(ErrorText(over) == "--gains = " + over.string() +
                                    ": a regular YAML gains file of at most 1048576 bytes (1 MiB); this one has "
                                    "1048577 bytes");
}

BOOST_AUTO_TEST_CASE(what_is_not_a_regular_file_is_named_and_never_read) {
  Scratch s;
  const auto fifo = s.dir / "fifo";
  BOOST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);  // no writer: a blocking open would never return
  const std::string limit = ": a regular YAML gains file of at most 1048576 bytes (1 MiB); this is ";
  BOOST_TEST(ErrorText(fifo) == "--gains = " + fifo.string() + limit + "a FIFO");
  BOOST_TEST(ErrorText(s.dir) == "--gains = " + s.dir.string() + limit + "a directory");
  BOOST_TEST(ErrorText("/dev/zero") == "--gains = /dev/zero" + limit + "a character device");
  const auto missing = s.dir / "missing.yaml";
  BOOST_TEST(ErrorText(missing) ==
             "--gains = " + missing.string() + ": a readable YAML gains file (No such file or directory)");
  const auto empty = s.dir / "empty.yaml";
  { std::ofstream{empty}; }
  BOOST_TEST(ErrorText(empty) == "--gains = " + empty.string() + ": a non-empty YAML gains file (the file is empty)");
  const auto latin1 = s.dir / "latin1.yaml";
  { std::ofstream(latin1) << "name: caf\xe9\n"; }
  BOOST_TEST(ErrorText(latin1) ==
             "--gains = " + latin1.string() + ": a YAML gains file in UTF-8 (it holds bytes that are not)");
}

BOOST_AUTO_TEST_CASE(utf8_validator_agrees_with_hand_picked_sequences) {
  // RFC 3629 §4 examples and the edges of Table 3-7 (Unicode 15, "Well-Formed UTF-8 Byte Sequences").
  BOOST_TEST(IsValidUtf8(""));
  BOOST_TEST(IsValidUtf8("A\xe2\x89\xa2\xce\x91."));           // A≢Α.
  BOOST_TEST(IsValidUtf8("\xed\x95\x9c\xea\xb5\xad\xec\x96\xb4"));  // 한국어
  BOOST_TEST(IsValidUtf8("\xef\xbb\xbf\xf0\xa3\x8e\xb4"));      // BOM, U+233B4
  BOOST_TEST(IsValidUtf8("\xf4\x8f\xbf\xbf"));                  // U+10FFFF
  BOOST_TEST(IsValidUtf8("\xed\x9f\xbf"));                      // U+D7FF
  BOOST_TEST(!IsValidUtf8("\xf4\x90\x80\x80"));                 // U+110000
  BOOST_TEST(!IsValidUtf8("\xed\xa0\x80"));                     // U+D800, a surrogate
  BOOST_TEST(!IsValidUtf8("\xc0\xaf"));                         // overlong '/'
  BOOST_TEST(!IsValidUtf8("\xe0\x80\xaf"));                     // overlong '/'
  BOOST_TEST(!IsValidUtf8("\xf0\x80\x80\xaf"));                 // overlong '/'
  BOOST_TEST(!IsValidUtf8("\x80"));                             // a lone continuation byte
  BOOST_TEST(!IsValidUtf8("\xe2\x89"));                         // truncated
  BOOST_TEST(!IsValidUtf8("\xff"));
}

BOOST_AUTO_TEST_CASE(utf8_validator_agrees_with_nlohmann_json) {
  // Every 1- and 2-byte string, and 200 000 random 1- to 6-byte strings biased to bytes >= 0x80.
  for (int a = 0; a < 256; ++a) {
    const std::string one(1, static_cast<char>(a));
    BOOST_TEST(IsValidUtf8(one) == NlohmannAccepts(one), a);
    for (int b = 0; b < 256; ++b) {
      const std::string two{static_cast<char>(a), static_cast<char>(b)};
      if (IsValidUtf8(two) != NlohmannAccepts(two)) BOOST_TEST(false, a << " " << b);
    }
  }
  std::mt19937 rng(20240241);
  std::uniform_int_distribution<int> len(1, 6);
  std::uniform_int_distribution<int> byte(0x70, 0xff);
  int disagreements = 0;
  int valid = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string s(static_cast<std::size_t>(len(rng)), '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    const bool ours = IsValidUtf8(s);
    valid += ours ? 1 : 0;
    disagreements += ours != NlohmannAccepts(s) ? 1 : 0;
  }
  BOOST_TEST(disagreements == 0);
  BOOST_TEST(valid > 1000);  // the sample reaches the multi-byte forms, not only ASCII
}

BOOST_AUTO_TEST_CASE(escape_keeps_utf8_and_writes_other_bytes_as_hex) {
  BOOST_TEST(EscapeBytes("caf\xc3\xa9") == "caf\xc3\xa9");
  BOOST_TEST(EscapeBytes("caf\xe9") == "caf\\xe9");
  BOOST_TEST(EscapeBytes("a\nb") == "a\\x0ab");
}

BOOST_AUTO_TEST_SUITE_END()

// Every reference to a Markdown document in the repository resolves: the file exists, a cited section
// (`docs/equations.md §7.4`, `§3.1–3.2`, `§5.2, §8.3`) is a numbered heading of that file (`## 7.` / `### 7.4 …`),
// and an anchor (`paper_errors.md#model-and-…`) is the GitHub slug of one of its headings. No file points outside the
// repository to the background material. A second case feeds the resolver a small in-memory tree with a broken
// reference, a missing section and a missing anchor, and asserts that each is reported with its file:line.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// One reference found in a text: where it is, the document it resolves to, and what it cites in it.
struct DocRef {
  std::string file;                   ///< repository-relative path of the citing file
  int line{0};                        ///< 1-based
  std::string token;                  ///< as written, e.g. "docs/reproduction.md"
  std::string target;                 ///< repository-relative path of the cited document
  std::vector<std::string> sections;  ///< cited section numbers, e.g. {"3.1", "3.2"}
  std::string anchor;                 ///< cited anchor without '#', or empty
};

/// The numbered headings and heading slugs of one Markdown document.
struct Headings {
  std::set<std::string> numbers;  ///< "7", "7.4", … (trailing '.' dropped)
  std::set<std::string> slugs;    ///< GitHub-style anchors of every heading
};

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-'; }
bool IsPathChar(char c) { return IsNameChar(c) || c == '.' || c == '/'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// "a/b/../c" → "a/c"; "" if the path climbs above the repository root.
std::string Normalize(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (parts.empty()) return "";
      parts.pop_back();
    } else {
      parts.push_back(part);
    }
  }
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "/") + p;
  return out;
}

std::string DirOf(std::string_view rel_path) {
  const std::size_t slash = rel_path.rfind('/');
  return slash == std::string_view::npos ? std::string() : std::string(rel_path.substr(0, slash));
}

/// The repository-relative document a token names, or nothing if the token is not a document reference of the
/// kinds checked: a path starting with `../` or `./` (relative to the citing file), one starting with `docs/`,
/// `proofs/`, `verification/` or `benchmarks/` (relative to the root), and a bare file name written inside docs/ or
/// proofs/ (relative to the citing file). Output names in a usage line (`out/…`, `OUT…`) are not references.
std::optional<std::string> ResolveTarget(std::string_view citing_file, const std::string& token) {
  const std::string dir = DirOf(citing_file);
  if (token.starts_with("../") || token.starts_with("./")) {
    const std::string resolved = Normalize(dir + "/" + token);
    return resolved.empty() ? std::optional<std::string>(token) : resolved;
  }
  static constexpr std::array<std::string_view, 4> kRoots = {"docs/", "proofs/", "verification/", "benchmarks/"};
  for (std::string_view root : kRoots) {
    if (token.starts_with(root)) return Normalize(token);
  }
  if (token.find('/') == std::string::npos && (dir == "docs" || dir == "proofs")) return dir + "/" + token;
  return std::nullopt;
}

/// Reads a section number "7", "7.4", "4.1.2" at text[*pos]; advances *pos past it (not past a trailing '.').
std::optional<std::string> ReadSectionNumber(std::string_view text, std::size_t* pos) {
  std::size_t p = *pos;
  if (p >= text.size() || !IsDigit(text[p])) return std::nullopt;
  std::size_t end = p;
  while (end < text.size() && IsDigit(text[end])) ++end;
  while (end + 1 < text.size() && text[end] == '.' && IsDigit(text[end + 1])) {
    ++end;
    while (end < text.size() && IsDigit(text[end])) ++end;
  }
  *pos = end;
  return std::string(text.substr(p, end - p));
}

bool ConsumeLiteral(std::string_view text, std::size_t* pos, std::string_view literal) {
  if (text.substr(*pos).starts_with(literal)) {
    *pos += literal.size();
    return true;
  }
  return false;
}

/// The sections cited right after a reference: " §N.M", then any continuation "–N.M", "–§N.M", "-N.M", ", §N.M"
/// or " and §N.M". Closing backticks, brackets and parentheses between the name and " §" are skipped.
std::vector<std::string> ReadSections(std::string_view line, std::size_t pos) {
  std::vector<std::string> out;
  while (pos < line.size() && (line[pos] == '`' || line[pos] == ')' || line[pos] == ']')) ++pos;
  std::size_t p = pos;
  while (p < line.size() && line[p] == ' ') ++p;
  if (p == pos || !ConsumeLiteral(line, &p, "§")) return out;
  std::optional<std::string> number = ReadSectionNumber(line, &p);
  while (number) {
    out.push_back(*number);
    number.reset();
    std::size_t q = p;
    if (ConsumeLiteral(line, &q, "–") || ConsumeLiteral(line, &q, "-")) {
      ConsumeLiteral(line, &q, "§");
    } else if (!(ConsumeLiteral(line, &q, ", §") || ConsumeLiteral(line, &q, " and §"))) {
      break;
    }
    number = ReadSectionNumber(line, &q);
    if (number) p = q;
  }
  return out;
}

/// Every document reference in one file's text (see ResolveTarget for what counts).
std::vector<DocRef> FindDocRefs(std::string_view citing_file, std::string_view text) {
  std::vector<DocRef> refs;
  int line_number = 0;
  std::size_t line_start = 0;
  while (line_start <= text.size()) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = text.size();
    const std::string_view line = text.substr(line_start, line_end - line_start);
    ++line_number;
    for (std::size_t hit = line.find(".md"); hit != std::string_view::npos; hit = line.find(".md", hit + 1)) {
      const std::size_t after = hit + 3;
      if (after < line.size() && IsNameChar(line[after])) continue;  // ".mdx", ".md_file"
      std::size_t begin = hit;
      while (begin > 0 && IsPathChar(line[begin - 1])) --begin;
      if (begin == hit || !IsNameChar(line[hit - 1])) continue;  // "*.md", "/.md"
      const std::string token(line.substr(begin, after - begin));
      const std::optional<std::string> target = ResolveTarget(citing_file, token);
      if (!target) continue;
      DocRef ref{std::string(citing_file), line_number, token, *target, {}, {}};
      if (after < line.size() && line[after] == '#') {
        std::size_t end = after + 1;
        while (end < line.size() && IsNameChar(line[end])) ++end;
        ref.anchor = std::string(line.substr(after + 1, end - after - 1));
      } else {
        ref.sections = ReadSections(line, after);
      }
      refs.push_back(std::move(ref));
    }
    line_start = line_end + 1;
  }
  return refs;
}

/// GitHub's heading anchor: lower-case, spaces to '-', ASCII punctuation other than '-' and '_' dropped, and the
/// common non-ASCII punctuation of these documents (dashes, arrows, ×, quotes) dropped; other characters kept.
std::string GithubSlug(std::string_view heading) {
  static constexpr std::array<std::string_view, 9> kDropped = {"—", "–", "→", "←", "×", "’", "“", "”", "…"};
  std::string out;
  for (std::size_t i = 0; i < heading.size();) {
    const auto c = static_cast<unsigned char>(heading[i]);
    if (c >= 0x80) {
      bool dropped = false;
      for (std::string_view d : kDropped) {
        if (heading.substr(i).starts_with(d)) {
          i += d.size();
          dropped = true;
          break;
        }
      }
      if (!dropped) out += heading[i++];
      continue;
    }
    if (std::isalnum(c) != 0) {
      out += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      out += '-';
    } else if (c == '-' || c == '_') {
      out += static_cast<char>(c);
    }
    ++i;
  }
  return out;
}

/// Headings of a Markdown text (ATX `#` headings outside ``` fences).
Headings ParseHeadings(std::string_view markdown) {
  Headings out;
  bool in_fence = false;
  std::size_t start = 0;
  while (start <= markdown.size()) {
    std::size_t end = markdown.find('\n', start);
    if (end == std::string_view::npos) end = markdown.size();
    std::string_view line = markdown.substr(start, end - start);
    start = end + 1;
    if (line.starts_with("```")) {
      in_fence = !in_fence;
      continue;
    }
    if (in_fence || !line.starts_with('#')) continue;
    std::size_t p = line.find_first_not_of('#');
    if (p == std::string_view::npos || line[p] != ' ') continue;
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.remove_suffix(1);
    const std::string_view title = line.substr(p + 1);
    out.slugs.insert(GithubSlug(title));
    std::size_t q = 0;
    const std::optional<std::string> number = ReadSectionNumber(title, &q);
    if (!number) continue;
    if (q < title.size() && title[q] == '.') ++q;
    if (q == title.size() || title[q] == ' ') out.numbers.insert(*number);
  }
  return out;
}

/// One problem, as "file:line: message".
std::vector<std::string> CheckRefs(const std::vector<DocRef>& refs,
                                   const std::function<std::optional<std::string>(const std::string&)>& read_doc) {
  std::vector<std::string> problems;
  std::map<std::string, std::optional<Headings>> cache;
  for (const DocRef& ref : refs) {
    auto it = cache.find(ref.target);
    if (it == cache.end()) {
      const std::optional<std::string> text = read_doc(ref.target);
      it = cache.emplace(ref.target, text ? std::optional<Headings>(ParseHeadings(*text)) : std::nullopt).first;
    }
    const std::string where = ref.file + ":" + std::to_string(ref.line) + ": ";
    if (!it->second) {
      problems.push_back(where + "'" + ref.token + "': no file " + ref.target);
      continue;
    }
    for (const std::string& section : ref.sections) {
      if (!it->second->numbers.contains(section)) {
        problems.push_back(where + "'" + ref.token + " §" + section + "': no heading " + section + " in " + ref.target);
      }
    }
    if (!ref.anchor.empty() && !it->second->slugs.contains(ref.anchor)) {
      problems.push_back(where + "'" + ref.token + "#" + ref.anchor + "': no heading with that anchor in " +
                         ref.target);
    }
  }
  return problems;
}

/// Mentions of the background material outside the repository. The needles are assembled so that this file does
/// not contain them.
std::vector<std::string> FindOutsideMentions(std::string_view citing_file, std::string_view text) {
  const std::string dots = "..";
  const std::array<std::string, 3> needles = {dots + "/shared", "/work" + std::string("/shared"), dots + "/paper"};
  std::vector<std::string> problems;
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    ++line_number;
    for (const std::string& needle : needles) {
      if (line.find(needle) != std::string_view::npos) {
        problems.push_back(std::string(citing_file) + ":" + std::to_string(line_number) + ": mentions '" + needle +
                           "'");
      }
    }
    start = end + 1;
  }
  return problems;
}

std::optional<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The repository's text files under the scanned roots (build*/ and .git skipped, files with NUL bytes skipped).
std::map<std::string, std::string> RepositoryTexts(const fs::path& root) {
  std::map<std::string, std::string> texts;
  const auto add = [&](const fs::path& path) {
    std::optional<std::string> text = ReadFile(path);
    if (!text || text->find('\0') != std::string::npos) return;
    texts.emplace(fs::relative(path, root).generic_string(), std::move(*text));
  };
  for (const char* top : {"README.md", "CMakeLists.txt"}) add(root / top);
  for (const char* dir : {"src", "include", "tests", "proofs", "verification", "benchmarks", "scripts", "cmake",
                          "docs"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (auto it = fs::recursive_directory_iterator(root / dir); it != fs::recursive_directory_iterator(); ++it) {
      const std::string name = it->path().filename().string();
      if (it->is_directory() && (name.starts_with("build") || name == ".git")) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file()) add(it->path());
    }
  }
  return texts;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "\n  " + l;
  return out;
}

// The in-memory fixtures are assembled from pieces ("docs/a" + kMd) so that this file itself contains no broken
// reference for the repository scan to find.
const std::string kMd = ".md";

}  // namespace

BOOST_AUTO_TEST_SUITE(doc_refs)

BOOST_AUTO_TEST_CASE(every_document_reference_in_the_repository_resolves) {
  const fs::path root = UUVSMC_SOURCE_DIR;
  const std::map<std::string, std::string> texts = RepositoryTexts(root);
  // The scan must see the tree: the main documents and a good share of references.
  BOOST_TEST_REQUIRE(texts.contains("docs/equations.md"));
  BOOST_TEST_REQUIRE(texts.contains("docs/baselines.md"));
  BOOST_TEST_REQUIRE(texts.contains("src/verify/verify.cpp"));

  std::vector<DocRef> refs;
  std::vector<std::string> outside;
  for (const auto& [path, text] : texts) {
    std::vector<DocRef> found = FindDocRefs(path, text);
    refs.insert(refs.end(), found.begin(), found.end());
    std::vector<std::string> mentions = FindOutsideMentions(path, text);
    outside.insert(outside.end(), mentions.begin(), mentions.end());
  }
  const auto sectioned = std::count_if(refs.begin(), refs.end(), [](const DocRef& r) { return !r.sections.empty(); });
  BOOST_TEST(refs.size() >= 250u);
  BOOST_TEST(sectioned >= 200);

  const std::vector<std::string> problems =
      CheckRefs(refs, [&](const std::string& target) { return ReadFile(root / target); });
  BOOST_TEST(problems.empty(), "unresolved document references:" << Joined(problems));
  BOOST_TEST(outside.empty(), "references outside the repository:" << Joined(outside));
}

BOOST_AUTO_TEST_CASE(resolver_reports_a_missing_file_a_missing_section_and_a_missing_anchor) {
  const std::map<std::string, std::string> docs = {
      {"docs/a" + kMd,
       "# A\n\n## 1. One\n\n### 1.2 Sub part\n\n```\n## 9. Not a heading (in a fence)\n```\n"
       "## Model and simulation readings (not stability checks)\n"},
  };
  const auto read = [&](const std::string& target) -> std::optional<std::string> {
    const auto it = docs.find(target);
    return it == docs.end() ? std::nullopt : std::optional<std::string>(it->second);
  };

  // The parts: headings, slugs, target resolution, section lists.
  const Headings h = ParseHeadings(docs.at("docs/a" + kMd));
  BOOST_TEST((h.numbers == std::set<std::string>{"1", "1.2"}));
  BOOST_TEST(h.slugs.contains("model-and-simulation-readings-not-stability-checks"));
  BOOST_TEST(h.slugs.contains("12-sub-part"));
  BOOST_TEST(GithubSlug("7.4 Eq. (46), reconstructed **[C]/[V]**") == "74-eq-46-reconstructed-cv");
  BOOST_TEST(ResolveTarget("verification/README.md", "../docs/a" + kMd).value() == "docs/a" + kMd);
  BOOST_TEST(ResolveTarget("docs/x" + kMd, "a" + kMd).value() == "docs/a" + kMd);
  BOOST_TEST(ResolveTarget("src/x.cpp", "docs/a" + kMd).value() == "docs/a" + kMd);
  BOOST_TEST(!ResolveTarget("src/x.cpp", "a" + kMd).has_value());    // bare names outside docs/, proofs/
  BOOST_TEST(!ResolveTarget("docs/x" + kMd, "out/a" + kMd).has_value());  // an output path, not a document
  BOOST_TEST((ReadSections(" §1.2–1.3, §4 and §5.1 [C]", 0) == std::vector<std::string>{"1.2", "1.3", "4", "5.1"}));
  BOOST_TEST((ReadSections("` §1.", 0) == std::vector<std::string>{"1"}));
  BOOST_TEST(ReadSections(" (§ numbers below)", 0).empty());

  // A small tree: src/x.cpp cites a good section, a missing section, a missing file and an anchor of each kind.
  const std::string source = "// ok: docs/a" + kMd + " §1.2 and docs/a" + kMd + " §1\n" +
                             "// missing section: docs/a" + kMd + " §1.3\n" +
                             "// missing file: docs/b" + kMd + " §1\n" +
                             "// in a fence only: docs/a" + kMd + " §9\n" +
                             "// anchors: docs/a" + kMd + "#model-and-simulation-readings-not-stability-checks, " +
                             "docs/a" + kMd + "#nowhere\n" + "// not a reference: out/b" + kMd + ", *" + kMd + "\n";
  const std::vector<DocRef> refs = FindDocRefs("src/x.cpp", source);
  BOOST_TEST_REQUIRE(refs.size() == 7u);
  BOOST_TEST(refs[0].line == 1);
  BOOST_TEST((refs[0].sections == std::vector<std::string>{"1.2"}));
  BOOST_TEST(refs[4].target == "docs/a" + kMd);

  const std::vector<std::string> problems = CheckRefs(refs, read);
  const std::vector<std::string> expected = {
      "src/x.cpp:2: 'docs/a" + kMd + " §1.3': no heading 1.3 in docs/a" + kMd,
      "src/x.cpp:3: 'docs/b" + kMd + "': no file docs/b" + kMd,
      "src/x.cpp:4: 'docs/a" + kMd + " §9': no heading 9 in docs/a" + kMd,
      "src/x.cpp:5: 'docs/a" + kMd + "#nowhere': no heading with that anchor in docs/a" + kMd,
  };
  BOOST_TEST((problems == expected), "reported:" << Joined(problems));

  // Mentions of material outside the repository, assembled from pieces.
  const std::string outside = std::string("ok\nsee ..") + "/paper/x.txt and /work" + "/shared" + "/docs\n";
  const std::vector<std::string> mentions = FindOutsideMentions("docs/x" + kMd, outside);
  BOOST_TEST(mentions.size() == 2u);
  BOOST_TEST(mentions[0].starts_with("docs/x" + kMd + ":2: "));
}

BOOST_AUTO_TEST_SUITE_END()

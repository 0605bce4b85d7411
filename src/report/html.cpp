// The page around the data document, the embedded assets, and --figures through headless Chromium.
#include <fmt/format.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "bundle.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/report/report.hpp"

// Defined by the generated report_assets.S (CMakeLists.txt): the bytes of each asset, NUL-terminated.
extern "C" const char uuvsmc_report_plotly_basic_js[];
extern "C" const char uuvsmc_report_plotly_basic_js_end[];
extern "C" const char uuvsmc_report_plotly_cartesian_js[];
extern "C" const char uuvsmc_report_plotly_cartesian_js_end[];
extern "C" const char uuvsmc_report_plotly_gl3d_js[];
extern "C" const char uuvsmc_report_plotly_gl3d_js_end[];
extern "C" const char uuvsmc_report_renderer_js[];
extern "C" const char uuvsmc_report_css[];

namespace uuvsmc::report {
namespace {

std::string EscapeHtml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string UnescapeHtml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static constexpr std::array<std::pair<const char*, char>, 5> kEntities{
        {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}}};
    bool matched = false;
    for (const auto& [name, ch] : kEntities) {
      const std::size_t n = std::strlen(name);
      if (s.compare(i, n, name) == 0) {
        out += ch;
        i += n - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += '&';
  }
  return out;
}

std::string DecodeBase64(std::string_view in) {
  std::string out;
  unsigned value = 0;
  int bits = 0;
  for (const char c : in) {
    int d = -1;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    else if (c >= '0' && c <= '9') d = c - '0' + 52;
    else if (c == '+') d = 62;
    else if (c == '/') d = 63;
    if (d < 0) continue;  // padding, whitespace
    value = (value << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xffU);
    }
  }
  return out;
}

std::string DecodePercent(std::string_view in) {
  std::string out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '%' && i + 2 < in.size()) {
      out += static_cast<char>(std::stoi(std::string(in.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += in[i];
    }
  }
  return out;
}

/// The bytes of a data: URL (base64 or percent-encoded).
std::string DecodeDataUrl(const std::string& url) {
  const std::size_t comma = url.find(',');
  if (url.rfind("data:", 0) != 0 || comma == std::string::npos) return {};
  const std::string_view head(url.data(), comma);
  const std::string_view body(url.data() + comma + 1, url.size() - comma - 1);
  return head.find(";base64") != std::string_view::npos ? DecodeBase64(body) : DecodePercent(body);
}

std::string FindChromiumPath() {
  if (const char* env = std::getenv("UUVSMC_CHROMIUM"); env != nullptr && *env != '\0') {
    return ::access(env, X_OK) == 0 ? std::string(env) : std::string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    for (const char* name : {"chromium", "chromium-browser"}) {
      const std::string candidate = dirs.substr(begin, end - begin) + "/" + name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    begin = end + 1;
  }
  return {};
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// A scratch folder of the PDF pages, removed with everything in it.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "uuvsmc-figures-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw IoError::FromErrno(pattern, "create directory", errno);
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The figure's SVG as a one-page PDF of its own size (width × height CSS px): headless Chromium prints a page that
/// holds only the SVG (its text stays text) with --print-to-pdf. Empty when Chromium writes no PDF.
std::string PrintPdf(const std::string& chromium, const ScratchFolder& scratch, const std::string& id,
                     const std::string& svg, int width, int height) {
  const std::filesystem::path html = scratch.path() / (id + ".html");
  const std::filesystem::path pdf = scratch.path() / (id + ".pdf");
  {
    std::ofstream out(html, std::ios::binary);
    out << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>@page { size: " << width << "px " << height
        << "px; margin: 0 } html, body { margin: 0; padding: 0 } svg { display: block }</style></head><body>" << svg
        << "</body></html>\n";
    if (!out) throw IoError::FromErrno(html.string(), "write", errno);
  }
  const std::string command = ShellQuote(chromium) +
                              " --headless --no-sandbox --disable-gpu --no-first-run --no-default-browser-check "
                              "--disable-extensions --no-pdf-header-footer --print-to-pdf=" +
                              ShellQuote(pdf.string()) + " " + ShellQuote("file://" + html.string()) +
                              " >/dev/null 2>&1";
  const int status = std::system(command.c_str());  // judged by the file it leaves
  (void)status;
  std::ifstream in(pdf, std::ios::binary);
  if (!in) return {};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.rfind("%PDF", 0) == 0 ? bytes : std::string();
}

}  // namespace

const char* ToString(PlotlyBundle bundle) noexcept {
  switch (bundle) {
    case PlotlyBundle::kBasic: return "basic";
    case PlotlyBundle::kCartesian: return "cartesian";
    case PlotlyBundle::kGl3d: return "gl3d";
  }
  return "?";
}

const std::set<std::string>& PlotlyTraceTypes(PlotlyBundle bundle) {
  // Plotly.PlotSchema.get().traces of each bundle (plotly's lib/index-basic.js, index-cartesian.js, index-gl3d.js).
  static const std::set<std::string> kBasic{"bar", "pie", "scatter"};
  static const std::set<std::string> kCartesian{
      "bar", "box", "contour", "heatmap", "histogram", "histogram2d", "histogram2dcontour", "image", "pie", "scatter",
      "scatterternary", "violin"};
  static const std::set<std::string> kGl3d{"cone",      "isosurface", "mesh3d",  "scatter",
                                           "scatter3d", "streamtube", "surface", "volume"};
  switch (bundle) {
    case PlotlyBundle::kBasic: return kBasic;
    case PlotlyBundle::kCartesian: return kCartesian;
    case PlotlyBundle::kGl3d: return kGl3d;
  }
  return kBasic;
}

PlotlyBundle ChoosePlotlyBundle(const std::set<std::string>& trace_types) {
  for (const PlotlyBundle bundle : {PlotlyBundle::kBasic, PlotlyBundle::kCartesian, PlotlyBundle::kGl3d}) {
    const std::set<std::string>& have = PlotlyTraceTypes(bundle);
    bool covers = true;
    for (const std::string& type : trace_types) covers = covers && have.count(type) > 0;
    if (covers) return bundle;
  }
  std::string types;
  for (const std::string& type : trace_types) types += (types.empty() ? "" : ", ") + type;
  throw std::logic_error("uuvsmc report: no embedded plotly.js bundle (basic, cartesian, gl3d) draws every trace "
                         "type of the page (" + types + ")");
}

std::string_view PlotlyJs(PlotlyBundle bundle) noexcept {
  const auto span = [](const char* begin, const char* end) {
    return std::string_view(begin, static_cast<std::size_t>(end - begin));
  };
  switch (bundle) {
    case PlotlyBundle::kBasic: return span(uuvsmc_report_plotly_basic_js, uuvsmc_report_plotly_basic_js_end);
    case PlotlyBundle::kCartesian:
      return span(uuvsmc_report_plotly_cartesian_js, uuvsmc_report_plotly_cartesian_js_end);
    case PlotlyBundle::kGl3d: return span(uuvsmc_report_plotly_gl3d_js, uuvsmc_report_plotly_gl3d_js_end);
  }
  return {};
}

std::set<std::string> TraceTypes(const nlohmann::json& doc) {
  std::set<std::string> types;
  const auto sections = doc.find("sections");
  if (sections == doc.end() || !sections->is_array()) return types;
  for (const nlohmann::json& section : *sections) {
    const auto items = section.find("items");
    if (items == section.end() || !items->is_array()) continue;
    for (const nlohmann::json& item : *items) {
      const auto figure = item.find("figure");
      if (figure == item.end()) continue;
      const auto traces = figure->find("traces");
      if (traces == figure->end() || !traces->is_array()) continue;
      for (const nlohmann::json& trace : *traces) {
        const auto type = trace.find("type");
        types.insert(type != trace.end() && type->is_string() ? type->get<std::string>() : std::string("scatter"));
      }
    }
  }
  return types;
}

std::string WrapHtml(const std::string& title, const std::string& data_json, PlotlyBundle bundle) {
  // '<' never stands outside a JSON string, and inside one \u003c is the same character: the data cannot close
  // its <script> element.
  std::string data;
  data.reserve(data_json.size());
  for (const char c : data_json) {
    if (c == '<') {
      data += "\\u003c";
    } else {
      data += c;
    }
  }
  std::string html;
  const std::string_view plotly = PlotlyJs(bundle);
  html.reserve(plotly.size() + data.size() + 65536);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + EscapeHtml(title) + "</title>\n<style>\n";
  html += uuvsmc_report_css;
  html += "</style>\n<script id=\"uuvsmc-plotly\" data-bundle=\"";
  html += ToString(bundle);
  html += "\">\n";
  html += plotly;
  html += "\n</script>\n</head>\n<body>\n<div id=\"app\"></div>\n";
  html += "<script id=\"uuvsmc-data\" type=\"application/json\">";
  html += data;
  html += "</script>\n<script>\n";
  html += uuvsmc_report_renderer_js;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

std::string FindChromium(const std::string& field, const std::string& value) {
  std::string chromium = FindChromiumPath();
  if (chromium.empty()) {
    const char* env = std::getenv("UUVSMC_CHROMIUM");
    throw InputError(field, value,
                     std::string("headless Chromium to draw the figures, which is missing (") +
                         (env != nullptr && *env != '\0' ? "UUVSMC_CHROMIUM = " + std::string(env) + " is not executable"
                                                         : std::string("no chromium on PATH")) +
                         "): install the Debian package chromium (scripts/setup.sh) or set UUVSMC_CHROMIUM");
  }
  return chromium;
}

std::size_t WriteFigures(const std::filesystem::path& html_path, const std::filesystem::path& dir,
                         const std::string& field) {
  const std::string chromium = FindChromium(field, dir.string());
  const std::string url = "file://" + std::filesystem::absolute(html_path).lexically_normal().string() + "#export";
  const std::string command =
      ShellQuote(chromium) +
      " --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader "
      "--no-first-run --no-default-browser-check --disable-extensions --virtual-time-budget=120000 "
      "--run-all-compositor-stages-before-draw --dump-dom " +
      ShellQuote(url) + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw IoError::FromErrno(chromium, "run", errno);
  std::string dom;
  std::array<char, 65536> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) dom.append(buffer.data(), n);
  ::pclose(pipe);
  const std::string open = "<pre id=\"uuvsmc-export\">";
  const std::size_t begin = dom.rfind(open);  // the last: the renderer's own text names the element too
  const std::size_t end = begin == std::string::npos ? begin : dom.find("</pre>", begin);
  if (begin == std::string::npos || end == std::string::npos) {
    throw InputError(field, dir.string(),
                     "figures drawn by headless Chromium (" + chromium + " returned a page without them)");
  }
  nlohmann::json images;
  try {
    images = nlohmann::json::parse(UnescapeHtml(dom.substr(begin + open.size(), end - begin - open.size())));
  } catch (const nlohmann::json::exception&) {
    throw InputError(field, dir.string(), "figures drawn by headless Chromium (their export was damaged)");
  }
  io::OutputSet outputs(dir, io::OutputKind::kDirectory);
  const ScratchFolder scratch;
  std::size_t count = 0;
  for (const auto& [id, img] : images.items()) {
    const std::string svg = DecodeDataUrl(img.value("svg", ""));
    const std::string png = DecodeDataUrl(img.value("png", ""));
    if (svg.empty() || png.empty()) continue;
    const std::string pdf = PrintPdf(chromium, scratch, id, svg, img.value("width", 1100), img.value("height", 500));
    if (pdf.empty()) {
      throw InputError(field, dir.string(), "figures printed to PDF by headless Chromium (" + chromium +
                                                " wrote no PDF of " + id + ")");
    }
    outputs.Add(id + ".svg", svg);
    outputs.Add(id + ".png", png);
    outputs.Add(id + ".pdf", pdf);
    ++count;
  }
  if (count == 0) throw InputError(field, dir.string(), "a report with at least one figure");
  outputs.Commit();
  return count;
}

}  // namespace uuvsmc::report

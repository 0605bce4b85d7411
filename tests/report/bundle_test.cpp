// Which plotly.js bundle a report page embeds (docs/report.md "The plotting library"): the smallest of basic,
// cartesian and gl3d whose trace types hold every trace of the page. The choice against a table made by hand; the
// bundles' trace types against the registrations in the embedded bytes themselves; the trace types of a data
// document made by hand; the bundle a simulate page carries.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/bundle.hpp"
#include "run_cli.hpp"
#include "uuvsmc/report/report.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::report::PlotlyBundle;
using Types = std::set<std::string>;

constexpr PlotlyBundle kBundles[] = {PlotlyBundle::kBasic, PlotlyBundle::kCartesian, PlotlyBundle::kGl3d};

}  // namespace

BOOST_AUTO_TEST_CASE(the_smallest_bundle_that_draws_every_trace_is_chosen) {
  struct Row {
    Types types;
    PlotlyBundle bundle;
  };
  const std::vector<Row> table{
      {{}, PlotlyBundle::kBasic},
      {{"scatter"}, PlotlyBundle::kBasic},
      {{"bar"}, PlotlyBundle::kBasic},                                  // verify, benchmarks
      {{"bar", "scatter"}, PlotlyBundle::kBasic},                       // tune
      {{"pie", "scatter"}, PlotlyBundle::kBasic},
      {{"histogram"}, PlotlyBundle::kCartesian},
      {{"histogram", "scatter"}, PlotlyBundle::kCartesian},             // campaign
      {{"bar", "histogram", "scatter"}, PlotlyBundle::kCartesian},
      {{"box"}, PlotlyBundle::kCartesian},
      {{"heatmap", "violin"}, PlotlyBundle::kCartesian},
      {{"scatter3d"}, PlotlyBundle::kGl3d},
      {{"scatter", "scatter3d"}, PlotlyBundle::kGl3d},                  // simulate, reproduce
      {{"mesh3d", "surface"}, PlotlyBundle::kGl3d},
  };
  for (const Row& row : table) {
    std::string name;
    for (const std::string& t : row.types) name += t + " ";
    BOOST_TEST_CONTEXT("{ " << name << "}") {
      BOOST_TEST(uuvsmc::report::ToString(uuvsmc::report::ChoosePlotlyBundle(row.types)) ==
                 uuvsmc::report::ToString(row.bundle));
    }
  }
  // No embedded bundle draws these together (or at all): a defect of the report, not bad input.
  for (const Types& types : {Types{"bar", "scatter3d"}, Types{"histogram", "scatter3d"}, Types{"scattergl"},
                             Types{"sankey", "scatter"}, Types{"Scatter"}}) {
    BOOST_CHECK_THROW((void)uuvsmc::report::ChoosePlotlyBundle(types), std::logic_error);
  }
}

BOOST_AUTO_TEST_CASE(each_bundle_registers_the_trace_types_of_its_table_and_they_are_ordered_by_size) {
  // The embedded bytes register each trace module as {moduleType:"trace",name:"…"} (plotly's src/traces/*/index.js,
  // minified): read them from the bundle itself, independently of the table in html.cpp.
  const std::string registration = "moduleType:\"trace\",name:\"";
  const std::vector<std::string> banner{"(basic - minified)", "(cartesian - minified)", "(gl3d - minified)"};
  std::size_t previous = 0;
  for (std::size_t b = 0; b < 3; ++b) {
    const std::string js(uuvsmc::report::PlotlyJs(kBundles[b]));
    BOOST_TEST_CONTEXT(uuvsmc::report::ToString(kBundles[b])) {
      BOOST_TEST(js.substr(0, 200).find("plotly.js " + banner[b]) != std::string::npos);
      Types registered;
      for (std::size_t at = js.find(registration); at != std::string::npos; at = js.find(registration, at + 1)) {
        const std::size_t name = at + registration.size();
        registered.insert(js.substr(name, js.find('"', name) - name));
      }
      BOOST_TEST((registered == uuvsmc::report::PlotlyTraceTypes(kBundles[b])));
      BOOST_TEST(js.size() > previous);  // smallest first: the order ChoosePlotlyBundle tries them in
      previous = js.size();
    }
  }
  // The sizes of the pinned files (tools/report/package-lock.json: basic 4.1.2, cartesian and gl3d 4.1.1).
  BOOST_TEST(uuvsmc::report::PlotlyJs(PlotlyBundle::kBasic).size() == 1198523U);
  BOOST_TEST(uuvsmc::report::PlotlyJs(PlotlyBundle::kCartesian).size() == 1500041U);
  BOOST_TEST(uuvsmc::report::PlotlyJs(PlotlyBundle::kGl3d).size() == 1751523U);
}

BOOST_AUTO_TEST_CASE(the_trace_types_of_a_data_document_are_those_of_its_figures) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"title": "t", "sections": [
    {"title": "a", "items": [
      {"figure": {"id": "f1", "traces": [{"type": "bar", "x": [1]}, {"x": [1], "y": [2]}]}},
      {"table": {"id": "t1", "columns": ["type"], "rows": [[{"v": "surface"}]]}},
      {"pre": "scatter3d"}]},
    {"title": "b", "items": [{"figure": {"id": "f2", "traces": [{"type": "histogram", "x": [1]}],
                                         "layout": {"shapes": [{"type": "line"}]}}}]},
    {"title": "c", "text": "no items"}]})");
  // A trace without a type is a scatter; tables, text and layout shapes are no traces.
  BOOST_TEST((uuvsmc::report::TraceTypes(doc) == Types{"bar", "histogram", "scatter"}));
  BOOST_TEST(uuvsmc::report::TraceTypes(nlohmann::json::parse(R"({"sections": []})")).empty());
}

BOOST_AUTO_TEST_CASE(a_page_carries_its_bundle_and_a_simulate_page_the_gl3d_one) {
  const std::string html = uuvsmc::report::WrapHtml("t", "{}", PlotlyBundle::kCartesian);
  const std::string open = "<script id=\"uuvsmc-plotly\" data-bundle=\"cartesian\">\n";
  const std::size_t begin = html.find(open);
  BOOST_REQUIRE(begin != std::string::npos);
  BOOST_TEST(html.compare(begin + open.size(), uuvsmc::report::PlotlyJs(PlotlyBundle::kCartesian).size(),
                          uuvsmc::report::PlotlyJs(PlotlyBundle::kCartesian)) == 0);
  BOOST_TEST(html.find("(gl3d - minified)") == std::string::npos);

  uuvsmc::test::ScratchDir dir("report_bundle");
  const uuvsmc::test::CliResult r =
      uuvsmc::test::RunCli("simulate paper-s2 --t-end 1 --csv-every 100 --out o", dir.path());
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, "stderr: " << r.err);
  const std::string page = uuvsmc::report::BuildReport(dir.path() / "o");
  BOOST_TEST(page.find("<script id=\"uuvsmc-plotly\" data-bundle=\"gl3d\">\n/**\n* plotly.js (gl3d - minified)") !=
             std::string::npos);
}

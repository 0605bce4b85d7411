// The data document of a `uuvsmc report` page (docs/report.md "The page"), read back by the report tests.
#pragma once

#include <cstddef>
#include <string>

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

namespace uuvsmc::test {

/// The JSON inside the page's <script id="uuvsmc-data"> element.
inline nlohmann::json ReportData(const std::string& html) {
  const std::string open = "<script id=\"uuvsmc-data\" type=\"application/json\">";
  const std::size_t begin = html.find(open);
  BOOST_REQUIRE(begin != std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

}  // namespace uuvsmc::test

// libFuzzer target: the campaign parser, campaign::ParseCampaignYaml, on arbitrary text. Oracle (oracle.hpp): the
// text parses or raises InputError; a campaign that parses has at least one sample, at most kMaxCampaignSamples in
// all, distribution and grid parameters inside their documented ranges, and as many sweep points as points() says
// (re-checked here for small sweeps).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "oracle.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace uc = uuvsmc::campaign;
  using uuvsmc::fuzz::Finding;
  const std::string text(reinterpret_cast<const char*>(data), size);
  uc::CampaignSpec spec;
  if (!uuvsmc::fuzz::ParsesOrInputError("campaign", [&] { spec = uc::ParseCampaignYaml(text, "campaign file", {}); })) {
    return 0;
  }
  if (spec.samples < 1 || spec.total() > uc::kMaxCampaignSamples) Finding("campaign: accepted a bad sample count");
  for (const uc::VaryEntry& e : spec.vary) {
    const uc::Distribution& d = e.distribution;
    const bool ok = d.kind == uc::DistributionKind::kUniform          ? d.b > d.a
                    : d.kind == uc::DistributionKind::kLogUniform     ? d.a > 0.0 && d.b > d.a
                    : d.kind == uc::DistributionKind::kNormal         ? d.b >= 0.0
                    : d.kind == uc::DistributionKind::kPerSample      ? e.field.kind == uc::FieldKind::kNoiseSeed
                                                                      : d.a >= 0.0;
    if (!ok || !std::isfinite(d.a) || !std::isfinite(d.b)) Finding("campaign: accepted bad distribution parameters");
  }
  for (const uc::SweepEntry& e : spec.sweep) {
    if (e.grid.n < 1) Finding("campaign: accepted a grid of no points");
  }
  if (spec.points() <= 10000 && static_cast<std::int64_t>(uc::SweepPoints(spec).size()) != spec.points()) {
    Finding("campaign: SweepPoints disagrees with points()");
  }
  return 0;
}

// The campaign report's tracking-error envelope (docs/report.md "campaign"): the figure drawn from envelope.csv
// and summary.json's "envelope" of a campaign folder (docs/campaigns.md "Envelope").
#pragma once

#include <nlohmann/json.hpp>

#include "uuvsmc/report/report.hpp"

namespace uuvsmc::report {

/// The report items of a campaign's envelope: one figure "fig-envelope" (per DOF the P5–P95 band filled, the
/// median, the minimum and maximum dotted, the nominal run dashed when envelope.csv has it; m and deg), or a
/// "missing" item saying why there is none (not recorded, no ok sample). @throws InputError naming envelope.csv
/// (a truncated or damaged file: its line; a missing column; a file summary.json names that is not there).
[[nodiscard]] nlohmann::json CampaignEnvelopeItems(const FileSource& files, const nlohmann::json& summary);

}  // namespace uuvsmc::report

// `uuvsmc campaign FILE [--out DIR] [--threads N] [--shard I/N] [--resume]` and `uuvsmc campaign merge DIR...
// --out DIR` (docs/campaigns.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace uuvsmc::cli {

/// Raw option text of `uuvsmc campaign`; every value is validated in RunCampaignCommand.
struct CampaignArgs {
  std::vector<std::string> positional;  // FILE, or merge DIR...
  std::string out;      // empty: out/campaign-NAME (merge: required)
  std::string threads;  // empty: 1
  std::string shard;    // empty: 0/1
  bool resume{false};
};

/// Runs the campaign (or merges shard directories): a progress bar on a terminal (plain lines otherwise) on
/// `err`, the summary table on `out`. @returns 0 when complete, 130 when SIGINT or SIGTERM stopped it (the store
/// keeps every finished sample; --resume continues), 1 never (failed samples are rows).
/// @throws InputError for bad options or a bad campaign file, IoError when the store or an output cannot be written.
int RunCampaignCommand(const CampaignArgs& args, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli

// RunOnMpi, MpiActive, MpiRank and MpiSession (campaign/executor.hpp). Without MPI (UUVSMC_HAVE_MPI undefined):
// MPI is never active, and RunOnMpi is RunOnThreads.
#include "uuvsmc/campaign/executor.hpp"

namespace uuvsmc::campaign {

bool MpiActive() { return false; }

int MpiRank() { return 0; }

bool RunOnMpi(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
              const ExecutorOptions& options) {
  RunOnThreads(indices, sample, sink, options);
  return true;
}

MpiSession::MpiSession() = default;

MpiSession::~MpiSession() = default;

}  // namespace uuvsmc::campaign

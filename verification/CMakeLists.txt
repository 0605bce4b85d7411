# The paper's claims re-run end to end (label verification). Each test compares two independent computations or a
# committed answer; the long variants carry the label verification-long and are skipped by default
# (UUVSMC_LONG=1 bash scripts/test.sh runs them).
uuvsmc_add_boost_test(verify_integrators SOURCES integrator_crosscheck_test.cpp LABELS verification)

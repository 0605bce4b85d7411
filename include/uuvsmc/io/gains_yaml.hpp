/// @file
/// The gains file (YAML, docs/architecture.md "Gains file"): one `controller` and one `observer` section, both
/// optional, each with a `type` key and that type's gains. Keys and value shapes:
///   controller: { type: fstsmc, m: 3, C: [6], K1: [6], K2: [6], K3: [6], K4: [6],
///                 vf_dot_mode: literal|filtered|omit, vf_dot_filter_time_constant: 0.05 }
///   controller: { type: stismc, variant: ism|reaching|paper_like, lambda: [6], C: [6], k1: [6], k2: [6],
///                 vf_dot_mode: …, vf_dot_filter_time_constant: … }
///   controller: { type: pid, kp: [6], ki: [6], kd: [6] }
///   observer:   { type: eshsmo, l1, l2, beta1, beta2, beta3 }
///   observer:   { type: ffteso, lambda1, lambda2, k1, k2, alpha }
///   observer:   { type: none }
/// Per-DOF lists have exactly six numbers in the order x, y, z, φ, θ, ψ. A key left out keeps its default (the
/// paper's value); a section left out keeps the default type and gains. The kinds and keys above are those of the
/// built-in registrations (src/registry/builtin.hpp): the parser and the emitter walk the registry's field tables
/// (registry/registry.hpp) and list no key themselves.
#pragma once

#include <string>

#include "uuvsmc/registry/gain_set.hpp"

namespace uuvsmc::io {

/// Everything a gains file can set (registry/gain_set.hpp).
using GainsFile = registry::GainSet;

/// Parses gains YAML text and validates the selected gains.
/// @throws InputError naming the field (e.g. "controller.K2", "observer.beta1"), the value and what is allowed:
///         malformed YAML, an empty or non-mapping document, a second YAML document, a key given twice or a key
///         that is not a plain name, an unknown key or type, a non-numeric value, a list without exactly 6
///         entries, or a value that the gains' Validate() rejects.
[[nodiscard]] GainsFile ParseGainsYaml(const std::string& text);

/// Reads (io::ReadInputFile: a regular, non-empty UTF-8 file of at most 1 MiB) and parses a gains file.
/// @throws InputError (field, path, …) if it cannot be read — `field` is what the user wrote, "--gains" on the
/// command line — and as ParseGainsYaml otherwise.
[[nodiscard]] GainsFile LoadGainsYaml(const std::string& path, const std::string& field = "gains file");

/// The YAML text of the selected controller and observer sections (both, or only the given one when exactly one
/// of controller_given / observer_given is set: registry::GainSet); numbers in shortest round-trip form, so
/// ParseGainsYaml(GainsToYaml(g)) reproduces the selected gains and the written sections exactly.
/// @throws InputError ("controller.type", "observer.type") for a kind that is not registered.
[[nodiscard]] std::string GainsToYaml(const GainsFile& gains);

}  // namespace uuvsmc::io

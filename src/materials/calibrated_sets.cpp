#include "materials/calibrated_sets.hpp"

#include <array>

namespace hvisim {
namespace {

// From `hvisim calibrate MATERIAL --bond ductile` (78,000-particle Hugoniot domain,
// up = 0.5-3 km/s, momentum route); the measured residuals are in docs/materials.md.
// The deviatoric factors (failure strain, hardening) from `hvisim calibrate MATERIAL
// --bond deviatoric`, whose Hugoniot is the ductile set's to the digit.
const std::array<CalibratedSet, 5> kSets{{
    {"Al6061-T6", LatticeType::fcc, 0.6086, 10.0, 5.0, 1.195, 0.8339, -0.004792,
     "hvisim calibrate Al6061-T6 --bond ductile: Hugoniot c0 -0.2 %, s -2.1 % (0.5-3 km/s, misfit 0.31, "
     "rms 109 m/s); static K -39 %; tension yield -0.3 %, UTS -6 %, break strain -5 %; spall 0.31 GPa. "
     "--bond deviatoric: the same Hugoniot; tension yield -8.8 %, UTS -0.1 %, break strain -21 %; "
     "spall 2.42 GPa (-2.5 % of Grady's 2.48 GPa)"},
    {"Al2024-T3", LatticeType::fcc, 0.6053, 10.0, 5.0, 0.5455, 0.8057, 0.0005545,
     "hvisim calibrate Al2024-T3 --bond ductile: Hugoniot c0 -0.1 %, s +1.2 % (0.5-3 km/s, misfit 0.18, "
     "rms 74 m/s); static K -39 %; tension yield +0.1 %, UTS +6 %, break strain +1 %; spall 0.45 GPa. "
     "--bond deviatoric: the same Hugoniot; tension yield -9.6 %, UTS -1.1 %, break strain +8.7 %; "
     "spall 2.67 GPa (-6.5 % of Grady's 2.86 GPa)"},
    // The Hugoniot of 2024-T3 (the same fit); no UTS known, so no hardening, and the bar
    // necks at once (break strain 4.5 % against an elongation of 20 %).
    {"Al2024-T4", LatticeType::fcc, 0.6053, 10.0, 5.0, 1.0, std::nullopt, std::nullopt,
     "hvisim calibrate Al2024-T4 --bond ductile: Hugoniot c0 -0.1 %, s +1.2 % (0.5-3 km/s, misfit 0.18, "
     "rms 74 m/s); static K -39 %; tension yield -0.3 %"},
    // No Hugoniot slope known: c0 only, the papers' exponents; no UTS known, so no
    // hardening, and the bar necks at once (break strain 5 % against an elongation of 22 %).
    {"Al2017-T4", LatticeType::fcc, 0.5901, 12.0, 6.0, 1.0, std::nullopt, std::nullopt,
     "hvisim calibrate Al2017-T4 --bond ductile: Hugoniot c0 +0.7 % (no s known); static K -41 %; "
     "tension yield -0.4 %"},
    // Calibrated with the brittle bond: at a 34 MPa yield the tension test's modulus window
    // holds no record of the ductile bar (docs/materials.md), so the ductile and deviatoric
    // bonds take the derived strains on this lattice. No Hugoniot slope known: c0 only.
    {"Al1100-O", LatticeType::fcc, 0.5805, 12.0, 6.0, 1.0, std::nullopt, std::nullopt,
     "hvisim calibrate Al1100-O --bond brittle: Hugoniot c0 -0.2 % (no s known); static K -42 %; "
     "no ductile tension test (its yield is below the modulus window)"},
}};

}  // namespace

const CalibratedSet* find_calibrated_set(std::string_view material, LatticeType lattice) {
  for (const CalibratedSet& s : kSets)
    if (s.material == material && s.lattice == lattice) return &s;
  return nullptr;
}

std::string calibrated_set_names() {
  std::string out;
  for (const CalibratedSet& s : kSets) {
    if (!out.empty()) out += ", ";
    out += s.material + (s.lattice == LatticeType::hcp ? " (hcp)" : " (fcc)");
  }
  return out;
}

}  // namespace hvisim

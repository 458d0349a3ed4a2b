#pragma once
/// \file paper.hpp  The three cases of NASA TM-105625 as complete analyses (cascade, structure,
///                  the paper's two k_b and two V*), and the paper's reported numbers.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/settings.hpp"

#include <optional>
#include <string>
#include <string_view>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::study {

/// The paper's flutter results for one case ("Results and Discussion").
struct paper_reference {
  double v_flutter = 0.0;       ///< V*_F of the time domain
  double frequency_ratio = 0.0; ///< ω/ω_α at flutter
  double kb_time = 0.0;         ///< k_b,F from the time domain (eq. 5)
  double kb_frequency = 0.0;    ///< k_b where Im{c_m} = 0 in the frequency domain
};

/// The paper's numbers for "flat_plate", "sstf_rotor", "sstf_stator"; nothing for any other base.
[[nodiscard]] TDFLUTTER_INLINE std::optional<paper_reference> paper_reference_for(std::string_view base)
#if TDFLUTTER_DEFINITIONS
{
  if (base == "flat_plate") return paper_reference{0.762, 0.995, 1.311, 1.4};
  if (base == "sstf_rotor") return paper_reference{2.915, 0.877, 0.301, 0.29};
  if (base == "sstf_stator") return paper_reference{2.30, 0.902, 0.392, 0.389};
  return std::nullopt;
}
#else
;
#endif

/// The paper's analysis of one of its cases: the cascade (paper_cases.hpp), μ = 456,
/// r_α = 0.4311, the elastic axis (0.3 for the flat plate, "near mid-chord", 0.5, for the SSTF
/// sections), the k_b of its Im{c_m} figures (6, 9b, 11) and the V* of its responses (7, 10, 12).
[[nodiscard]] TDFLUTTER_INLINE analysis_case paper_case(std::string_view base)
#if TDFLUTTER_DEFINITIONS
{
  analysis_case a;
  a.base = std::string(base);
  if (base == "flat_plate") {
    a.cascade = cascade::flat_plate_case();
  } else if (base == "sstf_rotor") {
    a.cascade = cascade::sstf_rotor_case();
    a.structure.elastic_axis = 0.5;
    a.frequency_domain.reduced_frequencies = {0.25, 0.5};
    a.flutter.reduced_speeds = {2.8, 3.0};
  } else if (base == "sstf_stator") {
    a.cascade = cascade::sstf_stator_case();
    a.structure.elastic_axis = 0.5;
    a.frequency_domain.reduced_frequencies = {0.3, 0.4};
    a.flutter.reduced_speeds = {2.0, 2.5};
  } else {
    throw invalid_input("paper_case: base = '" + std::string(base) + "' (allowed: flat_plate, sstf_rotor, sstf_stator)");
  }
  return a;
}
#else
;
#endif

}  // namespace tdflutter::study

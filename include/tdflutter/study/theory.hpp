#pragma once
/// \file theory.hpp  The linear theory of a flat-plate case (theory/supersonic_cascade.hpp) beside
///                   the Euler frequency domain: the influence coefficients at the sweep's k_b,
///                   Im{c_m}(σ) continuously, the least stable σ and the k_b where the
///                   aerodynamic damping vanishes.
///
/// The theory is of zero-thickness plates at zero incidence, so it applies to a case whose section
/// is the flat plate and whose inflow is along its chord (|β − θ| ≤ 0.01°); the plate's 0.5 %
/// thickness and round edges are what the Euler solution has and the theory has not.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/parallel.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/settings.hpp"
#include "tdflutter/theory/cascade_stability.hpp"

namespace tdflutter::study {

struct theory_result {
  theory::flat_plate_cascade cascade;
  double pivot = 0.3;                        ///< x'/c of the pitch axis and the moment
  std::vector<theory::influence> influence;  ///< pitching, at each frequency_domain.reduced_frequencies
  double least_stable_sigma_deg = 0.0;       ///< at the first k_b of the sweep
  double kb_at_least_stable = NAN;           ///< Im{c_m} = 0 there
  double kb_at_case_sigma = NAN;             ///< Im{c_m} = 0 at unsteady.sigma_deg
  theory::flutter_boundary row;              ///< the worst over all σ
  double seconds = 0.0;

  /// c_m of pitch at the sweep's k_b number `kb_index` and σ (degrees).
  [[nodiscard]] theory::complex moment(std::size_t kb_index, double sigma_deg) const {
    return influence.at(kb_index).at(sigma_deg * std::numbers::pi / 180.0).moment;
  }
};

/// Why the linear theory does not describe case c (empty: it does).
[[nodiscard]] TDFLUTTER_INLINE std::string theory_not_applicable(const analysis_case& c)
#if TDFLUTTER_DEFINITIONS
{
  if (c.cascade.section.kind != grid::airfoil_section::shape::flat_plate)
    return "geometry.section is not 'flat_plate': the linear theory is of flat plates";
  if (std::abs(c.cascade.incidence_deg()) > 0.01)
    return "the incidence flow.inlet_angle_deg - geometry.stagger_deg = " + std::to_string(c.cascade.incidence_deg()) +
           " deg is not 0: the linear theory is of plates at zero incidence";
  const theory::flat_plate_cascade plates{c.cascade.inlet_mach, c.cascade.grid.stagger_deg, c.cascade.grid.gap};
  try {
    plates.validate();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}
#else
;
#endif

namespace detail {

/// Thrown by a theory whose result nobody will take (theory_ahead's owner went away).
struct theory_abandoned {};

#if TDFLUTTER_DEFINITIONS  // only solve_linear_theory uses it
/// The pitching solutions of one theory by k_b, each solved once, from any thread: the three
/// root finders of linear_theory scan the same k_b (theory::scan_points).
class cached_pitch_solves {
 public:
  /// `abandoned`, when given and set, ends the theory at its next solve (theory_abandoned).
  cached_pitch_solves(const theory::supersonic_cascade& plates, double pivot, const std::atomic<bool>* abandoned = nullptr)
      : plates_(plates), pivot_(pivot), abandoned_(abandoned) {}
  theory::influence operator()(double k) {
    if (abandoned_ != nullptr && abandoned_->load(std::memory_order_relaxed)) throw theory_abandoned{};
    {
      std::lock_guard lock(m_);
      if (const auto known = solved_.find(k); known != solved_.end()) return known->second;
    }
    auto solved = plates_.solve(k, {1.0, 0.0, pivot_});
    std::lock_guard lock(m_);
    return solved_.emplace(k, std::move(solved)).first->second;
  }

 private:
  const theory::supersonic_cascade& plates_;
  double pivot_;
  const std::atomic<bool>* abandoned_;
  std::mutex m_;
  std::map<double, theory::influence> solved_;
};
#endif

/// The theory of case c on `threads` threads (linear_theory below), without a report; ends
/// with theory_abandoned once `abandoned` (if given) is set.
TDFLUTTER_INLINE theory_result solve_linear_theory(const analysis_case& c, int threads,
                                                   const std::atomic<bool>* abandoned = nullptr)
#if TDFLUTTER_DEFINITIONS
{
  const stopwatch clock;
  theory_result r;
  r.cascade = {c.cascade.inlet_mach, c.cascade.grid.stagger_deg, c.cascade.grid.gap};
  r.pivot = c.structure.elastic_axis;
  const theory::supersonic_cascade plates(r.cascade);
  const auto& kbs = c.frequency_domain.reduced_frequencies;
  r.influence.resize(kbs.size());
  parallel_for(static_cast<int>(kbs.size()), threads, [&](int n) {
    r.influence[static_cast<std::size_t>(n)] = plates.solve(kbs[static_cast<std::size_t>(n)], {1.0, 0.0, r.pivot});
  });
  const auto worst = theory::least_stable(r.influence.front());
  r.least_stable_sigma_deg = worst.sigma_rad * 180.0 / std::numbers::pi;
  const double case_sigma = c.unsteady.sigma_deg * std::numbers::pi / 180.0;

  cached_pitch_solves solve(plates, r.pivot, abandoned);
  const std::array<std::function<double(const theory::influence&)>, 3> functions = {
      [&](const theory::influence& i) { return i.at(worst.sigma_rad).moment.imag(); },
      [&](const theory::influence& i) { return i.at(case_sigma).moment.imag(); },
      [](const theory::influence& i) { return theory::least_stable(i).im_moment; }};
  const auto scan = theory::scan_points();
  std::vector<theory::influence> scanned;
  const auto changed_sign = [&](const auto& f) {
    for (std::size_t m = 0; m + 1 < scanned.size(); ++m)
      if (f(scanned[m]) > 0.0 && f(scanned[m + 1]) <= 0.0) return true;
    return false;
  };
  while (scanned.size() < scan.size() && !std::all_of(functions.begin(), functions.end(), changed_sign)) {
    const std::size_t first = scanned.size(), count = std::min(scan.size() - first, static_cast<std::size_t>(threads));
    scanned.resize(first + count);
    parallel_for(static_cast<int>(count), threads, [&](int m) { scanned[first + m] = solve(scan[first + m]); });
  }
  parallel_for(3, threads, [&](int task) {
    if (task == 0) r.kb_at_least_stable = theory::crossing_reduced_frequency(std::ref(solve), worst.sigma_rad);
    if (task == 1) r.kb_at_case_sigma = theory::crossing_reduced_frequency(std::ref(solve), case_sigma);
    if (task == 2) r.row = theory::worst_crossing(std::ref(solve));
  });
  r.seconds = clock.seconds();
  return r;
}
#else
;
#endif

template <class Observer>
void report_linear_theory(Observer& observer, const analysis_case& c, const theory_result& r) {
  report(observer, "      linear theory (flat plates, supersonic leading-edge locus): least stable sigma = %.2f deg at "
                   "k_b = %g; Im{c_m} = 0 at k_b = %.4f there, %.4f at sigma = %.0f deg; the row's boundary k_b,F = "
                   "%.4f at sigma = %.2f deg",
         r.least_stable_sigma_deg, c.frequency_domain.reduced_frequencies[0], r.kb_at_least_stable, r.kb_at_case_sigma,
         c.unsteady.sigma_deg, r.row.reduced_frequency, r.row.sigma_rad * 180.0 / std::numbers::pi);
}

}  // namespace detail

/// The theory of case c; throws invalid_input when theory_not_applicable(c) says why not. Its
/// solves run on c.thread_count() threads: the sweep's k_b together, then the root finders'
/// common scan ahead in rounds of one k_b per thread until each of the three has changed sign,
/// then the three refinements side by side. The answers are those of one thread, bit for bit.
template <class Observer = null_observer>
theory_result linear_theory(const analysis_case& c, Observer&& observer = {}) {
  if (const auto why = theory_not_applicable(c); !why.empty()) throw invalid_input("theory: " + why);
  auto r = detail::solve_linear_theory(c, c.thread_count());
  detail::report_linear_theory(observer, c, r);
  return r;
}

/// The linear theory of a case solved ahead, while the Euler stages run: on one thread of the
/// lowest priority, so that it takes only the core time they leave idle (the single-threaded
/// steady flow, the influence run that ends first, a group of three passages on two threads) and
/// does not slow them. take() waits for what is left and reports it where linear_theory would.
/// The answers are those of linear_theory, bit for bit (one thread or many). Destroyed untaken
/// (a stop, an error in a stage), it abandons the theory at its next solve and waits for that.
class theory_ahead {
 public:
  theory_ahead() = default;
  /// Starts when the theory applies to c; c must outlive this object.
  explicit theory_ahead(const analysis_case& c);
  theory_ahead(theory_ahead&&) noexcept = default;
  theory_ahead& operator=(theory_ahead&&) = delete;  // would drop a running theory unabandoned
  ~theory_ahead() {
    if (abandoned_) abandoned_->store(true);  // then solving_'s destructor waits for the thread
  }
  [[nodiscard]] bool started() const { return solving_.valid(); }
  template <class Observer>
  theory_result take(const analysis_case& c, Observer& observer) {
    auto r = solving_.get();
    detail::report_linear_theory(observer, c, r);
    return r;
  }

 private:
  std::shared_ptr<std::atomic<bool>> abandoned_;
  std::future<theory_result> solving_;
};

// Defined out of the class, so that the declaration view does not instantiate std::async's
// machinery in every unit that includes this header.
#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE theory_ahead::theory_ahead(const analysis_case& c) {
  if (!theory_not_applicable(c).empty()) return;
  abandoned_ = std::make_shared<std::atomic<bool>>(false);
  solving_ = std::async(std::launch::async, [&c, abandoned = abandoned_] {
    lower_this_threads_priority();
    return detail::solve_linear_theory(c, 1, abandoned.get());
  });
}
#endif

}  // namespace tdflutter::study

// expect: Observer must model tdflutter::run_observer
// An observer must say whether the run is to stop.
#include <tdflutter/cascade/forced_motion.hpp>

struct deaf {};
void run(const tdflutter::cascade::forced_motion& f, tdflutter::cascade::passage_group<tdflutter::cascade::paper_flow,
                                                                                      tdflutter::cascade::passage_motion>& g) {
  (void)tdflutter::cascade::run_to_periodic(f, g, 40, 4, 0.01, deaf{});
}

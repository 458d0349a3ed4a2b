// expect: Model::exchange_type must model tdflutter::interface_exchange
// An exchange fills ghost lines and checkpoints its own state; a double does neither.
#include <tdflutter/cascade/passage_group.hpp>

using model = tdflutter::cascade::flow_model<tdflutter::flux::euler<2>, tdflutter::adi::beam_warming<>,
                                             tdflutter::cascade::supersonic_passage, double>;
static_assert(sizeof(tdflutter::cascade::passage_group<model>) > 0);

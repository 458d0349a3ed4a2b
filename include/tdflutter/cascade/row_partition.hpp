#pragma once
/// \file row_partition.hpp  Which contiguous passages of a row one process owns when a group is
///                          spread over several (a distributed exchange, e.g. mpi::ring).

#include <string>

#include "tdflutter/core/error.hpp"

namespace tdflutter::cascade {

/// Passages first … first+count−1 of a row of `total` (blade k sits in passage k). A group on one
/// process owns the whole row: {0, total, total}.
struct row_partition {
  int first = 0;
  int count = 0;
  int total = 0;

  [[nodiscard]] static row_partition whole(int total) { return {0, total, total}; }

  /// Part `part` of `parts` near-equal contiguous shares (the first total mod parts get one more),
  /// so that every process of a run computes every other's share alike.
  [[nodiscard]] static row_partition split(int total, int parts, int part) {
    if (parts < 1 || part < 0 || part >= parts)
      throw invalid_input("row_partition: part " + std::to_string(part) + " of " + std::to_string(parts));
    if (total < parts)
      throw invalid_input("row_partition: " + std::to_string(parts) + " processes for a row of " + std::to_string(total) +
                          " passages; every process needs at least one passage (use at most " + std::to_string(total) +
                          " processes)");
    const int base = total / parts, extra = total % parts;
    return {part * base + (part < extra ? part : extra), base + (part < extra ? 1 : 0), total};
  }

  [[nodiscard]] bool owns(int passage) const { return passage >= first && passage < first + count; }
};

}  // namespace tdflutter::cascade

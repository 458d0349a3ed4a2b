#pragma once
/// \file picture_settings.hpp  How a run's pictures are made ([render] of a case file): plots,
///                             the animation of one response, and the spacing of its frames
///                             (which the ParaView series of study::run_folder shares).

#include <string>

namespace tdflutter::study {

struct picture_settings {
  int width = 1280, height = 720;
  int frames_per_cycle = 25;
  int cycles = 4;            ///< the last free cycles of the higher-V* response are animated
  int blades_shown = 6;      ///< the group is replicated with the tuned-cascade phase relation
  std::string field = "cp";  ///< cp, mach, density, entropy
  bool grid_lines = false;
  bool enabled = true;
};

}  // namespace tdflutter::study

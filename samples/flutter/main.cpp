// samples/flutter — the whole aeroelastic analysis of one case file (see
// samples/common/flutter_analysis.hpp for the stages), written to an output folder.
//
//   flutter CASE.toml [--output DIR] [--steps-per-cycle N] [--free-cycles N] [--sigma-step DEG]
//                     [--ni N --nj N] [--threads N] [--no-frequency-domain] [--no-search] [--no-render]
//                     [--checkpoint-every STEPS] [--restart]

#include <cstdio>
#include <cstdlib>
#include <string>

#include "../common/arguments.hpp"
#include "../common/flutter_analysis.hpp"

namespace {

using samples::flutter_analysis::options;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "flutter: %s\nusage: flutter CASE.toml [--output DIR] [--steps-per-cycle N>=20] [--free-cycles N] "
               "[--sigma-step DEG] [--ni N --nj N] [--threads N] [--no-frequency-domain] [--no-search] [--no-render] "
               "[--checkpoint-every STEPS] [--restart]\n",
               why.c_str());
  std::exit(2);
}

options parse(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  options o;
  o.case_file = argv[1];
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--output") o.output = args.value();
    else if (key == "--steps-per-cycle") o.steps_per_cycle = args.integer(20);
    else if (key == "--free-cycles") o.free_cycles = args.integer(3);
    else if (key == "--sigma-step") o.sigma_step = args.number();
    else if (key == "--ni") o.ni = args.integer(21);
    else if (key == "--nj") o.nj = args.integer(6);
    else if (key == "--threads") o.threads = args.integer(1);
    else if (key == "--no-frequency-domain") o.frequency_domain = false;
    else if (key == "--no-search") o.search = false;
    else if (key == "--no-render") o.render = false;
    else if (key == "--restart") o.restart = true;
    else if (key == "--checkpoint-every") o.checkpoint_every = args.integer(0);
    else args.unknown();
  }
  if (o.sigma_step != 0.0 && !(o.sigma_step > 0.0 && o.sigma_step <= 180.0)) usage("--sigma-step must lie in (0, 180]");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // stage lines appear as they happen, also in logs
  const options o = parse(argc, argv);
  return samples::flutter_analysis::main_with(o);
}

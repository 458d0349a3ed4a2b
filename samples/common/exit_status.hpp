#pragma once
// samples/common/exit_status.hpp — the one mapping from what went wrong to the exit status the
// programs document: bad input 2, interrupted (a checkpoint was written) 130, a failed run 1.

#include <cstdio>
#include <exception>
#include <string>

#include <tdflutter/core/error.hpp>

#include <tdflutter/case_file/toml_reader.hpp>

namespace samples {

/// Runs `body` (which returns the status of a finished run) and turns its exceptions into a
/// message on stderr, prefixed by `program` (and the case file for invalid input), and a status.
template <class Body>
int exit_status_of(const char* program, const std::string& case_file, Body&& body) {
  try {
    return body();
  } catch (const tdflutter::case_file::case_file_error& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const tdflutter::run_interrupted& e) {
    std::fprintf(stderr, "%s: interrupted: %s; rerun with --restart to continue\n", program, e.what());
    return 130;
  } catch (const tdflutter::invalid_input& e) {
    std::fprintf(stderr, "%s: %s: %s\n", program, case_file.c_str(), e.what());
    return 2;
  } catch (const tdflutter::divergence_error& e) {
    // A grid that folds in motion is a case-file choice the user can change: name the keys.
    const bool folded = std::string(e.what()).find("moving grid folded") != std::string::npos;
    std::fprintf(stderr, "%s: %s%s\n", program, e.what(),
                 folded ? "; the blade motion is too large for this grid near that node: lower unsteady.amplitude_deg "
                          "(e.g. --set unsteady.amplitude_deg=1), or change grid.ni / grid.nj; in a leading-edge fan, solve more of "
                          "its layers (grid.fan_free_fraction, default 0.3, e.g. 0.45)"
                        : "");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace samples

#include "core/app/program.hpp"

#include <cstdio>
#include <exception>

namespace aar {

int RunGuarded(const char* program, const std::function<int()>& body) noexcept {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return kExitFailure;
  } catch (...) {
    std::fprintf(stderr, "%s: error: unknown exception\n", program);
    return kExitFailure;
  }
}

int RunProgramMain(const char* program, int (*main_body)(int, char**), int argc,
                   char** argv) noexcept {
  try {
    return main_body(argc, argv);
  } catch (...) {
    std::fprintf(stderr, "%s: error: could not set up the command line\n", program);
    return kExitFailure;
  }
}

}  // namespace aar

// libFuzzer harness: OMPL.app problem files (app/import/cfg_file.h and omplapp_cfg.h). The reader
// takes a path, so each input is written to a file of this process first.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fuzz_support.h"
#include "import/omplapp_cfg.h"
#include "mamp/core/input_error.h"

namespace {
std::string inputFile() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("mamp-fuzz-" + std::to_string(getpid()) + ".cfg"))
          .string();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mamp::fuzz::quietOmpl();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(inputFile(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const mamp::import::OmplAppProblem problem = mamp::import::readOmplAppConfig(inputFile());
    (void)problem;
  } catch (const mamp::InputError&) {
  }
  return 0;
}

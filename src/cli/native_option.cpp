#include "cli/native_option.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ostream>
#include <string>

namespace csmp::cli {

std::unique_ptr<native::Code> UseNativeCode(eval::Program& program, bool s360, bool stats,
                                            std::ostream& err) {
  auto note = [&](const std::string& why) {
    err << "csmp: note: --native: DYNAMIC is interpreted: " << why << "\n";
  };
  if (s360) {
    note("--compat 360 computes in System/360 arithmetic");
    return nullptr;
  }
  std::string why;
  std::optional<std::string> source = native::GenerateC(program.dynamic, why);
  if (!source) {
    note(why);
    return nullptr;
  }
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<native::Code> code = native::Load(*source, native::CacheDirectory(), why);
  if (!code) {
    note(why);
    return nullptr;
  }
  program.dynamic.native = code->entry();
  if (stats) {
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    err << fmt::format(
        "native code: {} ({})\n", code->path(),
        code->from_cache() ? "from the cache" : fmt::format("compiled in {:.2f} s", took.count()));
  }
  return code;
}

}  // namespace csmp::cli

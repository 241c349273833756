// `csmp run --native`: DYNAMIC as machine code (native/native.hpp), or the reason it stays
// interpreted, said once on stderr.
#pragma once

#include <iosfwd>
#include <memory>

#include "eval/program.hpp"
#include "native/native.hpp"

namespace csmp::cli {

/// Compiles (or finds in the cache) the native code of `program`'s DYNAMIC and sets its
/// entry point. The loaded code, which must outlive every run; nullptr, after a note on
/// `err`, when DYNAMIC stays interpreted. `stats`: also say where the code came from.
std::unique_ptr<native::Code> UseNativeCode(eval::Program& program, bool s360, bool stats,
                                            std::ostream& err);

}  // namespace csmp::cli

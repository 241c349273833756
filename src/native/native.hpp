// Native code for the evaluation program (docs/performance.md, "Native code").
//
// Takes: a compiled eval::Block (DYNAMIC, the block every right-hand side runs).
// Gives: the same computation as a C function compiled by the system's C compiler and
// loaded with dlopen, cached by the hash of its source so that a deck is compiled once.
//
// The C code performs exactly the operations of the interpreter, in its order, on the same
// slots, with the same library functions and without contraction or fast-math, so its
// results are the interpreter's bit for bit: the interpreter still locates a bad value,
// forms the Jacobian's tangents, runs the instructions the C code hands back (switches,
// memory blocks, tables, FORTRAN calls) and every block with jumps.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "eval/program.hpp"

namespace csmp::native {

/// The C source of `block` as `csmp_block`, an eval::NativeFn: arithmetic and the pure
/// library functions in C, runs of repeated statements as loops, every other instruction
/// handed back to the interpreter one at a time. nullopt, with the reason in `why`, for a block
/// with jumps (procedural code, an implicit loop), which stays interpreted.
std::optional<std::string> GenerateC(const eval::Block& block, std::string& why);

/// Where compiled code is kept: $CSMP_CACHE_DIR, else $XDG_CACHE_HOME/csmp, else
/// $HOME/.cache/csmp; empty when none is set.
std::string CacheDirectory();

/// A loaded shared object with its entry point; unloaded when destroyed.
class Code {
 public:
  ~Code();
  Code(const Code&) = delete;
  Code& operator=(const Code&) = delete;
  eval::NativeFn entry() const { return entry_; }
  bool from_cache() const { return from_cache_; }
  const std::string& path() const { return path_; }

 private:
  friend std::unique_ptr<Code> Load(const std::string&, const std::string&, std::string&);
  Code() = default;
  void* handle_ = nullptr;
  eval::NativeFn entry_ = nullptr;
  bool from_cache_ = false;
  std::string path_;
};

/// The compiled form of `source` from `cache_dir`, compiling it there first when it is not
/// (with $CSMP_CC, else cc). nullptr with the reason in `why` when the compiler is missing
/// or fails, or the directory cannot be written.
std::unique_ptr<Code> Load(const std::string& source, const std::string& cache_dir,
                           std::string& why);

}  // namespace csmp::native

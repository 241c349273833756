// Native code (native/native.hpp): a block compiled by the system's C compiler gives the
// values worked out by hand, and the interpreter's bit for bit; what it does not cover is
// named; repeated statements are one loop; the cache is used on the second load and a
// failing compiler leaves nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "eval/program.hpp"
#include "eval_test_support.hpp"
#include "native/native.hpp"

namespace csmp::native {
namespace {

namespace fs = std::filesystem;
using namespace csmp::testing;

/// A fresh, empty cache directory for one test.
std::string TempCache(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("csmp-native-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::vector<std::string> Files(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) names.push_back(f.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every operation the C code covers, on inputs A, B, C.
struct Covered {
  ModelBuilder b;
  sema::SymbolId a, bb, c;
  std::vector<sema::SymbolId> out;
  Covered() {
    b.Add("TIME", sema::SymbolKind::kSystem);
    a = b.Add("A", sema::SymbolKind::kData);
    bb = b.Add("B", sema::SymbolKind::kData);
    c = b.Add("C", sema::SymbolKind::kData);
    auto put = [&](Expr e) {
      auto id = b.Add("X" + std::to_string(out.size()), sema::SymbolKind::kComputed);
      b.Dynamic(id, std::move(e));
      out.push_back(id);
    };
    put(Bin(Op::kAdd, Bin(Op::kMul, Sym(a), Sym(bb)), Bin(Op::kDiv, Sym(c), Sym(bb))));
    put(Bin(Op::kSub, Sym(a), Sym(c)));
    put(Bin(Op::kPow, Sym(a), Num(-3)));  // by squaring
    put(Bin(Op::kPow, Sym(bb), Num(0.7)));
    put(Bin(Op::kPow, Sym(c), Sym(a)));
    put(Bin(Op::kEq, Sym(a), Sym(bb)));
    put(Bin(Op::kAnd, Sym(a), Sym(c)));
    for (Builtin f : {Builtin::kSqrt, Builtin::kExp, Builtin::kAlog, Builtin::kAlog10,
                      Builtin::kSin, Builtin::kCos, Builtin::kTan, Builtin::kAtan, Builtin::kSinh,
                      Builtin::kCosh, Builtin::kTanh, Builtin::kAint})
      put(Call(f, {Sym(c)}));
    put(Call(Builtin::kAtan2, {Sym(a), Sym(c)}));
    put(Call(Builtin::kAmax1, {Sym(a), Sym(bb), Sym(c)}));
    put(Call(Builtin::kAmin1, {Sym(a), Sym(bb), Sym(c)}));
    put(Call(Builtin::kAmod, {Sym(c), Sym(bb)}));
    put(Call(Builtin::kDim, {Sym(a), Sym(bb)}));
    // Handed back to the interpreter: switches, with the values of their inputs.
    put(Call(Builtin::kLimit, {Num(-1), Num(1), Bin(Op::kMul, Sym(a), Sym(c))}));
    put(Call(Builtin::kInsw, {Sym(a), Sym(bb), Sym(c)}));
    put(Bin(Op::kAdd, Call(Builtin::kAbs, {Sym(a)}), Num(1)));
  }
};

std::unique_ptr<Code> Build(const eval::Program& p, const std::string& cache) {
  std::string why;
  std::optional<std::string> source = GenerateC(p.dynamic, why);
  EXPECT_TRUE(source.has_value()) << why;
  if (!source) return nullptr;
  std::unique_ptr<Code> code = Load(*source, cache, why);
  EXPECT_NE(code, nullptr) << why;
  return code;
}

TEST(NativeCode, GivesTheValuesByHandAndTheInterpretersBitForBit) {
  Covered m;
  eval::Program p = eval::Compile(m.b.m);
  const std::string cache = TempCache("values");
  std::unique_ptr<Code> code = Build(p, cache);
  ASSERT_NE(code, nullptr);
  eval::Program compiled = p;
  compiled.dynamic.native = code->entry();
  const double inf = std::numeric_limits<double>::infinity();
  for (auto [a, b, c] : std::vector<std::array<double, 3>>{
           {2, 3, 0.5}, {-1.5, 0.25, 4}, {0, -2, -0.3}, {1e300, 1e-300, 0}, {-7, 2, inf}}) {
    std::vector<double> interpreted = p.initial_slots, native = p.initial_slots;
    for (auto* s : {&interpreted, &native}) {
      (*s)[m.a] = a;
      (*s)[m.bb] = b;
      (*s)[m.c] = c;
    }
    eval::Execute(p.breakpoints, interpreted.data());  // the run constants, then DYNAMIC
    eval::Execute(p.dynamic, interpreted.data());
    eval::Execute(compiled.breakpoints, native.data());
    eval::Execute(compiled.dynamic, native.data());
    for (size_t i = 0; i < native.size(); ++i)
      EXPECT_TRUE(SameBits(native[i], interpreted[i]) ||
                  (std::isnan(native[i]) && std::isnan(interpreted[i])))
          << "slot " << i << " at A=" << a << " B=" << b << " C=" << c << ": " << native[i]
          << " vs " << interpreted[i];
    if (a == 2 && b == 3 && c == 0.5) {
      EXPECT_DOUBLE_EQ(native[m.out[0]], 6 + 0.5 / 3);  // A*B + C/B
      EXPECT_DOUBLE_EQ(native[m.out[2]], 0.125);        // 2**-3
      EXPECT_DOUBLE_EQ(native[m.out[4]], 0.25);         // 0.5**2
      const size_t n = m.out.size();
      EXPECT_DOUBLE_EQ(native[m.out[n - 4]], 0.0);  // DIM(2, 3)
      EXPECT_DOUBLE_EQ(native[m.out[n - 3]], 1.0);  // LIMIT(-1, 1, 2*0.5)
      EXPECT_DOUBLE_EQ(native[m.out[n - 2]], 0.5);  // INSW(2, 3, 0.5): A >= 0 gives C
      EXPECT_DOUBLE_EQ(native[m.out[n - 1]], 3.0);  // ABS(2) + 1
    }
  }
  fs::remove_all(cache);
}

TEST(NativeCode, RepeatedStatementsAreOneLoopWithTheInterpretersValues) {
  // Y(i) = K*(X(i-1) - X(i)), i = 2..40: 39 copies of two instructions, one C loop.
  LineOfStatements line(40);
  eval::Program p = eval::Compile(line.b.m);
  std::string why;
  std::optional<std::string> source = GenerateC(p.dynamic, why);
  ASSERT_TRUE(source.has_value()) << why;
  EXPECT_NE(source->find("for (long k = 0; k < 39; ++k)"), std::string::npos) << *source;
  EXPECT_EQ(source->find("for (long k", source->find("for (long k") + 1), std::string::npos);
  EXPECT_LT(source->size(), 2000u);  // the copies are not written out
  const std::string cache = TempCache("repeat");
  std::unique_ptr<Code> code = Build(p, cache);
  ASSERT_NE(code, nullptr);
  eval::Program compiled = p;
  compiled.dynamic.native = code->entry();
  std::vector<double> interpreted = p.initial_slots, native = p.initial_slots;
  for (auto* s : {&interpreted, &native}) {
    (*s)[line.k] = 0.3;
    for (int i = 0; i < 40; ++i) (*s)[static_cast<size_t>(line.x1 + i)] = std::sin(i) * (i + 1);
    eval::Execute(p.breakpoints, s->data());
  }
  eval::Execute(p.dynamic, interpreted.data());
  eval::Execute(compiled.dynamic, native.data());
  for (size_t i = 0; i < native.size(); ++i)
    EXPECT_TRUE(SameBits(native[i], interpreted[i])) << "slot " << i;
  for (int i = 2; i <= 40; ++i)  // by hand: 0.3 * (X(i-1) - X(i))
    EXPECT_EQ(native[static_cast<size_t>(line.y2 + i - 2)],
              0.3 * (std::sin(i - 2) * (i - 1) - std::sin(i - 1) * i))
        << "Y" << i;
  fs::remove_all(cache);
}

TEST(NativeCode, ALoopKeepsNoLocalCopyOfASlotItsCopiesMoveOnto) {
  // s[10 + k] = s[9 + k] + s[12], k = 0..5: s[12] is the same operand in every copy, and
  // also the third copy's result and the fourth's moving operand. A local copy of it,
  // read before the loop, would give the copies after the third the old value.
  eval::Block block;
  for (int32_t k = 0; k < 6; ++k) {
    block.code.push_back({eval::Opcode::kAdd, 10 + k, 9 + k, 12});
    block.marks.push_back({block.code.size(), 10 + k, {}, "'Y'"});
  }
  std::string why;
  std::optional<std::string> source = GenerateC(block, why);
  ASSERT_TRUE(source.has_value()) << why;
  ASSERT_NE(source->find("for (long k = 0; k < 6; ++k)"), std::string::npos) << *source;
  EXPECT_EQ(source->find("r12"), std::string::npos) << *source;
  const std::string cache = TempCache("moved-onto");
  std::unique_ptr<Code> code = Load(*source, cache, why);
  ASSERT_NE(code, nullptr) << why;
  std::vector<double> interpreted(20), native(20);
  for (size_t i = 0; i < 20; ++i) interpreted[i] = native[i] = 0.5 + static_cast<double>(i);
  eval::Execute(block, interpreted.data());
  code->entry()(native.data(), &block, nullptr, nullptr);
  for (size_t i = 0; i < 20; ++i) EXPECT_TRUE(SameBits(native[i], interpreted[i])) << "slot " << i;
  // By hand: s9 = 9.5, s12 = 12.5 at first; s10 = 22, s11 = 34.5, s12 = 47, then s12 is 47.
  EXPECT_EQ(native[12], 47.0);
  EXPECT_EQ(native[13], 94.0);
  EXPECT_EQ(native[15], 47.0 * 4);
  fs::remove_all(cache);
}

TEST(NativeCode, ABlockWithJumpsIsNotCompiledAndSaysWhy) {
  eval::Block procedural;
  procedural.code.push_back({eval::Opcode::kJump, 0, 0, 0, 0});
  procedural.jump_units.push_back({0, 1});
  std::string why;
  EXPECT_FALSE(GenerateC(procedural, why).has_value());
  EXPECT_EQ(why, "it has procedural code (a PROCEDURE or NOSORT section)");
  eval::Block loop;
  loop.code.push_back({eval::Opcode::kMul, 5, 3, 4});
  loop.marks.push_back({1, 5, SourceLoc{0, 2, 4}, "'Y'"});
  loop.code.push_back({eval::Opcode::kImplStart, 6, 0, 3, 7});
  loop.marks.push_back({2, 7, SourceLoc{0, 3, 4}, "'X'"});
  EXPECT_FALSE(GenerateC(loop, why).has_value());
  EXPECT_EQ(why, "it uses an implicit loop (IMPL) (in 'X', line 3)");
}

TEST(NativeCode, TheSecondLoadComesFromTheCache) {
  Covered m;
  eval::Program p = eval::Compile(m.b.m);
  const std::string cache = TempCache("cache");
  std::unique_ptr<Code> first = Build(p, cache);
  ASSERT_NE(first, nullptr);
  EXPECT_FALSE(first->from_cache());
  std::unique_ptr<Code> second = Build(p, cache);
  ASSERT_NE(second, nullptr);
  EXPECT_TRUE(second->from_cache());
  EXPECT_EQ(second->path(), first->path());
  // The object and its source, nothing half-made.
  std::vector<std::string> files = Files(cache);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(fs::path(files[0]).extension(), ".c");
  EXPECT_EQ(fs::path(files[1]).extension(), ".so");
  fs::remove_all(cache);
}

TEST(NativeCode, AFailingOrMissingCompilerIsSaidAndLeavesNothing) {
  Covered m;
  eval::Program p = eval::Compile(m.b.m);
  std::string why;
  const std::string source = *GenerateC(p.dynamic, why);
  const std::string cache = TempCache("fails");
  ::setenv("CSMP_CC", "false", 1);
  EXPECT_EQ(Load(source, cache, why), nullptr);
  EXPECT_EQ(why, "the C compiler 'false' failed");
  ::setenv("CSMP_CC", "/nonexistent/cc", 1);
  EXPECT_EQ(Load(source, cache, why), nullptr);
  EXPECT_EQ(why, "cannot run the C compiler '/nonexistent/cc': No such file or directory");
  ::unsetenv("CSMP_CC");
  EXPECT_TRUE(Files(cache).empty());
  fs::remove_all(cache);
}

}  // namespace
}  // namespace csmp::native

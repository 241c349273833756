// Repeated statements (eval::FindRepeats): a model written out element by element is found
// as runs of copies, each the first moved by fixed strides; where a copy differs, the run
// ends there.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "eval/program.hpp"
#include "eval_test_support.hpp"

namespace csmp::eval {
namespace {

using namespace csmp::testing;

using Line = LineOfStatements;

TEST(FindRepeats, ALineOfStatementsIsOneRunWithTheStridesOfItsSymbols) {
  Line line(12);
  Program p = Compile(line.b.m);
  const std::vector<Repeat> runs = FindRepeats(p.dynamic, 4);
  ASSERT_EQ(runs.size(), 1u);
  const Repeat& r = runs[0];
  EXPECT_EQ(r.start, 0u);
  EXPECT_EQ(r.count, 11u);  // Y2..Y12
  ASSERT_EQ(r.length, 2u);  // t = X(i-1) - X(i); Y(i) = K * t
  ASSERT_EQ(r.length * r.count, p.dynamic.code.size());
  const Instr& sub = p.dynamic.code[0];
  const Instr& mul = p.dynamic.code[1];
  EXPECT_EQ(sub.op, Opcode::kSub);
  EXPECT_EQ(sub.a, line.x1);
  EXPECT_EQ(sub.b, line.x1 + 1);
  EXPECT_EQ(mul.op, Opcode::kMul);
  EXPECT_EQ(mul.dst, line.y2);
  EXPECT_EQ(mul.a, line.k);
  EXPECT_EQ(mul.b, sub.dst);
  // Each copy one X and one Y further on; the temporary and K stay where they are.
  EXPECT_EQ(r.stride[0].dst, 0);
  EXPECT_EQ(r.stride[0].a, 1);
  EXPECT_EQ(r.stride[0].b, 1);
  EXPECT_EQ(r.stride[1].dst, 1);
  EXPECT_EQ(r.stride[1].a, 0);
  EXPECT_EQ(r.stride[1].b, 0);
  // Every copy is the first moved by its strides.
  for (size_t c = 0; c < r.count; ++c)
    for (size_t j = 0; j < r.length; ++j) {
      const Instr& in = p.dynamic.code[c * r.length + j];
      const Instr& first = p.dynamic.code[j];
      const auto k = static_cast<int32_t>(c);
      EXPECT_EQ(in.dst, first.dst + k * r.stride[j].dst);
      EXPECT_EQ(in.a, first.a + k * r.stride[j].a);
      EXPECT_EQ(in.b, first.b + k * r.stride[j].b);
    }
}

TEST(FindRepeats, ACopyThatDiffersEndsTheRun) {
  // Y7 reads the number 2 (a constant's slot) where the others read K: Y2..Y6 and Y8..Y12.
  Line line(12, 7);
  Program p = Compile(line.b.m);
  const std::vector<Repeat> runs = FindRepeats(p.dynamic, 4);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].start, 0u);
  EXPECT_EQ(runs[0].count, 5u);
  EXPECT_EQ(runs[1].start, 12u);  // after Y2..Y7, two instructions each
  EXPECT_EQ(runs[1].count, 5u);
  // Fewer copies than asked for: no run.
  EXPECT_TRUE(FindRepeats(p.dynamic, 6).empty());
  EXPECT_EQ(FindRepeats(Compile(Line(12).b.m).dynamic, 11).size(), 1u);
  EXPECT_TRUE(FindRepeats(Compile(Line(12).b.m).dynamic, 12).empty());
}

TEST(FindRepeats, ASwitchAnEmptyBlockOrABlockWithJumpsHasNoRun) {
  // ABS(X(i)) is a switch of DYNAMIC (its own mode per call): no run.
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  const sema::SymbolId x1 = b.Add("X1", sema::SymbolKind::kState);
  for (int i = 2; i <= 8; ++i) b.Add("X" + std::to_string(i), sema::SymbolKind::kState);
  const sema::SymbolId y1 = b.Add("Y1", sema::SymbolKind::kComputed);
  for (int i = 2; i <= 8; ++i) b.Add("Y" + std::to_string(i), sema::SymbolKind::kComputed);
  for (int i = 0; i < 8; ++i)
    b.Dynamic(static_cast<sema::SymbolId>(y1 + i),
              Call(Builtin::kAbs, {Sym(static_cast<sema::SymbolId>(x1 + i))}));
  Program p = Compile(b.m);
  ASSERT_FALSE(p.switches.empty());
  EXPECT_TRUE(FindRepeats(p.dynamic, 2).empty());

  // An empty block (a DYNAMIC whose integrators read their rates from names) has none.
  EXPECT_TRUE(FindRepeats(Block{}, 2).empty());

  Block jumps = Compile(Line(12).b.m).dynamic;
  jumps.jump_units.push_back({});
  EXPECT_TRUE(FindRepeats(jumps, 2).empty());
}

}  // namespace
}  // namespace csmp::eval
